#include "core/io/json_failure_place.h"

#include "core/common/printable_text.h"

#include <nlohmann/json.hpp>

#include <vector>

namespace rigscope::io {

namespace {

using Json = nlohmann::json;

// The nlohmann SAX interface (duck-typed by sax_parse): every value only moves the place along.
class PlaceTracker {
public:
    bool null() { return value(); }
    bool boolean(bool) { return value(); }
    bool number_integer(Json::number_integer_t) { return value(); }
    bool number_unsigned(Json::number_unsigned_t) { return value(); }
    bool number_float(Json::number_float_t, const Json::string_t&) { return value(); }
    bool string(Json::string_t&) { return value(); }
    bool binary(Json::binary_t&) { return value(); }
    bool start_object(std::size_t) { return open(false); }
    bool start_array(std::size_t) { return open(true); }
    bool end_object() { return close(); }
    bool end_array() { return close(); }
    bool key(Json::string_t& name)
    {
        m_levels.back().key = printableText(name, 100); // a place is quoted in a one-line message
        return true;
    }
    bool parse_error(std::size_t position, const std::string& token, const nlohmann::detail::exception& failure)
    {
        m_failure.place = placeText();
        m_failure.token = token;
        m_failure.numberOutOfRange = failure.id == 406;
        // A number is reported after its last digit has been read: point at its first.
        m_failure.byte =
            m_failure.numberOutOfRange && position >= token.size() ? position + 1 - token.size() : position;
        return false;
    }

    JsonFailurePlace failure() const { return m_failure; }

private:
    struct Level {
        bool array = false;
        std::string key;         // an object's member being read
        std::size_t element = 0; // an array's element being read
    };

    bool value()
    {
        if (!m_levels.empty() && m_levels.back().array)
            ++m_levels.back().element;
        return true;
    }
    bool open(bool array)
    {
        m_levels.push_back({array, {}, 0});
        return true;
    }
    bool close()
    {
        m_levels.pop_back();
        return value();
    }
    std::string placeText() const
    {
        std::string text;
        for (const Level& level : m_levels) {
            if (level.array) {
                text += '[';
                text += std::to_string(level.element);
                text += ']';
            } else if (!level.key.empty()) {
                if (!text.empty())
                    text += '.';
                text += level.key;
            }
        }
        return text;
    }

    std::vector<Level> m_levels;
    JsonFailurePlace m_failure;
};

} // namespace

JsonFailurePlace locateJsonFailure(std::string_view json)
{
    PlaceTracker tracker;
    Json::sax_parse(json.begin(), json.end(), &tracker);
    return tracker.failure();
}

} // namespace rigscope::io
