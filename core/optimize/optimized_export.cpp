#include "core/optimize/optimized_export.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>

namespace rigscope {

namespace {

const char* const kDraco = "KHR_draco_mesh_compression";
const char* const kInstancing = "EXT_mesh_gpu_instancing";

// Extensions known to hold no index into accessors, bufferViews or buffers, or whose indices we renumber.
bool exportSupportsExtension(const std::string& name)
{
    if (name.rfind("KHR_materials_", 0) == 0)
        return true;
    static const char* const kSupported[] = {"KHR_texture_transform",
                                             "KHR_texture_basisu",
                                             "EXT_texture_webp",
                                             "EXT_texture_avif",
                                             "KHR_lights_punctual",
                                             "KHR_mesh_quantization",
                                             "KHR_xmp_json_ld",
                                             kDraco,
                                             kInstancing};
    return std::any_of(std::begin(kSupported), std::end(kSupported), [&](const char* s) { return name == s; });
}

int componentBytes(int componentType)
{
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    default: return 4;
    }
}

bool matches(const Channel& channel, const tinygltf::AnimationChannel& fileChannel)
{
    return channel.sourceSampler == fileChannel.sampler && channel.targetNode == fileChannel.target_node &&
           fileChannel.target_path == toString(channel.path);
}

// Calls visit(clipChannelIndex or -1, fileChannel) for each file channel, pairing them in order.
// Returns false when some clip channel has no file channel (the character was not imported from this file).
bool pairChannels(const tinygltf::Animation& animation, const Clip& clip,
                  const std::function<void(int, std::size_t)>& visit)
{
    std::size_t next = 0;
    for (std::size_t j = 0; j < animation.channels.size(); ++j) {
        int paired = -1;
        if (next < clip.channels.size() && matches(clip.channels[next], animation.channels[j]))
            paired = static_cast<int>(next++);
        visit(paired, j);
    }
    return next == clip.channels.size();
}

void align4(std::vector<unsigned char>& bytes)
{
    bytes.resize((bytes.size() + 3) & ~std::size_t(3), 0);
}

// Appends the data as one new bufferView of buffer `buffer` (offsets into `bytes`); returns its index.
int appendView(tinygltf::Model& model, std::vector<unsigned char>& bytes, int buffer, const void* data,
               std::size_t length)
{
    align4(bytes);
    tinygltf::BufferView view;
    view.buffer = buffer;
    view.byteOffset = bytes.size();
    view.byteLength = length;
    const auto* p = static_cast<const unsigned char*>(data);
    bytes.insert(bytes.end(), p, p + length);
    model.bufferViews.push_back(view);
    return static_cast<int>(model.bufferViews.size()) - 1;
}

template <typename T>
void quantize(const std::vector<float>& values, float scale, float lo, std::vector<unsigned char>& out)
{
    out.resize(values.size() * sizeof(T));
    for (std::size_t i = 0; i < values.size(); ++i) {
        const float q = std::clamp(std::round(values[i] * scale), lo, scale);
        const T v = static_cast<T>(q);
        std::memcpy(out.data() + i * sizeof(T), &v, sizeof(T));
    }
}

// The values encoded at the source output's component type (spec 3.11: normalized integers).
std::vector<unsigned char> encodeValues(const std::vector<float>& values, int componentType, bool normalized)
{
    std::vector<unsigned char> out;
    if (normalized) {
        switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: quantize<std::int8_t>(values, 127.0f, -127.0f, out); return out;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: quantize<std::uint8_t>(values, 255.0f, 0.0f, out); return out;
        case TINYGLTF_COMPONENT_TYPE_SHORT: quantize<std::int16_t>(values, 32767.0f, -32767.0f, out); return out;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: quantize<std::uint16_t>(values, 65535.0f, 0.0f, out); return out;
        default: break;
        }
    }
    out.resize(values.size() * sizeof(float));
    std::memcpy(out.data(), values.data(), out.size());
    return out;
}

