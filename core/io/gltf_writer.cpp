#include "core/io/gltf_writer.h"

#include "core/output/atomic_write.h"
#include "core/io/empty_objects.h"
#include "core/io/empty_values.h"
#include "core/io/image_embedding.h"
#include "core/output/input_protection.h"

#include "core/io/gltf_document.h"
#include "core/io/image_passthrough.h"
#include "core/io/serialized_json.h"
#include "core/io/untargeted_channels.h"

#include <QDir>
#include <QFileInfo>
#include <QSaveFile>

#include <tiny_gltf.h>

#include <algorithm>
#include <cassert>
#include <functional>
#include <new>
#include <optional>
#include <sstream>
#include <string_view>
#include <unordered_map>

namespace rigscope {

namespace io {

namespace {

const char* const kDraco = "KHR_draco_mesh_compression";
const char* const kInstancing = "EXT_mesh_gpu_instancing";

// Extensions known to hold no index into accessors, bufferViews or buffers, or whose indices we renumber.
// VRM's (checked against their schemas) refer to nodes, meshes, morph targets, materials, textures and
// images, which compaction neither drops nor renumbers.
bool compactionSupportsExtension(const std::string& name)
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
                                             kInstancing,
                                             "VRM",
                                             "VRMC_vrm",
                                             "VRMC_springBone",
                                             "VRMC_node_constraint",
                                             "VRMC_materials_mtoon"};
    return std::any_of(std::begin(kSupported), std::end(kSupported), [&](const char* s) { return name == s; });
}

// Calls visit(int&) on one integer member of an extension object, writing the visited value back (tinygltf
// Values are immutable in place).
void visitExtensionIndex(tinygltf::ExtensionMap& extensions, const char* extension, const char* key,
                         const std::function<void(int&)>& visit)
{
    auto it = extensions.find(extension);
    if (it == extensions.end() || !it->second.IsObject() || !it->second.Has(key))
        return;
    tinygltf::Value::Object object = it->second.Get<tinygltf::Value::Object>();
    int index = object[key].GetNumberAsInt();
    visit(index);
    object[key] = tinygltf::Value(index);
    it->second = tinygltf::Value(std::move(object));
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
    for (tinygltf::Mesh& mesh : model.meshes)
        for (tinygltf::Primitive& primitive : mesh.primitives)
            visitExtensionIndex(primitive.extensions, kDraco, "bufferView", visit);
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

// New index of each old one (-1 when dropped), keeping order.
std::vector<int> compactIndices(const std::vector<bool>& keep)
{
    std::vector<int> map(keep.size(), -1);
    int next = 0;
    for (std::size_t i = 0; i < keep.size(); ++i)
        if (keep[i])
            map[i] = next++;
    return map;
}

template <typename T> void eraseDropped(std::vector<T>& items, const std::vector<bool>& keep)
{
    std::size_t write = 0;
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (!keep[i])
            continue;
        if (write != i) // self-move-assignment would empty a vector member
            items[write] = std::move(items[i]);
        ++write;
    }
    items.resize(write);
}

std::function<void(int&)> markIn(std::vector<bool>& marks)
{
    return [&marks](int& index) {
        if (index >= 0 && static_cast<std::size_t>(index) < marks.size())
            marks[static_cast<std::size_t>(index)] = true;
    };
}

std::function<void(int&)> remapIn(const std::vector<int>& map)
{
    return [&map](int& index) {
        index = index >= 0 && static_cast<std::size_t>(index) < map.size() ? map[static_cast<std::size_t>(index)] : -1;
    };
}

void align4(std::vector<unsigned char>& bytes)
{
    bytes.resize((bytes.size() + 3) & ~std::size_t(3), 0);
}

// The bytes of a non-sparse accessor whose elements are tightly packed, or empty when it is not one.
std::string_view packedAccessorBytes(const tinygltf::Model& model, const tinygltf::Accessor& accessor)
{
    if (accessor.sparse.isSparse || accessor.bufferView < 0 ||
        static_cast<std::size_t>(accessor.bufferView) >= model.bufferViews.size())
        return {};
    const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(accessor.bufferView)];
    const int components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(accessor.type));
    const int componentBytes = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(accessor.componentType));
    if (components <= 0 || componentBytes <= 0 || view.buffer < 0 ||
        static_cast<std::size_t>(view.buffer) >= model.buffers.size())
        return {};
    const std::size_t element = std::size_t(components) * std::size_t(componentBytes);
    if (view.byteStride != 0 && view.byteStride != element)
        return {};
    const std::vector<unsigned char>& data = model.buffers[static_cast<std::size_t>(view.buffer)].data;
    const std::size_t length = accessor.count * element;
    const std::size_t offset = view.byteOffset + accessor.byteOffset;
    if (length == 0 || accessor.byteOffset + length > view.byteLength || offset > data.size() ||
        length > data.size() - offset)
        return {};
    return {reinterpret_cast<const char*>(data.data() + offset), length};
}

