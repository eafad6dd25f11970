#include "core/optimize/optimized_export.h"

#include "core/output/input_protection.h"

#include "core/io/gltf_writer.h"
#include "core/optimize/output_quantization.h"
#include "core/profile/vrm_meta.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <set>
#include <string_view>
#include <unordered_map>

namespace rigscope {

namespace {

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

bool validIndex(int index, std::size_t size)
{
    return index >= 0 && static_cast<std::size_t>(index) < size;
}

// The file channels the importer turned into clip channels, in order (it skips channels without a node).
std::vector<std::size_t> importedChannels(const tinygltf::Animation& animation)
{
    std::vector<std::size_t> channels;
    for (std::size_t j = 0; j < animation.channels.size(); ++j)
        if (animation.channels[j].target_node >= 0)
            channels.push_back(j);
    return channels;
}

const tinygltf::AnimationSampler* samplerOf(const tinygltf::Animation& animation, std::size_t fileChannel)
{
    const int s = animation.channels[fileChannel].sampler;
    return validIndex(s, animation.samplers.size()) ? &animation.samplers[static_cast<std::size_t>(s)] : nullptr;
}

// The encoding a channel's output is written with: the source's normalized integer type when it had one,
// normalized SHORT for quantizable channels when quantizing, else float.
struct OutputEncoding {
    int componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    bool normalized = false;
};

OutputEncoding outputEncoding(const tinygltf::Accessor* sourceOutput, const Channel& channel, bool quantize)
{
    if (sourceOutput && sourceOutput->normalized && sourceOutput->componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
        return {sourceOutput->componentType, true};
    if (quantize && quantizableOutput(channel))
        return {TINYGLTF_COMPONENT_TYPE_SHORT, true};
    return {};
}

template <typename T>
void quantize(std::span<const float> values, float scale, float lo, std::vector<unsigned char>& out)
{
    out.resize(values.size() * sizeof(T));
    for (std::size_t i = 0; i < values.size(); ++i) {
        const float q = std::clamp(std::round(values[i] * scale), lo, scale);
        const T v = static_cast<T>(q);
        std::memcpy(out.data() + i * sizeof(T), &v, sizeof(T));
    }
}

// The values at the given encoding (spec 3.11: normalized integers).
void encodeValues(std::span<const float> values, OutputEncoding encoding, std::vector<unsigned char>& out)
{
    if (encoding.normalized) {
        switch (encoding.componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: quantize<std::int8_t>(values, 127.0f, -127.0f, out); return;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: quantize<std::uint8_t>(values, 255.0f, 0.0f, out); return;
        case TINYGLTF_COMPONENT_TYPE_SHORT: quantize<std::int16_t>(values, 32767.0f, -32767.0f, out); return;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: quantize<std::uint16_t>(values, 65535.0f, 0.0f, out); return;
        default: break;
        }
    }
    out.resize(values.size() * sizeof(float));
    if (!values.empty())
        std::memcpy(out.data(), values.data(), out.size());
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

std::uint64_t accessorBytes(const tinygltf::Accessor& accessor)
{
    const int components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(accessor.type));
    return std::uint64_t(accessor.count) * std::uint64_t(std::max(components, 0)) *
           std::uint64_t(componentBytes(accessor.componentType));
}

std::uint64_t fnv1a(std::string_view bytes, std::uint64_t seed)
{
    std::uint64_t h = 1469598103934665603ull ^ seed;
    for (unsigned char c : bytes) {
        h ^= c;
        h *= 1099511628211ull;
    }
    return h;
}

// Appends accessors for new animation data to one bufferView at the end of buffer 0, reusing an accessor
// whose type and bytes are equal. Storage ids short-cut the comparison for arrays the character shares.
class AnimationDataPool {
public:
    AnimationDataPool(tinygltf::Model& model) : m_model(model)
    {
        if (m_model.buffers.empty())
            m_model.buffers.emplace_back();
        std::vector<unsigned char>& bytes = m_model.buffers[0].data;
        bytes.resize((bytes.size() + 3) & ~std::size_t(3), 0);
        m_start = bytes.size();
        m_view = static_cast<int>(m_model.bufferViews.size());
        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteOffset = m_start;
        m_model.bufferViews.push_back(view);
    }

    int times(const SharedFloats& times)
    {
        const auto cached = m_byStorage.find({times.storageId(), -1});
        if (cached != m_byStorage.end())
            return cached->second;
        encodeValues(times.span(), {}, m_scratch);
        tinygltf::Accessor accessor;
        accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
        accessor.type = TINYGLTF_TYPE_SCALAR;
        accessor.count = times.size();
        accessor.minValues = {double(times.front())};
        accessor.maxValues = {double(times.back())};
        const int index = add(std::move(accessor));
        m_byStorage[{times.storageId(), -1}] = index;
        return index;
    }

    int values(const Channel& channel, OutputEncoding encoding)
    {
        const int tag = (encoding.componentType * 2 + (encoding.normalized ? 1 : 0)) * 64 + accessorType(channel);
        const auto cached = m_byStorage.find({channel.values.storageId(), tag});
        if (cached != m_byStorage.end())
            return cached->second;
        encodeValues(channel.values.span(), encoding, m_scratch);
        tinygltf::Accessor accessor;
        accessor.componentType = encoding.componentType;
        accessor.normalized = encoding.normalized;
        accessor.type = accessorType(channel);
        const std::size_t perElement = accessor.type == TINYGLTF_TYPE_SCALAR ? 1 : std::size_t(channel.components);
        accessor.count = channel.values.size() / perElement;
        const int index = add(std::move(accessor));
        m_byStorage[{channel.values.storageId(), tag}] = index;
        return index;
    }

    void finish()
    {
        tinygltf::BufferView& view = m_model.bufferViews[static_cast<std::size_t>(m_view)];
        view.byteLength = m_model.buffers[0].data.size() - m_start;
    }

private:
    // Reuses an accessor with equal type and bytes, or appends m_scratch as a new one.
    int add(tinygltf::Accessor accessor)
    {
        std::vector<unsigned char>& bytes = m_model.buffers[0].data;
        const std::string_view data(reinterpret_cast<const char*>(m_scratch.data()), m_scratch.size());
        const std::uint64_t seed = std::uint64_t(accessor.componentType) * 131 + std::uint64_t(accessor.type) * 7 +
                                   (accessor.normalized ? 1 : 0);
        const std::uint64_t hash = fnv1a(data, seed);
        for (auto [it, end] = m_byContent.equal_range(hash); it != end; ++it) {
            const tinygltf::Accessor& other = m_model.accessors[static_cast<std::size_t>(it->second)];
            if (other.componentType != accessor.componentType || other.type != accessor.type ||
                other.normalized != accessor.normalized || other.count != accessor.count)
                continue;
            const unsigned char* stored = bytes.data() + m_start + other.byteOffset;
            if (std::memcmp(stored, m_scratch.data(), m_scratch.size()) == 0)
                return it->second;
        }
        bytes.resize((bytes.size() + 3) & ~std::size_t(3), 0);
        accessor.bufferView = m_view;
        accessor.byteOffset = bytes.size() - m_start;
        bytes.insert(bytes.end(), m_scratch.begin(), m_scratch.end());
        const int index = static_cast<int>(m_model.accessors.size());
        m_model.accessors.push_back(std::move(accessor));
        m_byContent.emplace(hash, index);
        return index;
    }

    tinygltf::Model& m_model;
    std::size_t m_start = 0; // where the new bufferView starts in buffer 0
    int m_view = -1;
    std::vector<unsigned char> m_scratch;
    std::map<std::pair<const void*, int>, int> m_byStorage;
    std::unordered_multimap<std::uint64_t, int> m_byContent;
};

// Accessor bytes per track, each accessor counted once, for the first track (in file order) that uses it.
void attributeBytes(const tinygltf::Model& model, const Character& character,
                    const std::function<void(std::size_t, std::size_t, std::uint64_t)>& set)
{
    std::set<int> counted;
    auto once = [&](int accessor) -> std::uint64_t {
        if (!validIndex(accessor, model.accessors.size()) || !counted.insert(accessor).second)
            return 0;
        return accessorBytes(model.accessors[static_cast<std::size_t>(accessor)]);
    };
    for (std::size_t c = 0; c < character.clips.size() && c < model.animations.size(); ++c) {
        const tinygltf::Animation& animation = model.animations[c];
        const std::vector<std::size_t> channels = importedChannels(animation);
        for (std::size_t i = 0; i < character.clips[c].channels.size() && i < channels.size(); ++i) {
            const tinygltf::AnimationSampler* sampler = samplerOf(animation, channels[i]);
            if (sampler)
                set(c, i, once(sampler->input) + once(sampler->output));
        }
    }
}

std::uint64_t timeAccessorCount(const tinygltf::Model& model)
{
    std::set<int> inputs;
    for (const tinygltf::Animation& animation : model.animations)
        for (std::size_t j : importedChannels(animation))
            if (const tinygltf::AnimationSampler* sampler = samplerOf(animation, j))
                inputs.insert(sampler->input);
    return inputs.size();
}

} // namespace

std::vector<std::vector<int>> outputComponentBytes(const GltfDocument& source, const Character& character,
                                                   bool quantize)
{
    std::vector<std::vector<int>> bytes;
    const tinygltf::Model& model = *source.model;
    for (std::size_t c = 0; c < character.clips.size(); ++c) {
        const Clip& clip = character.clips[c];
        std::vector<int> perChannel(clip.channels.size(), 4);
        for (std::size_t i = 0; i < clip.channels.size(); ++i) {
            const tinygltf::Accessor* output = nullptr;
            if (c < model.animations.size()) {
                const tinygltf::Animation& animation = model.animations[c];
                const int s = clip.channels[i].sourceSampler;
                if (validIndex(s, animation.samplers.size())) {
                    const int o = animation.samplers[static_cast<std::size_t>(s)].output;
                    if (validIndex(o, model.accessors.size()))
                        output = &model.accessors[static_cast<std::size_t>(o)];
                }
            }
            perChannel[i] = componentBytes(outputEncoding(output, clip.channels[i], quantize).componentType);
        }
        bytes.push_back(std::move(perChannel));
    }
    return bytes;
}

Result<GltfDocument> buildOptimizedDocument(const GltfDocument& source, const Character& optimized,
                                            const ExportSettings& settings)
{
    auto fail = [&](std::string place, std::string message) {
        return Error{source.path, std::move(place), std::move(message)};
    };
    const tinygltf::Model& original = *source.model;
    if (optimized.clips.size() != original.animations.size())
        return fail("animations", "the character has " + std::to_string(optimized.clips.size()) + " clips for " +
                                      std::to_string(original.animations.size()) + " animations");

    GltfDocument result = source;
    tinygltf::Model& model = *result.model;
    // Before the new animation data exists: merged into an old accessor, a new one would keep the old
    // bufferView alive beside its own bytes in the new one.
    io::mergeIdenticalAccessors(model);
    AnimationDataPool pool(model);
    for (std::size_t a = 0; a < model.animations.size(); ++a) {
        tinygltf::Animation& animation = model.animations[a];
        const tinygltf::Animation& sourceAnimation = original.animations[a];
        const Clip& clip = optimized.clips[a];
        const std::string place = "animations[" + std::to_string(a) + "]";
        const std::vector<std::size_t> imported = importedChannels(sourceAnimation);
        if (imported.size() != clip.channels.size())
            return fail(place, "the clip's channels do not match the animation's channels");
        std::vector<tinygltf::AnimationSampler> samplers;
        std::vector<int> keptSampler(sourceAnimation.samplers.size(), -1);
        std::map<std::tuple<int, int, std::string>, int> samplerOfData; // (input, output, interpolation)
        std::size_t next = 0;
        for (std::size_t j = 0; j < animation.channels.size(); ++j) {
            tinygltf::AnimationChannel& fileChannel = animation.channels[j];
            const int oldSampler = fileChannel.sampler;
            if (!validIndex(oldSampler, sourceAnimation.samplers.size()))
                return fail(place + ".channels[" + std::to_string(j) + "]", "refers to a missing sampler");
            const tinygltf::AnimationSampler& old = sourceAnimation.samplers[static_cast<std::size_t>(oldSampler)];
            if (next >= imported.size() || imported[next] != j) {
                // Not imported: its sampler stays as it was (shared by the channels that used it).
                int& kept = keptSampler[static_cast<std::size_t>(oldSampler)];
                if (kept < 0) {
                    samplers.push_back(old);
                    kept = static_cast<int>(samplers.size()) - 1;
                }
                fileChannel.sampler = kept;
                continue;
            }
            const Channel& channel = clip.channels[next++];
            if (channel.sourceSampler != oldSampler || channel.targetNode != fileChannel.target_node ||
                fileChannel.target_path != toString(channel.path))
                return fail(place, "the clip's channels do not match the animation's channels");
            if (channel.times.empty())
                return fail(place + ".channels[" + std::to_string(j) + "]", "has no keys");
            const tinygltf::Accessor* oldOutput = validIndex(old.output, original.accessors.size())
                                                      ? &original.accessors[std::size_t(old.output)]
                                                      : nullptr;
            const int input = pool.times(channel.times);
            const int output = pool.values(channel, outputEncoding(oldOutput, channel, settings.quantize));
            const std::string interpolation = toString(channel.interpolation);
            const auto key = std::make_tuple(input, output, interpolation);
            const bool plain = old.extras.Type() == tinygltf::NULL_TYPE && old.extensions.empty();
            if (auto same = samplerOfData.find(key); plain && same != samplerOfData.end()) {
                fileChannel.sampler = same->second;
                continue;
            }
            tinygltf::AnimationSampler sampler = old; // keeps extras and extensions
            sampler.input = input;
            sampler.output = output;
            sampler.interpolation = interpolation;
            samplers.push_back(std::move(sampler));
            fileChannel.sampler = static_cast<int>(samplers.size()) - 1;
            if (plain)
                samplerOfData.emplace(key, fileChannel.sampler);
        }
        animation.samplers = std::move(samplers);
    }
    pool.finish();
    if (Result<void> compacted = io::compactGltfModel(model, source.path); !compacted)
        return compacted.error();
    return result;
}

Result<void> measureExportBytes(const GltfDocument& source, const Character& optimized, FileStats& stats,
                                const ExportSettings& settings)
{
    Result<GltfDocument> built = buildOptimizedDocument(source, optimized, settings);
    if (!built)
        return built.error();
    Result<std::string> bytes = io::serializeGltfModel(*built->model, settings.binary, source.path);
    if (!bytes)
        return bytes.error();
    for (ClipStats& clip : stats.clips)
        for (TrackStats& track : clip.tracks)
            track.bytesBefore = track.bytesAfter = 0;
    auto track = [&](std::size_t c, std::size_t i) -> TrackStats* {
        if (c >= stats.clips.size() || i >= stats.clips[c].tracks.size())
            return nullptr;
        return &stats.clips[c].tracks[i];
    };
    attributeBytes(*source.model, optimized, [&](std::size_t c, std::size_t i, std::uint64_t b) {
        if (TrackStats* t = track(c, i))
            t->bytesBefore = b;
    });
    attributeBytes(*built->model, optimized, [&](std::size_t c, std::size_t i, std::uint64_t b) {
        if (TrackStats* t = track(c, i))
            t->bytesAfter = b;
    });
    stats.recomputeTotals();
    stats.fileBytesBefore = io::gltfFileBytesOnDisk(*source.model, source.path);
    stats.fileBytesAfter = bytes->size();
    stats.timeAccessorsBefore = timeAccessorCount(*source.model);
    stats.timeAccessorsAfter = timeAccessorCount(*built->model);
    return {};
}

Result<void> exportOptimizedDocument(const GltfDocument& source, const Character& optimized,
                                     const std::string& outputPath, const ExportOptions& options,
                                     std::vector<std::string>* findings)
{
    GltfWriteOptions write;
    if (options.allowOverwritingSource)
        write.mayReplaceInput = source.path;
    // Refused before the optimized document is built: the writer checks again when it writes.
    if (Result<void> allowed = checkOutputDestination(outputPath, write.mayReplaceInput); !allowed)
        return allowed;
    if (Result<std::optional<std::string>> licence = checkVrmModificationLicence(source, options.writeDespiteLicence);
        !licence)
        return licence.error();
    ExportSettings settings;
    settings.quantize = options.quantize;
    Result<GltfDocument> document = buildOptimizedDocument(source, optimized, settings);
    if (!document)
        return document.error();
    return writeGltfDocument(*document, outputPath, write, findings);
}

} // namespace rigscope
