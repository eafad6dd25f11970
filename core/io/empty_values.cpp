#include "core/io/empty_values.h"

#include "core/io/extension_holders.h"
#include "core/io/serialized_json.h"

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <string_view>

namespace rigscope::io {

namespace {

using Value = tinygltf::Value;
using Json = nlohmann::json;

// Strings no glTF author writes; serialised, they need no JSON escaping.
constexpr std::string_view kEmptyArray = "rigscope:empty-array:5d1f0c7e";
constexpr std::string_view kEmptyObject = "rigscope:empty-object:5d1f0c7e";
constexpr std::string_view kNull = "rigscope:null:5d1f0c7e";

// What tinygltf's reader leaves out: a null, and an array or object holding nothing else.
bool droppedByReader(const Json& json)
{
    if (json.is_null())
        return true;
    if (!json.is_array() && !json.is_object())
        return false;
    for (const Json& member : json)
        if (!droppedByReader(member))
            return false;
    return true;
}

// `parsed` (tinygltf's value of `json`, NULL where it dropped it) with the dropped members back.
Value restored(const Value& parsed, const Json& json)
{
    if (json.is_object()) {
        Value::Object out = parsed.IsObject() ? parsed.Get<Value::Object>() : Value::Object{};
        for (const auto& [key, member] : json.items()) {
            const auto it = out.find(key);
            out[key] = restored(it == out.end() ? Value() : it->second, member);
        }
        return Value(std::move(out));
    }
    if (json.is_array()) {
        Value::Array out;
        std::size_t next = 0;
        for (const Json& element : json) {
            const bool kept = !droppedByReader(element) && parsed.IsArray() && next < parsed.ArrayLen();
            out.push_back(restored(kept ? parsed.Get(int(next++)) : Value(), element));
        }
        return Value(std::move(out));
    }
    return parsed; // scalars exactly as tinygltf parsed them; a null stays NULL
}

bool mayHaveDropped(const std::string& text)
{
    return text.find("[]") != std::string::npos || text.find("{}") != std::string::npos ||
           text.find("null") != std::string::npos;
}

// Whether `value` is (unless `top`) or holds an empty array or object or a null.
bool holdsEmpty(const Value& value, bool top = false)
{
    if (value.IsArray()) {
        if (value.ArrayLen() == 0 && !top)
            return true;
        for (std::size_t i = 0; i < value.ArrayLen(); ++i)
            if (holdsEmpty(value.Get(int(i))))
                return true;
    } else if (value.IsObject()) {
        const Value::Object& members = value.Get<Value::Object>();
        if (members.empty() && !top)
            return true;
        for (const auto& [key, member] : members)
            if (holdsEmpty(member))
                return true;
    } else if (value.Type() == tinygltf::NULL_TYPE) {
        return !top;
    }
    return false;
}

// `value` with its empty arrays and objects and nulls (itself included, unless `top`) as markers.
Value marked(const Value& value, bool top = false)
{
    if (value.IsArray()) {
        if (value.ArrayLen() == 0 && !top)
            return Value(std::string(kEmptyArray));
        Value::Array items;
        for (std::size_t i = 0; i < value.ArrayLen(); ++i)
            items.push_back(marked(value.Get(int(i))));
        return Value(std::move(items));
    }
    if (value.IsObject()) {
        const Value::Object& members = value.Get<Value::Object>();
        if (members.empty() && !top)
            return Value(std::string(kEmptyObject));
        Value::Object out;
        for (const auto& [key, member] : members)
            out.emplace(key, marked(member));
        return Value(std::move(out));
    }
    if (value.Type() == tinygltf::NULL_TYPE && !top)
        return Value(std::string(kNull));
    return value;
}

void replaceAll(std::string& text, const std::string& from, std::string_view to)
{
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
}

std::string quoted(std::string_view marker)
{
    std::string out(marker.size() + 2, '"');
    marker.copy(out.data() + 1, marker.size());
    return out;
}

} // namespace

void restoreDroppedValues(tinygltf::Model& model)
{
    forEachExtensionHolder(model, [](auto& object) {
        if (mayHaveDropped(object.extras_json_string)) {
            const Json json = Json::parse(object.extras_json_string, nullptr, false);
            if (!json.is_discarded())
                object.extras = restored(object.extras, json);
        }
        if (mayHaveDropped(object.extensions_json_string)) {
            const Json json = Json::parse(object.extensions_json_string, nullptr, false);
            for (auto member = json.begin(); json.is_object() && member != json.end(); ++member) {
                const auto it = object.extensions.find(member.key());
                if (it != object.extensions.end())
                    it->second = restored(it->second, member.value());
            }
        }
        std::string().swap(object.extras_json_string);
        std::string().swap(object.extensions_json_string);
    });
}

bool hasEmptyValues(const tinygltf::Model& model)
{
    bool found = false;
    forEachExtensionHolder(model, [&](const auto& object) {
        found = found || holdsEmpty(object.extras, true);
        for (const auto& [name, value] : object.extensions)
            found = found || holdsEmpty(value, true);
    });
    return found;
}

void markEmptyValues(tinygltf::Model& model)
{
    // Top level: an empty extension object (`"KHR_materials_unlit": {}`) tinygltf writes itself, and absent
    // extras are NULL.
    forEachExtensionHolder(model, [](auto& object) {
        object.extras = marked(object.extras, true);
        for (auto& [name, value] : object.extensions)
            value = marked(value, true);
    });
}

Result<std::string> restoreEmptyValues(std::string bytes, bool binary)
{
    return rewriteSerializedJson(std::move(bytes), binary, [](std::string_view text) -> std::optional<std::string> {
        std::string out(text);
        replaceAll(out, quoted(kEmptyArray), "[]");
        replaceAll(out, quoted(kEmptyObject), "{}");
        replaceAll(out, quoted(kNull), "null");
        return out;
    });
}

} // namespace rigscope::io