bool sameDescription(const tinygltf::Accessor& a, const tinygltf::Accessor& b)
{
    return a.componentType == b.componentType && a.type == b.type && a.normalized == b.normalized &&
           a.count == b.count && a.minValues == b.minValues && a.maxValues == b.maxValues && a.name == b.name &&
           a.extras == b.extras && a.extensions == b.extensions;
}

} // namespace

std::size_t mergeIdenticalAccessors(tinygltf::Model& model)
{
    std::vector<int> target(model.accessors.size());
    std::unordered_multimap<std::size_t, int> byContent;
    std::size_t merged = 0;
    for (std::size_t i = 0; i < model.accessors.size(); ++i) {
        target[i] = static_cast<int>(i);
        const std::string_view bytes = packedAccessorBytes(model, model.accessors[i]);
        if (bytes.empty())
            continue;
        const std::size_t hash = std::hash<std::string_view>{}(bytes);
        for (auto [it, end] = byContent.equal_range(hash); it != end; ++it) {
            const tinygltf::Accessor& earlier = model.accessors[static_cast<std::size_t>(it->second)];
            if (sameDescription(earlier, model.accessors[i]) && packedAccessorBytes(model, earlier) == bytes) {
                target[i] = it->second;
                ++merged;
                break;
            }
        }
        if (target[i] == static_cast<int>(i))
            byContent.emplace(hash, static_cast<int>(i));
    }
    if (merged > 0)
        forEachAccessorReference(model, remapIn(target));
    return merged;
}

Result<void> compactGltfModel(tinygltf::Model& model, const std::string& file)
{
    for (const std::string& name : model.extensionsUsed)
        if (!compactionSupportsExtension(name))
            return Error{file, "extensionsUsed",
                         "cannot rewrite the file: extension " + name +
                             " may refer to accessors or bufferViews that would be renumbered"};

    // Checked on the file's own indices, before anything is renumbered or changed.
    for (std::size_t v = 0; v < model.bufferViews.size(); ++v) {
        const tinygltf::BufferView& view = model.bufferViews[v];
        if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size())
            return Error{file, "bufferViews[" + std::to_string(v) + "]", "refers to a missing buffer"};
        const std::size_t size = model.buffers[static_cast<std::size_t>(view.buffer)].data.size();
        if (view.byteOffset > size || view.byteLength > size - view.byteOffset)
            return Error{file, "bufferViews[" + std::to_string(v) + "]", "range ends past its buffer"};
    }

    std::vector<bool> keepAccessor(model.accessors.size(), false);
    forEachAccessorReference(model, markIn(keepAccessor));
    std::vector<bool> keepView(model.bufferViews.size(), false);
    for (std::size_t i = 0; i < model.accessors.size(); ++i)
        if (keepAccessor[i])
            forEachAccessorViewReference(model.accessors[i], markIn(keepView));
    forEachOuterViewReference(model, markIn(keepView));

    const std::vector<int> accessorMap = compactIndices(keepAccessor);
    const std::vector<int> viewMap = compactIndices(keepView);
    forEachAccessorReference(model, remapIn(accessorMap));
    eraseDropped(model.accessors, keepAccessor);
    for (tinygltf::Accessor& accessor : model.accessors)
        forEachAccessorViewReference(accessor, remapIn(viewMap));
    forEachOuterViewReference(model, remapIn(viewMap));
    eraseDropped(model.bufferViews, keepView);

    std::vector<std::vector<unsigned char>> packed(model.buffers.size());
    for (std::size_t v = 0; v < model.bufferViews.size(); ++v) {
        tinygltf::BufferView& view = model.bufferViews[v];
        const std::vector<unsigned char>& from = model.buffers[static_cast<std::size_t>(view.buffer)].data;
        std::vector<unsigned char>& to = packed[static_cast<std::size_t>(view.buffer)];
        align4(to);
        const std::size_t offset = to.size();
        const auto first = from.begin() + static_cast<std::ptrdiff_t>(view.byteOffset);
        to.insert(to.end(), first, first + static_cast<std::ptrdiff_t>(view.byteLength));
        view.byteOffset = offset;
    }
    std::vector<bool> keepBuffer(model.buffers.size(), false);
    for (std::size_t b = 0; b < model.buffers.size(); ++b) {
        align4(packed[b]);
        model.buffers[b].data = std::move(packed[b]);
        keepBuffer[b] = !model.buffers[b].data.empty();
    }
    const std::vector<int> bufferMap = compactIndices(keepBuffer);
    for (tinygltf::BufferView& view : model.bufferViews)
        view.buffer = bufferMap[static_cast<std::size_t>(view.buffer)];
    eraseDropped(model.buffers, keepBuffer);
    return {};
}

