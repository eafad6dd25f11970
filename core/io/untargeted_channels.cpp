#include "core/io/untargeted_channels.h"

#include "core/io/serialized_json.h"

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <climits>

namespace rigscope::io {

namespace {

using Json = nlohmann::json;

// tinygltf keeps extras and extensions as its own Value tree.
tinygltf::Value toValue(const Json& json)
{
    switch (json.type()) {
    case Json::value_t::boolean: return tinygltf::Value(json.get<bool>());
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
        if (json.get<double>() >= double(INT_MIN) && json.get<double>() <= double(INT_MAX))
            return tinygltf::Value(json.get<int>());
        return tinygltf::Value(json.get<double>());
    case Json::value_t::number_float: return tinygltf::Value(json.get<double>());
    case Json::value_t::string: return tinygltf::Value(json.get<std::string>());
    case Json::value_t::array: {
        tinygltf::Value::Array array;
        for (const Json& item : json)
            array.push_back(toValue(item));
        return tinygltf::Value(std::move(array));
    }
    case Json::value_t::object: {
        tinygltf::Value::Object object;
        for (const auto& [key, item] : json.items())
            object.emplace(key, toValue(item));
        return tinygltf::Value(std::move(object));
    }
    default: return tinygltf::Value();
    }
}

tinygltf::ExtensionMap toExtensions(const Json& object, const char* key)
{
    tinygltf::ExtensionMap extensions;
    const auto found = object.find(key);
    if (found != object.end() && found->is_object())
        for (const auto& [name, value] : found->items())
            extensions.emplace(name, toValue(value));
    return extensions;
}

bool isUntargeted(const Json& channel)
{
    if (!channel.is_object())
        return false;
    const auto target = channel.find("target");
    const auto sampler = channel.find("sampler");
    return target != channel.end() && target->is_object() && !target->contains("node") && sampler != channel.end() &&
           sampler->is_number_integer() && sampler->get<long long>() >= 0 && sampler->get<long long>() <= INT_MAX &&
           target->contains("path") && (*target)["path"].is_string();
}

} // namespace

bool droppedUntargetedChannels(const std::string& err)
{
    return err.find("`node` field is missing in animation.channels.target") != std::string::npos;
}

void restoreUntargetedChannels(tinygltf::Model& model, std::string_view json)
{
    const Json root = Json::parse(json.begin(), json.end(), nullptr, /*allow_exceptions=*/false);
    const auto animations = root.is_object() ? root.find("animations") : root.end();
    if (animations == root.end() || !animations->is_array())
        return;
    for (std::size_t a = 0; a < animations->size() && a < model.animations.size(); ++a) {
        const Json& animation = (*animations)[a];
        const auto channels = animation.is_object() ? animation.find("channels") : animation.end();
        if (channels == animation.end() || !channels->is_array())
            continue;
        std::vector<tinygltf::AnimationChannel>& parsed = model.animations[a].channels;
        for (std::size_t c = 0; c < channels->size(); ++c) {
            const Json& channel = (*channels)[c];
            if (!isUntargeted(channel) || c > parsed.size())
                continue;
            const Json& target = channel["target"];
            tinygltf::AnimationChannel restored;
            restored.sampler = channel["sampler"].get<int>();
            restored.target_node = -1;
            restored.target_path = target["path"].get<std::string>();
            restored.target_extensions = toExtensions(target, "extensions");
            restored.extensions = toExtensions(channel, "extensions");
            if (const auto extras = channel.find("extras"); extras != channel.end())
                restored.extras = toValue(*extras);
            parsed.insert(parsed.begin() + std::ptrdiff_t(c), std::move(restored));
        }
    }
}

bool hasUntargetedChannels(const tinygltf::Model& model)
{
    for (const tinygltf::Animation& animation : model.animations)
        for (const tinygltf::AnimationChannel& channel : animation.channels)
            if (channel.target_node < 0)
                return true;
    return false;
}

Result<std::string> dropUntargetedNodeIndices(std::string bytes, bool binary)
{
    return rewriteSerializedJson(std::move(bytes), binary, [](std::string_view text) -> std::optional<std::string> {
        Json root = Json::parse(text, nullptr, false);
        if (root.is_discarded() || !root.is_object() || !root.contains("animations"))
            return std::nullopt;
        bool changed = false;
        for (Json& animation : root["animations"])
            if (animation.is_object() && animation.contains("channels"))
                for (Json& channel : animation["channels"]) {
                    Json* target = channel.is_object() && channel.contains("target") ? &channel["target"] : nullptr;
                    if (target && target->is_object() && target->contains("node") && (*target)["node"] == -1) {
                        target->erase("node");
                        changed = true;
                    }
                }
        if (!changed)
            return std::nullopt;
        return root.dump(); // compact, as serializeGltfModel writes both .glb and .gltf
    });
}

} // namespace rigscope::io
