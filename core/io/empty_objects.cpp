#include "core/io/empty_objects.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstring>

namespace rigscope::io {

namespace {

// True when some element of a top-level array was null (now {}).
bool replaceNullElements(nlohmann::json& root)
{
    bool changed = false;
    if (!root.is_object())
        return false;
    for (auto& [key, value] : root.items()) {
        if (!value.is_array() || key == "extras")
            continue;
        for (nlohmann::json& element : value) {
            if (element.is_null()) {
                element = nlohmann::json::object();
                changed = true;
            }
        }
    }
    return changed;
}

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

} // namespace

Result<std::string> restoreEmptyObjects(std::string bytes, bool binary)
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
    // Cheap test first: most documents have no null anywhere.
    const std::string_view text(bytes.data() + jsonStart, jsonLength);
    if (text.find("null") == std::string_view::npos)
        return bytes;

    nlohmann::json root = nlohmann::json::parse(text, nullptr, false);
    if (root.is_discarded())
        return makeError("JSON", "serialised JSON does not parse");
    if (!replaceNullElements(root))
        return bytes;
    std::string json = root.dump(binary ? -1 : 2); // tinygltf pretty-prints .gltf with 2 spaces
    if (!binary)
        return json;

    while (json.size() % 4 != 0)
        json.push_back(' ');
    const std::string rest = bytes.substr(jsonStart + jsonLength); // the BIN chunk, header included
    std::string out;
    out.reserve(20 + json.size() + rest.size());
    out.append(bytes.data(), 8); // magic and version
    appendU32(out, std::uint32_t(20 + json.size() + rest.size()));
    appendU32(out, std::uint32_t(json.size()));
    out.append(bytes.data() + 16, 4); // chunk type "JSON"
    out += json;
    out += rest;
    return out;
}

} // namespace rigscope::io