bool isBinaryGltfPath(const std::string& path)
{
    return QString::fromStdString(path).endsWith(QLatin1String(".glb"), Qt::CaseInsensitive);
}

Result<std::string> serializeGltfModel(const tinygltf::Model& model, bool binary, const std::string& file)
{
    try {
        tinygltf::TinyGLTF writer;
        writer.SetImageWriter(&writeImageAsRead, nullptr);
        std::ostringstream stream;
        bool ok = false;
        // tinygltf puts buffer 0 into the BIN chunk only when it has no uri; a buffer read from an external
        // .bin or a data URI would otherwise be embedded as base64 inside the GLB.
        const bool clearUri = binary && !model.buffers.empty() && !model.buffers[0].uri.empty();
        const bool emptyValues = hasEmptyValues(model);
        if (clearUri || emptyValues) {
            tinygltf::Model copy = model;
            if (clearUri)
                copy.buffers[0].uri.clear();
            if (emptyValues)
                markEmptyValues(copy);
            ok = writer.WriteGltfSceneToStream(&copy, stream, false, binary);
        } else {
            ok = writer.WriteGltfSceneToStream(&model, stream, false, binary);
        }
        if (!ok)
            return Error{file, {}, "tinygltf could not serialise the document"};
        std::string serialized = stream.str();
        if (emptyValues) { // tinygltf writes them as null, or not at all (core/io/empty_values.h)
            Result<std::string> values = restoreEmptyValues(std::move(serialized), binary);
            if (!values)
                return Error{file, values.error().place, values.error().message};
            serialized = std::move(*values);
        }
        // tinygltf writes an element with no properties (`"scenes": [{}]`) as null, which no reader accepts.
        Result<std::string> restored = restoreEmptyObjects(std::move(serialized), binary);
        if (!restored)
            return Error{file, restored.error().place, restored.error().message};
        if (hasUntargetedChannels(model)) {
            restored = dropUntargetedNodeIndices(std::move(*restored), binary);
            if (!restored)
                return Error{file, restored.error().place, restored.error().message};
        }
        Result<std::string> compact = rewriteSerializedJson(
            std::move(*restored), binary,
            [](std::string_view json) -> std::optional<std::string> { return compactJsonNumbers(json); });
        if (!compact)
            return Error{file, compact.error().place, compact.error().message};
        return compact;
    } catch (const std::bad_alloc&) {
        return Error{file, {}, "out of memory while serialising"};
    } catch (const std::exception& e) {
        return Error{file, {}, std::string("serialising failed: ") + e.what()};
    }
}

std::uint64_t gltfFileBytesOnDisk(const tinygltf::Model& model, const std::string& path)
{
    const QFileInfo info(QString::fromStdString(path));
    if (!info.isFile())
        return 0;
    std::uint64_t bytes = static_cast<std::uint64_t>(info.size());
    for (const tinygltf::Buffer& buffer : model.buffers) {
        if (buffer.uri.empty() || buffer.uri.rfind("data:", 0) == 0)
            continue;
        const QFileInfo external(info.absoluteDir(), QString::fromStdString(buffer.uri));
        if (external.isFile())
            bytes += static_cast<std::uint64_t>(external.size());
    }
    return bytes;
}

} // namespace io

Result<void> writeGltfDocument(const GltfDocument& document, const std::string& path, const GltfWriteOptions& options,
                               std::vector<std::string>* findings)
{
    assert(document.model);
    const bool binary = options.binary || io::isBinaryGltfPath(path);
    // Checked first: a refused destination is not worth serialising a large model for.
    if (Result<void> allowed = checkOutputDestination(path, options.mayReplaceInput); !allowed)
        return allowed;
    std::optional<GltfModel> embedded;
    const bool relativeImages =
        std::any_of(document.model->images.begin(), document.model->images.end(), [](const tinygltf::Image& image) {
            return !image.uri.empty() && image.uri.rfind("data:", 0) != 0;
        });
    if (relativeImages && io::writtenToAnotherFolder(document.path, path)) {
        embedded.emplace(*document.model); // a copy only when there is something to embed
        const io::ImageEmbedding embedding = io::embedExternalImages(**embedded, binary, document.path);
        if (embedding.embedded.empty() && embedding.missing.empty())
            embedded.reset();
        if (findings)
            for (std::string& line : io::describeImageEmbedding(embedding))
                findings->push_back(std::move(line));
    }
    Result<std::string> bytes = io::serializeGltfModel(embedded ? **embedded : *document.model, binary, path);
    if (!bytes)
        return bytes.error();
    return writeFileAtomically(path, *bytes, {options.mayReplaceInput});
}

} // namespace rigscope
