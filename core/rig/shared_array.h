#pragma once
// SharedArray<T>: a contiguous array whose storage copies share until one of them is changed
// (copy-on-write). The rig model holds what one glTF accessor decodes to in one of these, so everything
// that reads that accessor holds one array, not a copy each: channels on one sampler input or output
// (SharedFloats, key times and values) and primitives on one POSITION, NORMAL, JOINTS/WEIGHTS or indices
// accessor. 300 channels on one 1,000,000-key input cost 4 MB, not 1.2 GB; 40 primitives on one
// 4,000,000-vertex POSITION accessor cost 48 MB, not 1.9 GB. The exporter can tell which arrays still
// share (sharesStorageWith) to write one accessor for them.
//
// Reading is span-like and never copies (operator[] const, data(), size(), begin()/end(), front()/back(),
// span()); there is deliberately no non-const operator[], so reading through a non-const object cannot
// unshare by accident. Every mutating member first makes the storage this object's own (a copy when it is
// shared), so a change through one holder never shows through another. Reading copies concurrently from
// several threads is fine; mutating copies that share storage from different threads is not.

#include <algorithm>
#include <cstddef>
#include <initializer_list>
#include <memory>
#include <span>
#include <utility>
#include <vector>

namespace rigscope {

template <typename T> class SharedArray {
public:
    using value_type = T;
    using const_iterator = const T*;

    SharedArray() = default;
    SharedArray(std::vector<T> values) : m_data(makeStorage(std::move(values))) {}
    SharedArray(std::initializer_list<T> values) : SharedArray(std::vector<T>(values)) {}
    SharedArray(std::span<const T> values) : SharedArray(std::vector<T>(values.begin(), values.end())) {}

    SharedArray& operator=(std::vector<T> values)
    {
        m_data = makeStorage(std::move(values));
        return *this;
    }
    SharedArray& operator=(std::initializer_list<T> values) { return *this = std::vector<T>(values); }

    std::size_t size() const { return m_data ? m_data->size() : 0; }
    bool empty() const { return size() == 0; }
    const T* data() const { return m_data ? m_data->data() : nullptr; }
    const T* begin() const { return data(); }
    const T* end() const { return data() + size(); }
    const T& operator[](std::size_t i) const { return (*m_data)[i]; }
    const T& front() const { return m_data->front(); }
    const T& back() const { return m_data->back(); }
    std::span<const T> span() const { return {data(), size()}; }
    operator std::span<const T>() const { return span(); }

    // True when both read the same storage (a copy not changed since, or two users of one accessor).
    bool sharesStorageWith(const SharedArray& other) const { return m_data && m_data == other.m_data; }
    // Identifies the storage while it lives (nullptr when empty); equal for objects that share it.
    const void* storageId() const { return m_data.get(); }

    // Mutation: each makes the storage unshared first.
    T* mutableData() { return own().data(); }
    void set(std::size_t i, const T& value) { own()[i] = value; }
    void resize(std::size_t n, const T& value = T()) { own().resize(n, value); }
    void reserve(std::size_t n) { own().reserve(n); }
    void assign(std::size_t n, const T& value) { own().assign(n, value); }
    void push_back(const T& value) { own().push_back(value); }
    template <typename... Args> T& emplace_back(Args&&... args)
    {
        return own().emplace_back(std::forward<Args>(args)...);
    }
    void pop_back() { own().pop_back(); }
    void clear() { m_data.reset(); }
    void insert(const T* position, std::initializer_list<T> values)
    {
        const std::size_t at = static_cast<std::size_t>(position - begin());
        std::vector<T>& v = own();
        v.insert(v.begin() + static_cast<std::ptrdiff_t>(at), values);
    }
    template <typename InputIt> void insert(const T* position, InputIt first, InputIt last)
    {
        const std::size_t at = static_cast<std::size_t>(position - begin());
        std::vector<T> copy(first, last); // [first, last) may point into this storage
        std::vector<T>& v = own();
        v.insert(v.begin() + static_cast<std::ptrdiff_t>(at), copy.begin(), copy.end());
    }

    friend bool operator==(const SharedArray& a, const SharedArray& b)
    {
        return a.sharesStorageWith(b) || std::equal(a.begin(), a.end(), b.begin(), b.end());
    }
    friend bool operator==(const SharedArray& a, const std::vector<T>& b)
    {
        return std::equal(a.begin(), a.end(), b.begin(), b.end());
    }

private:
    static std::shared_ptr<std::vector<T>> makeStorage(std::vector<T> values)
    {
        return std::make_shared<std::vector<T>>(std::move(values));
    }
    std::vector<T>& own()
    {
        if (!m_data)
            m_data = std::make_shared<std::vector<T>>();
        else if (m_data.use_count() > 1)
            m_data = std::make_shared<std::vector<T>>(*m_data);
        return *m_data;
    }

    std::shared_ptr<std::vector<T>> m_data; // never shared with a mutable alias outside this class
};

} // namespace rigscope
