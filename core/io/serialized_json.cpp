#include "core/io/serialized_json.h"

#include <cstdint>
#include <cstring>

namespace rigscope::io {

namespace {

std::uint32_t readU32(const std::string& bytes, std::size_t at)
{
    std::uint32_t v = 0;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
}

void appendU32(std::string& out, std::uint32_t v)
{
    char word[4];
    std::memcpy(word, &v, 4);
    out.append(word, 4);
}

bool isDigit(char c)
{
    return c >= '0' && c <= '9';
}

// Appends the number token starting at json[i] (a '-' or a digit) in its short spelling; returns the
// index after it.
std::size_t appendNumber(std::string_view json, std::size_t i, std::string& out)
{
    std::size_t end = i;
    if (end < json.size() && json[end] == '-')
        ++end;
    while (end < json.size() && isDigit(json[end]))
        ++end;
    out.append(json.substr(i, end - i)); // sign and integer part as written
    if (end < json.size() && json[end] == '.') {
        const std::size_t fractionStart = end + 1;
        std::size_t fractionEnd = fractionStart;
        while (fractionEnd < json.size() && isDigit(json[fractionEnd]))
            ++fractionEnd;
        std::size_t kept = fractionEnd;
        while (kept > fractionStart && json[kept - 1] == '0')
            --kept;
        if (kept > fractionStart) {
            out.push_back('.');
            out.append(json.substr(fractionStart, kept - fractionStart));
        }
        end = fractionEnd;
    }
    if (end < json.size() && (json[end] == 'e' || json[end] == 'E')) {
        std::size_t at = end + 1;
        const bool negative = at < json.size() && json[at] == '-';
        if (at < json.size() && (json[at] == '-' || json[at] == '+'))
            ++at;
        const std::size_t digitsStart = at;
        while (at < json.size() && isDigit(json[at]))
            ++at;
        std::size_t significant = digitsStart;
        while (significant + 1 < at && json[significant] == '0')
            ++significant;
        if (at == digitsStart) {
            out.append(json.substr(end, at - end)); // not a number after all: copy as written
        } else if (!(at - significant == 1 && json[significant] == '0')) {
            out.push_back('e');
            if (negative)
                out.push_back('-');
            out.append(json.substr(significant, at - significant));
        }
        end = at;
    }
    return end;
}

} // namespace

Result<std::string> rewriteSerializedJson(std::string bytes, bool binary,
                                          const std::function<std::optional<std::string>(std::string_view)>& rewrite)
{
    std::size_t jsonStart = 0, jsonLength = bytes.size();
    if (binary) {
        if (bytes.size() < 20)
            return makeError("GLB", "serialised GLB is shorter than its header");
        jsonStart = 20;
        jsonLength = readU32(bytes, 12);
        if (jsonLength > bytes.size() - 20)
            return makeError("GLB", "serialised GLB has an inconsistent JSON chunk");
    }
    std::optional<std::string> json = rewrite(std::string_view(bytes.data() + jsonStart, jsonLength));
    if (!json)
        return bytes;
    if (!binary)
        return std::move(*json);

    while (json->size() % 4 != 0)
        json->push_back(' ');
    const std::string_view rest = std::string_view(bytes).substr(jsonStart + jsonLength); // BIN chunk with header
    std::string out;
    out.reserve(20 + json->size() + rest.size());
    out.append(bytes.data(), 8); // magic and version
    appendU32(out, std::uint32_t(20 + json->size() + rest.size()));
    appendU32(out, std::uint32_t(json->size()));
    out.append(bytes.data() + 16, 4); // chunk type "JSON"
    out += *json;
    out += rest;
    return out;
}

std::string compactJsonNumbers(std::string_view json)
{
    std::string out;
    out.reserve(json.size());
    std::size_t i = 0;
    while (i < json.size()) {
        const char c = json[i];
        if (c == '"') {
            // A string, escapes included, copied whole: digits inside names and URIs stay as they are.
            std::size_t end = i + 1;
            while (end < json.size() && json[end] != '"')
                end += json[end] == '\\' ? 2 : 1;
            end = std::min(end + 1, json.size());
            out.append(json.substr(i, end - i));
            i = end;
        } else if (c == '-' || isDigit(c)) {
            i = appendNumber(json, i, out);
        } else {
            out.push_back(c);
            ++i;
        }
    }
    return out;
}

} // namespace rigscope::io