int accessorType(const Channel& channel)
{
    switch (channel.path) {
    case AnimationPath::Translation:
    case AnimationPath::Scale: return TINYGLTF_TYPE_VEC3;
    case AnimationPath::Rotation: return TINYGLTF_TYPE_VEC4;
    case AnimationPath::Weights: return TINYGLTF_TYPE_SCALAR;
    }
    return TINYGLTF_TYPE_SCALAR;
}

// Every accessor index the model refers to (besides accessors' own bufferViews), through `visit(int&)`.
void forEachAccessorReference(tinygltf::Model& model, const std::function<void(int&)>& visit)
{
    for (tinygltf::Mesh& mesh : model.meshes) {
        for (tinygltf::Primitive& primitive : mesh.primitives) {
            for (auto& [name, index] : primitive.attributes)
                visit(index);
            if (primitive.indices >= 0)
                visit(primitive.indices);
            for (auto& target : primitive.targets)
                for (auto& [name, index] : target)
                    visit(index);
        }
    }
    for (tinygltf::Skin& skin : model.skins)
        if (skin.inverseBindMatrices >= 0)
            visit(skin.inverseBindMatrices);
    for (tinygltf::Animation& animation : model.animations) {
        for (tinygltf::AnimationSampler& sampler : animation.samplers) {
            visit(sampler.input);
            visit(sampler.output);
        }
    }
    for (tinygltf::Node& node : model.nodes) {
        auto it = node.extensions.find(kInstancing);
        if (it == node.extensions.end() || !it->second.IsObject() || !it->second.Has("attributes"))
            continue;
        tinygltf::Value::Object extension = it->second.Get<tinygltf::Value::Object>();
        tinygltf::Value::Object attributes = extension["attributes"].Get<tinygltf::Value::Object>();
        for (auto& [name, value] : attributes) {
            int index = value.GetNumberAsInt();
            visit(index);
            value = tinygltf::Value(index);
        }
        extension["attributes"] = tinygltf::Value(std::move(attributes));
        it->second = tinygltf::Value(std::move(extension));
    }
}

// Every bufferView index referred to from outside accessors (images, Draco primitives).
void forEachOuterViewReference(tinygltf::Model& model, const std::function<void(int&)>& visit)
{
    for (tinygltf::Image& image : model.images)
        if (image.bufferView >= 0)
            visit(image.bufferView);
    for (tinygltf::Mesh& mesh : model.meshes) {
        for (tinygltf::Primitive& primitive : mesh.primitives) {
            auto it = primitive.extensions.find(kDraco);
            if (it == primitive.extensions.end() || !it->second.IsObject() || !it->second.Has("bufferView"))
                continue;
            tinygltf::Value::Object extension = it->second.Get<tinygltf::Value::Object>();
            int index = extension["bufferView"].GetNumberAsInt();
            visit(index);
            extension["bufferView"] = tinygltf::Value(index);
            it->second = tinygltf::Value(std::move(extension));
        }
    }
}

void forEachAccessorViewReference(tinygltf::Accessor& accessor, const std::function<void(int&)>& visit)
{
    if (accessor.bufferView >= 0)
        visit(accessor.bufferView);
    if (accessor.sparse.isSparse) {
        visit(accessor.sparse.indices.bufferView);
        visit(accessor.sparse.values.bufferView);
    }
}

// new index of each old one (-1 when dropped), keeping order.
std::vector<int> compactIndices(const std::vector<bool>& drop)
{
    std::vector<int> map(drop.size(), -1);
    int next = 0;
    for (std::size_t i = 0; i < drop.size(); ++i)
        if (!drop[i])
            map[i] = next++;
    return map;
}

template <typename T> void eraseDropped(std::vector<T>& items, const std::vector<bool>& drop)
{
    std::size_t write = 0;
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (drop[i])
            continue;
        if (write != i) // self-move-assignment would empty a vector member
            items[write] = std::move(items[i]);
        ++write;
    }
    items.resize(write);
}

