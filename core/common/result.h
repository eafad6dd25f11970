#pragma once
// One error style for the whole core: a value or an Error naming the file, the place in it and the
// problem. Caller mistakes (wrong sizes of caller-owned buffers, out-of-range indices passed in code)
// are assertions, not Errors: an Error is always about data that came from outside.

#include <cassert>
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace rigscope {

struct Error {
    std::string file;    // the file the data came from; may be empty for in-memory data
    std::string place;   // where in the file, e.g. "accessors[12]" or "animations[0].channels[3]"; may be empty
    std::string message; // what is wrong, lower case, no trailing period

    // "file: place: message" with empty parts left out; one line, as the CLI prints it.
    std::string toString() const
    {
        std::string out;
        for (const std::string* part : {&file, &place, &message}) {
            if (part->empty())
                continue;
            if (!out.empty())
                out += ": ";
            out += *part;
        }
        return out;
    }
};

inline Error makeError(std::string place, std::string message)
{
    return Error{{}, std::move(place), std::move(message)};
}

// Result<T>: either a T or an Error. Deliberately small (std::expected is C++23, GCC 12 lacks it).
template <typename T>
class [[nodiscard]] Result {
public:
    Result(T value) : m_state(std::move(value)) {}
    Result(Error error) : m_state(std::move(error)) {}

    bool ok() const { return std::holds_alternative<T>(m_state); }
    explicit operator bool() const { return ok(); }

    T& value() &
    {
        assert(ok());
        return std::get<T>(m_state);
    }
    const T& value() const&
    {
        assert(ok());
        return std::get<T>(m_state);
    }
    T&& value() &&
    {
        assert(ok());
        return std::get<T>(std::move(m_state));
    }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }

    const Error& error() const
    {
        assert(!ok());
        return std::get<Error>(m_state);
    }
    Error& error()
    {
        assert(!ok());
        return std::get<Error>(m_state);
    }

private:
    std::variant<T, Error> m_state;
};

// Result<void>: success or an Error.
template <>
class [[nodiscard]] Result<void> {
public:
    Result() = default;
    Result(Error error) : m_error(std::move(error)) {}

    bool ok() const { return !m_error.has_value(); }
    explicit operator bool() const { return ok(); }
    const Error& error() const
    {
        assert(!ok());
        return *m_error;
    }
    Error& error()
    {
        assert(!ok());
        return *m_error;
    }

private:
    std::optional<Error> m_error;
};

} // namespace rigscope
