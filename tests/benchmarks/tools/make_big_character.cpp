// make_big_character: builds a production-size character for the benchmarks from a real one by repeating
// the skinned primitives of its first skinned mesh N times (each copy displaced a little in the bind
// shape, so no two vertices coincide), keeping the skeleton, skin and clips. Soldier's mesh repeated 60
// times is the 446,040-vertex character of the frame-evaluator issue; the bundled sample repeated 71
// times gives 445,596 vertices.
//
//   make_big_character INPUT.glb OUTPUT.glb (--copies N | --vertices V)
//
// Exit codes: 0 written, 2 bad usage, 3 the input cannot be read or has no skinned mesh, 1 write failed.

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

// The bytes of every element of an accessor, tightly packed (byteStride removed). Sparse accessors are
// not expanded: the inputs this tool is meant for have none on their vertex attributes.
std::vector<unsigned char> packedBytes(const tinygltf::Model& model, int accessorIndex, std::size_t& elementSize)
{
    const tinygltf::Accessor& accessor = model.accessors[std::size_t(accessorIndex)];
    const tinygltf::BufferView& view = model.bufferViews[std::size_t(accessor.bufferView)];
    const tinygltf::Buffer& buffer = model.buffers[std::size_t(view.buffer)];
    elementSize = std::size_t(tinygltf::GetComponentSizeInBytes(std::uint32_t(accessor.componentType)) *
                              tinygltf::GetNumComponentsInType(std::uint32_t(accessor.type)));
    const std::size_t stride = view.byteStride ? view.byteStride : elementSize;
    std::vector<unsigned char> out(elementSize * accessor.count);
    for (std::size_t i = 0; i < accessor.count; ++i)
        std::memcpy(out.data() + i * elementSize,
                    buffer.data.data() + view.byteOffset + accessor.byteOffset + i * stride, elementSize);
    return out;
}