void inBounds(int& index, std::size_t size)
{
    if (index < 0 || static_cast<std::size_t>(index) >= size)
        index = -1;
}

} // namespace

std::vector<std::vector<int>> outputComponentBytes(const GltfDocument& source, const Character& character)
{
    std::vector<std::vector<int>> bytes;
    const tinygltf::Model& model = *source.model;
    for (std::size_t c = 0; c < character.clips.size(); ++c) {
        const Clip& clip = character.clips[c];
        std::vector<int> perChannel(clip.channels.size(), 4);
        if (c < model.animations.size()) {
            const tinygltf::Animation& animation = model.animations[c];
            for (std::size_t i = 0; i < clip.channels.size(); ++i) {
                const int s = clip.channels[i].sourceSampler;
                if (s < 0 || static_cast<std::size_t>(s) >= animation.samplers.size())
                    continue;
                const int output = animation.samplers[static_cast<std::size_t>(s)].output;
                if (output >= 0 && static_cast<std::size_t>(output) < model.accessors.size())
                    perChannel[i] = componentBytes(model.accessors[static_cast<std::size_t>(output)].componentType);
            }
        }
        bytes.push_back(std::move(perChannel));
    }
    return bytes;
}

Result<GltfDocument> buildOptimizedDocument(const GltfDocument& source, const Character& optimized)
{
    auto fail = [&](std::string place, std::string message) {
        return Error{source.path, std::move(place), std::move(message)};
    };
    const tinygltf::Model& original = *source.model;
    for (const std::string& name : original.extensionsUsed)
        if (!exportSupportsExtension(name))
            return fail("extensionsUsed", "cannot write optimized clips: extension " + name +
                                              " may refer to accessors or bufferViews that would be renumbered");
    if (optimized.clips.size() != original.animations.size())
        return fail("animations", "the character has " + std::to_string(optimized.clips.size()) + " clips for " +
                                      std::to_string(original.animations.size()) + " animations");

    GltfDocument result;
    result.path = source.path;
    result.model = std::make_shared<tinygltf::Model>(original);
    tinygltf::Model& model = *result.model;
    const std::size_t oldAccessorCount = model.accessors.size();
    const std::size_t oldViewCount = model.bufferViews.size();

    std::vector<bool> wasAnimationData(oldAccessorCount, false);
    for (const tinygltf::Animation& animation : original.animations)
        for (const tinygltf::AnimationSampler& sampler : animation.samplers)
            for (int index : {sampler.input, sampler.output})
                if (index >= 0 && static_cast<std::size_t>(index) < oldAccessorCount)
                    wasAnimationData[static_cast<std::size_t>(index)] = true;

    // New sampler data goes into a temporary buffer appended after the file's, merged into buffer 0 below.
    const int newDataBuffer = static_cast<int>(model.buffers.size());
    std::vector<unsigned char> newBytes;

    for (std::size_t a = 0; a < model.animations.size(); ++a) {
        tinygltf::Animation& animation = model.animations[a];
        const tinygltf::Animation& sourceAnimation = original.animations[a];
        const Clip& clip = optimized.clips[a];
        std::vector<tinygltf::AnimationSampler> samplers;
        std::vector<int> keptSampler(sourceAnimation.samplers.size(), -1);
        std::string problem;
        const bool paired = pairChannels(sourceAnimation, clip, [&](int clipChannel, std::size_t j) {
            tinygltf::AnimationChannel& fileChannel = animation.channels[j];
            const int oldSampler = fileChannel.sampler;
            const bool validSampler =
                oldSampler >= 0 && static_cast<std::size_t>(oldSampler) < sourceAnimation.samplers.size();
            if (clipChannel < 0) {
                // Not imported: its sampler stays as it was (shared by the channels that used it).
                if (!validSampler)
                    return;
                int& kept = keptSampler[static_cast<std::size_t>(oldSampler)];
                if (kept < 0) {
                    samplers.push_back(sourceAnimation.samplers[static_cast<std::size_t>(oldSampler)]);
                    kept = static_cast<int>(samplers.size()) - 1;
                }
                fileChannel.sampler = kept;
                return;
            }
            const Channel& channel = clip.channels[static_cast<std::size_t>(clipChannel)];
            if (channel.times.empty()) {
                problem = "channels[" + std::to_string(j) + "] has no keys";
                return;
            }
            const tinygltf::AnimationSampler& old = sourceAnimation.samplers[static_cast<std::size_t>(oldSampler)];
            const tinygltf::Accessor& oldOutput = original.accessors[static_cast<std::size_t>(old.output)];

            tinygltf::Accessor input;
            input.bufferView =
                appendView(model, newBytes, newDataBuffer, channel.times.data(), channel.times.size() * sizeof(float));
            input.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
            input.type = TINYGLTF_TYPE_SCALAR;
            input.count = channel.times.size();
            input.minValues = {double(channel.times.front())};
            input.maxValues = {double(channel.times.back())};

            const bool normalized = oldOutput.normalized && oldOutput.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT;
            const std::vector<unsigned char> encoded = encodeValues(
                channel.values, normalized ? oldOutput.componentType : TINYGLTF_COMPONENT_TYPE_FLOAT, normalized);
            tinygltf::Accessor output;
            output.bufferView = appendView(model, newBytes, newDataBuffer, encoded.data(), encoded.size());
            output.componentType = normalized ? oldOutput.componentType : TINYGLTF_COMPONENT_TYPE_FLOAT;
            output.normalized = normalized;
            output.type = accessorType(channel);
            const std::size_t perElement = output.type == TINYGLTF_TYPE_SCALAR ? 1 : std::size_t(channel.components);
            output.count = channel.values.size() / perElement;

            tinygltf::AnimationSampler sampler = old; // keeps extras and extensions
            sampler.input = static_cast<int>(model.accessors.size());
            model.accessors.push_back(std::move(input));
            sampler.output = static_cast<int>(model.accessors.size());
            model.accessors.push_back(std::move(output));
            sampler.interpolation = toString(channel.interpolation);
            samplers.push_back(std::move(sampler));
            fileChannel.sampler = static_cast<int>(samplers.size()) - 1;
        });
        if (!problem.empty())
            return fail("animations[" + std::to_string(a) + "]", problem);
        if (!paired)
            return fail("animations[" + std::to_string(a) + "]",
                        "the clip's channels do not match the animation's channels");
        animation.samplers = std::move(samplers);
    }
    tinygltf::Buffer staging;
    staging.data = std::move(newBytes);
    model.buffers.push_back(std::move(staging));

    // Accessors: drop old sampler data nothing refers to any more.
    std::vector<bool> accessorUsed(model.accessors.size(), false);
    forEachAccessorReference(model, [&](int& index) {
        if (index >= 0 && static_cast<std::size_t>(index) < accessorUsed.size())
            accessorUsed[static_cast<std::size_t>(index)] = true;
    });
    std::vector<bool> dropAccessor(model.accessors.size(), false);
    for (std::size_t i = 0; i < oldAccessorCount; ++i)
        dropAccessor[i] = wasAnimationData[i] && !accessorUsed[i];

    // BufferViews: drop those only dropped accessors used.
    std::vector<bool> viewUsed(model.bufferViews.size(), false);
    std::vector<bool> viewOfDropped(model.bufferViews.size(), false);
    auto markIn = [&](std::vector<bool>& marks) {
        return [&marks](int& index) {
            if (index >= 0 && static_cast<std::size_t>(index) < marks.size())
                marks[static_cast<std::size_t>(index)] = true;
        };
    };
    for (std::size_t i = 0; i < model.accessors.size(); ++i)
        forEachAccessorViewReference(model.accessors[i], markIn(dropAccessor[i] ? viewOfDropped : viewUsed));
    forEachOuterViewReference(model, markIn(viewUsed));
    std::vector<bool> dropView(model.bufferViews.size(), false);
    for (std::size_t i = 0; i < oldViewCount; ++i)
        dropView[i] = viewOfDropped[i] && !viewUsed[i];

    const std::vector<int> accessorMap = compactIndices(dropAccessor);
    const std::vector<int> viewMap = compactIndices(dropView);
    forEachAccessorReference(model, [&](int& index) {
        inBounds(index, accessorMap.size());
        if (index >= 0)
            index = accessorMap[static_cast<std::size_t>(index)];
    });
    auto remapView = [&](int& index) {
        inBounds(index, viewMap.size());
        if (index >= 0)
            index = viewMap[static_cast<std::size_t>(index)];
    };
    for (tinygltf::Accessor& accessor : model.accessors)
        forEachAccessorViewReference(accessor, remapView);
    forEachOuterViewReference(model, remapView);
    eraseDropped(model.accessors, dropAccessor);
    eraseDropped(model.bufferViews, dropView);

    // Buffers: repack from the remaining views; the staged data joins buffer 0.
    const std::size_t fileBuffers = static_cast<std::size_t>(newDataBuffer);
    std::vector<std::vector<unsigned char>> packed(std::max<std::size_t>(fileBuffers, 1));
    for (std::size_t v = 0; v < model.bufferViews.size(); ++v) {
        tinygltf::BufferView& view = model.bufferViews[v];
        if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size())
            return fail("bufferViews[" + std::to_string(v) + "]", "refers to a missing buffer");
        const std::vector<unsigned char>& from = model.buffers[static_cast<std::size_t>(view.buffer)].data;
        if (view.byteOffset + view.byteLength > from.size())
            return fail("bufferViews[" + std::to_string(v) + "]", "range ends past its buffer");
        const std::size_t target = static_cast<std::size_t>(view.buffer) == fileBuffers ? 0 : std::size_t(view.buffer);
        std::vector<unsigned char>& to = packed[target];
        align4(to);
        const std::size_t offset = to.size();
        to.insert(to.end(), from.begin() + static_cast<std::ptrdiff_t>(view.byteOffset),
                  from.begin() + static_cast<std::ptrdiff_t>(view.byteOffset + view.byteLength));
        view.byteOffset = offset;
        view.buffer = static_cast<int>(target);
    }
    model.buffers.pop_back();
    if (model.buffers.empty())
        model.buffers.emplace_back();
    std::vector<bool> dropBuffer(model.buffers.size(), false);
    for (std::size_t b = 0; b < model.buffers.size(); ++b) {
        align4(packed[b]);
        model.buffers[b].data = std::move(packed[b]);
        dropBuffer[b] = model.buffers[b].data.empty(); // a glTF buffer needs byteLength >= 1
    }
    const std::vector<int> bufferMap = compactIndices(dropBuffer);
    for (tinygltf::BufferView& view : model.bufferViews)
        view.buffer = bufferMap[static_cast<std::size_t>(view.buffer)];
    eraseDropped(model.buffers, dropBuffer);
    return result;
}

Result<void> exportOptimizedDocument(const GltfDocument& source, const Character& optimized,
                                     const std::string& outputPath, const ExportOptions& options)
{
    if (!options.allowOverwritingSource) {
        std::error_code ec;
        const bool same = std::filesystem::equivalent(source.path, outputPath, ec);
        if (same && !ec)
            return Error{outputPath, {}, "refusing to overwrite the input file"};
    }
    Result<GltfDocument> document = buildOptimizedDocument(source, optimized);
    if (!document)
        return document.error();
    return writeGltfDocument(*document, outputPath);
}

} // namespace rigscope
