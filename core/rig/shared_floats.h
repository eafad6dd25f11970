#pragma once
// SharedFloats: an array of floats whose storage copies share until one of them is changed
// (copy-on-write). The rig model uses it for key times and values so that channels reading one glTF
// sampler input (or output) hold one array, not one copy each: 300 channels on one 1,000,000-key input
// cost 4 MB, not 1.2 GB, and the exporter can tell which channels still share their times
// (sharesStorageWith) to write one accessor for them.
//
// Reading is span-like and never copies (operator[] const, data(), size(), begin()/end(), front()/back()).
// Every mutating member first makes the storage this object's own (a copy when it is shared), so a change
// to one channel never shows through another. Not thread-safe for concurrent mutation of copies that share
// storage from different threads (reading concurrently is fine).

#include <algorithm>
#include <cstddef>
#include <initializer_list>
#include <memory>
#include <span>
#include <vector>

namespace rigscope {

class SharedFloats {
public:
    using value_type = float;
    using const_iterator = const float*;

    SharedFloats() = default;
    SharedFloats(std::vector<float> values) : m_data(makeStorage(std::move(values))) {}
    SharedFloats(std::initializer_list<float> values) : SharedFloats(std::vector<float>(values)) {}
    SharedFloats(std::span<const float> values) : SharedFloats(std::vector<float>(values.begin(), values.end())) {}

    SharedFloats& operator=(std::vector<float> values)
    {
        m_data = makeStorage(std::move(values));
        return *this;
    }
    SharedFloats& operator=(std::initializer_list<float> values) { return *this = std::vector<float>(values); }

    std::size_t size() const { return m_data ? m_data->size() : 0; }
    bool empty() const { return size() == 0; }
    const float* data() const { return m_data ? m_data->data() : nullptr; }
    const float* begin() const { return data(); }
    const float* end() const { return data() + size(); }
    const float& operator[](std::size_t i) const { return (*m_data)[i]; }
    const float& front() const { return m_data->front(); }
    const float& back() const { return m_data->back(); }
    std::span<const float> span() const { return {data(), size()}; }
    operator std::span<const float>() const { return span(); }

    // True when both read the same storage (a copy not changed since, or channels of one sampler input).
    bool sharesStorageWith(const SharedFloats& other) const { return m_data && m_data == other.m_data; }
    // Identifies the storage while it lives (nullptr when empty); equal for objects that share it.
    const void* storageId() const { return m_data.get(); }

    // Mutation: each makes the storage unshared first.
    float* mutableData() { return own().data(); }
    void set(std::size_t i, float value) { own()[i] = value; }
    void resize(std::size_t n, float value = 0.0f) { own().resize(n, value); }
    void assign(std::size_t n, float value) { own().assign(n, value); }
    void push_back(float value) { own().push_back(value); }
    void pop_back() { own().pop_back(); }
    void clear() { m_data.reset(); }
    void insert(const float* position, std::initializer_list<float> values)
    {
        const std::size_t at = static_cast<std::size_t>(position - begin());
        std::vector<float>& v = own();
        v.insert(v.begin() + static_cast<std::ptrdiff_t>(at), values);
    }
    template <typename InputIt> void insert(const float* position, InputIt first, InputIt last)
    {
        const std::size_t at = static_cast<std::size_t>(position - begin());
        std::vector<float> copy(first, last); // [first, last) may point into this storage
        std::vector<float>& v = own();
        v.insert(v.begin() + static_cast<std::ptrdiff_t>(at), copy.begin(), copy.end());
    }

    friend bool operator==(const SharedFloats& a, const SharedFloats& b)
    {
        return a.sharesStorageWith(b) || std::equal(a.begin(), a.end(), b.begin(), b.end());
    }
    friend bool operator==(const SharedFloats& a, const std::vector<float>& b)
    {
        return std::equal(a.begin(), a.end(), b.begin(), b.end());
    }

private:
    static std::shared_ptr<std::vector<float>> makeStorage(std::vector<float> values)
    {
        return std::make_shared<std::vector<float>>(std::move(values));
    }
    std::vector<float>& own()
    {
        if (!m_data)
            m_data = std::make_shared<std::vector<float>>();
        else if (m_data.use_count() > 1)
            m_data = std::make_shared<std::vector<float>>(*m_data);
        return *m_data;
    }

    std::shared_ptr<std::vector<float>> m_data; // never shared with a mutable alias outside this class
};

} // namespace rigscope
