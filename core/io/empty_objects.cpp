#include "core/io/empty_objects.h"

#include "core/io/serialized_json.h"

#include <nlohmann/json.hpp>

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

} // namespace

Result<std::string> restoreEmptyObjects(std::string bytes, bool binary)
{
    return rewriteSerializedJson(std::move(bytes), binary, [](std::string_view text) -> std::optional<std::string> {
        // Cheap test first: most documents have no null anywhere.
        if (text.find("null") == std::string_view::npos)
            return std::nullopt;
        nlohmann::json root = nlohmann::json::parse(text, nullptr, false);
        if (root.is_discarded() || !replaceNullElements(root))
            return std::nullopt; // not ours to judge here: the bytes are what tinygltf wrote
        return root.dump();      // compact, as serializeGltfModel writes both .glb and .gltf
    });
}

} // namespace rigscope::io
