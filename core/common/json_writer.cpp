#include "core/common/json_writer.h"

#include <cassert>
#include <charconv>
#include <cmath>

namespace rigscope {

void JsonWriter::newline()
{
    m_text += '\n';
    m_text.append(4 * m_levels.size(), ' ');
}

void JsonWriter::beforeValue()
{
    if (m_afterKey) {
        m_afterKey = false;
        return;
    }
    if (m_levels.empty())
        return;
    Level& level = m_levels.back();
    assert(level.array && "a value inside an object needs a key first");
    if (!level.empty)
        m_text += ',';
    level.empty = false;
    newline();
}

void JsonWriter::open(char bracket, bool array)
{
    beforeValue();
    m_text += bracket;
    m_levels.push_back(Level{array, true});
}

void JsonWriter::close(char bracket)
{
    assert(!m_levels.empty() && !m_afterKey);
    const bool empty = m_levels.back().empty;
    m_levels.pop_back();
    if (!empty)
        newline();
    m_text += bracket;
    if (m_levels.empty())
        m_text += '\n';
}

void JsonWriter::beginObject()
{
    open('{', false);
}

void JsonWriter::endObject()
{
    assert(!m_levels.empty() && !m_levels.back().array);
    close('}');
}

void JsonWriter::beginArray()
{
    open('[', true);
}

void JsonWriter::endArray()
{
    assert(!m_levels.empty() && m_levels.back().array);
    close(']');
}

void JsonWriter::key(std::string_view name)
{
    assert(!m_levels.empty() && !m_levels.back().array && !m_afterKey);
    Level& level = m_levels.back();
    if (!level.empty)
        m_text += ',';
    level.empty = false;
    newline();
    appendString(name);
    m_text += ": ";
    m_afterKey = true;
}

void JsonWriter::appendNumber(double number)
{
    if (!std::isfinite(number)) {
        m_text += "null";
        return;
    }
    char digits[32];
    const std::to_chars_result written = std::to_chars(digits, digits + sizeof digits, number);
    m_text.append(digits, written.ptr);
}

void JsonWriter::value(double number)
{
    beforeValue();
    appendNumber(number);
}

void JsonWriter::appendString(std::string_view text)
{
    static constexpr char kHex[] = "0123456789abcdef";
    m_text += '"';
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        switch (c) {
        case '"': m_text += "\\\""; break;
        case '\\': m_text += "\\\\"; break;
        case '\b': m_text += "\\b"; break;
        case '\f': m_text += "\\f"; break;
        case '\n': m_text += "\\n"; break;
        case '\r': m_text += "\\r"; break;
        case '\t': m_text += "\\t"; break;
        default:
            if (byte < 0x20) {
                m_text += "\\u00";
                m_text += kHex[byte >> 4];
                m_text += kHex[byte & 15];
            } else {
                m_text += c;
            }
        }
    }
    m_text += '"';
}

void JsonWriter::value(std::string_view text)
{
    beforeValue();
    appendString(text);
}

void JsonWriter::null()
{
    beforeValue();
    m_text += "null";
}

void JsonWriter::vector3(double x, double y, double z)
{
    beforeValue();
    m_text += '[';
    appendNumber(x);
    m_text += ", ";
    appendNumber(y);
    m_text += ", ";
    appendNumber(z);
    m_text += ']';
}

} // namespace rigscope