int appendAccessor(tinygltf::Model& model, const tinygltf::Accessor& like, const std::vector<unsigned char>& bytes,
                   std::size_t count, int target)
{
    tinygltf::Buffer& buffer = model.buffers[0];
    while (buffer.data.size() % 4)
        buffer.data.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer.data.size();
    view.byteLength = bytes.size();
    view.target = target;
    buffer.data.insert(buffer.data.end(), bytes.begin(), bytes.end());
    model.bufferViews.push_back(view);
    tinygltf::Accessor accessor = like;
    accessor.bufferView = int(model.bufferViews.size()) - 1;
    accessor.byteOffset = 0;
    accessor.count = count;
    accessor.sparse = {};
    model.accessors.push_back(accessor);
    return int(model.accessors.size()) - 1;
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 5 || (std::strcmp(argv[3], "--copies") != 0 && std::strcmp(argv[3], "--vertices") != 0)) {
        std::fputs("usage: make_big_character INPUT.glb OUTPUT.glb (--copies N | --vertices V)\n", stderr);
        return 2;
    }
    const long amount = std::strtol(argv[4], nullptr, 10);
    if (amount < 1 || amount > 100000000) {
        std::fprintf(stderr, "make_big_character: '%s' is not a count from 1 to 100000000\n", argv[4]);
        return 2;
    }
    tinygltf::Model model;
    tinygltf::TinyGLTF loader;
    std::string error, warning;
    const std::string input = argv[1];
    const bool binary = input.size() > 4 && input.compare(input.size() - 4, 4, ".glb") == 0;
    if (!(binary ? loader.LoadBinaryFromFile(&model, &error, &warning, input)
                 : loader.LoadASCIIFromFile(&model, &error, &warning, input))) {
        std::fprintf(stderr, "make_big_character: %s: %s\n", argv[1], error.c_str());
        return 3;
    }
    int meshIndex = -1;
    for (const tinygltf::Node& node : model.nodes)
        if (node.mesh >= 0 && node.skin >= 0) {
            meshIndex = node.mesh;
            break;
        }
    if (meshIndex < 0 || model.buffers.empty()) {
        std::fprintf(stderr, "make_big_character: %s: no skinned mesh\n", argv[1]);
        return 3;
    }
    tinygltf::Mesh& mesh = model.meshes[std::size_t(meshIndex)];
    std::size_t vertices = 0;
    for (const tinygltf::Primitive& primitive : mesh.primitives)
        vertices += model.accessors[std::size_t(primitive.attributes.at("POSITION"))].count;
    const std::size_t copies =
        std::strcmp(argv[3], "--copies") == 0 ? std::size_t(amount) : (std::size_t(amount) + vertices - 1) / vertices;
    std::size_t total = 0;
    for (tinygltf::Primitive& primitive : mesh.primitives) {
        const int positions = primitive.attributes.at("POSITION");
        const tinygltf::Accessor& positionAccessor = model.accessors[std::size_t(positions)];
        const std::size_t count = positionAccessor.count;
        const double extent = positionAccessor.maxValues.size() == 3
                                  ? std::max({positionAccessor.maxValues[0] - positionAccessor.minValues[0],
                                              positionAccessor.maxValues[1] - positionAccessor.minValues[1],
                                              positionAccessor.maxValues[2] - positionAccessor.minValues[2]})
                                  : 1.0;
        for (auto& [name, accessorIndex] : primitive.attributes) {
            std::size_t size = 0;
            const std::vector<unsigned char> one = packedBytes(model, accessorIndex, size);
            std::vector<unsigned char> all;
            all.reserve(one.size() * copies);
            const tinygltf::Accessor like = model.accessors[std::size_t(accessorIndex)];
            tinygltf::Accessor result = like;
            for (std::size_t c = 0; c < copies; ++c) {
                const std::size_t begin = all.size();
                all.insert(all.end(), one.begin(), one.end());
                if (name == "POSITION") {
                    // A grid of copies 2 % of the mesh's size apart in the bind shape.
                    const float dx = float(0.02 * extent * double(c % 10)), dz = float(0.02 * extent * double(c / 10));
                    for (std::size_t v = 0; v < count; ++v) {
                        float* p = reinterpret_cast<float*>(all.data() + begin + v * size);
                        p[0] += dx;
                        p[2] += dz;
                    }
                }
            }
            if (name == "POSITION" && result.maxValues.size() == 3) {
                result.maxValues[0] += 0.02 * extent * double(std::min<std::size_t>(copies - 1, 9));
                result.maxValues[2] += 0.02 * extent * double((copies - 1) / 10);
            }
            accessorIndex = appendAccessor(model, result, all, count * copies, TINYGLTF_TARGET_ARRAY_BUFFER);
        }
        if (primitive.indices >= 0) {
            std::size_t size = 0;
            const std::vector<unsigned char> one = packedBytes(model, primitive.indices, size);
            const std::size_t indexCount = one.size() / size;
            std::vector<std::uint32_t> all;
            all.reserve(indexCount * copies);
            for (std::size_t c = 0; c < copies; ++c)
                for (std::size_t i = 0; i < indexCount; ++i) {
                    std::uint32_t index = 0;
                    if (size == 1)
                        index = one[i];
                    else if (size == 2)
                        index = reinterpret_cast<const std::uint16_t*>(one.data())[i];
                    else
                        index = reinterpret_cast<const std::uint32_t*>(one.data())[i];
                    all.push_back(index + std::uint32_t(c * count));
                }
            tinygltf::Accessor like = model.accessors[std::size_t(primitive.indices)];
            like.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
            like.minValues.clear();
            like.maxValues.clear();
            std::vector<unsigned char> bytes(all.size() * 4);
            std::memcpy(bytes.data(), all.data(), bytes.size());
            primitive.indices = appendAccessor(model, like, bytes, all.size(), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
        }
        // Morph targets would need the same repetition; the benchmark inputs have none on skinned meshes.
        primitive.targets.clear();
        total += count * copies;
    }
    model.buffers[0].uri.clear();
    if (!loader.WriteGltfSceneToFile(&model, argv[2], true, true, false, true)) {
        std::fprintf(stderr, "make_big_character: %s: could not write\n", argv[2]);
        return 1;
    }
    std::printf("%s: %zu copies, %zu skinned vertices\n", argv[2], copies, total);
    return 0;
}
