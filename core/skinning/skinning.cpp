#include "core/skinning/skinning.h"

#include <algorithm>
#include <array>
#include <cassert>

namespace rigscope {

namespace {

void appendPrimitive(const Primitive& primitive, SkinnedMeshData& out, bool withNormals)
{
    const auto base = static_cast<std::uint32_t>(out.vertexCount());
    for (std::size_t v = 0; v < primitive.vertexCount(); ++v) {
        const glm::vec3& p = primitive.positions[v];
        out.positions.insert(out.positions.end(), {p.x, p.y, p.z});
        if (withNormals) {
            const glm::vec3& n = primitive.normals[v];
            out.normals.insert(out.normals.end(), {n.x, n.y, n.z});
        }
        // Sorting by decreasing weight lets the kernel stop at the first zero weight; a zero-weight slot
        // repeats the first joint so that no index the kernel might read is ever out of range.
        std::array<std::pair<float, std::uint16_t>, 4> influences;
        for (int k = 0; k < 4; ++k)
            influences[k] = {std::max(primitive.weights[v][k], 0.0f), primitive.joints[v][k]};
        // A stable insertion sort of four: std::stable_sort would allocate a temporary buffer per vertex.
        for (std::size_t i = 1; i < influences.size(); ++i)
            for (std::size_t k = i; k > 0 && influences[k].first > influences[k - 1].first; --k)
                std::swap(influences[k], influences[k - 1]);
        for (int k = 0; k < 4; ++k) {
            const bool used = influences[k].first > 0.0f;
            out.joints.push_back(used ? influences[k].second : influences[0].second);
            out.weights.push_back(used ? influences[k].first : 0.0f);
        }
    }
    if (primitive.mode == 4)
        for (std::uint32_t index : primitive.indices)
            out.indices.push_back(base + index);
}

} // namespace

void updateBlockInfluences(SkinnedMeshData& mesh)
{
    const std::size_t n = mesh.vertexCount();
    mesh.blockInfluences.assign((n + kSkinBlock - 1) / kSkinBlock, 1);
    for (std::size_t v = 0; v < n; ++v) {
        std::uint8_t used = 1;
        for (std::uint8_t k = 1; k < 4; ++k)
            if (mesh.weights[4 * v + k] != 0.0f)
                used = std::uint8_t(k + 1);
        std::uint8_t& block = mesh.blockInfluences[v / kSkinBlock];
        block = std::max(block, used);
    }
    mesh.blockRigid.assign(mesh.blockInfluences.size(), 0);
    for (std::size_t b = 0; (b + 1) * kSkinBlock <= n; ++b) {
        const std::size_t first = b * kSkinBlock;
        bool rigid = true;
        for (std::size_t v = first; v < first + kSkinBlock && rigid; ++v)
            rigid = mesh.weights[4 * v] == 1.0f && mesh.weights[4 * v + 1] == 0.0f &&
                    mesh.weights[4 * v + 2] == 0.0f && mesh.weights[4 * v + 3] == 0.0f &&
                    mesh.joints[4 * v] == mesh.joints[4 * first];
        mesh.blockRigid[b] = std::uint8_t(rigid);
    }
}

std::vector<SkinnedMeshData> buildSkinnedMeshData(const Character& character)
{
    std::vector<SkinnedMeshData> result;
    for (int nodeIndex : character.skinnedMeshNodes()) {
        const Node& node = character.nodes[nodeIndex];
        const Mesh& mesh = character.meshes[node.mesh];
        SkinnedMeshData data;
        data.node = nodeIndex;
        data.mesh = node.mesh;
        data.skin = node.skin;
        data.jointCount = character.skins[node.skin].joints.size();
        bool allNormals = true;
        std::size_t vertices = 0;
        for (const Primitive& primitive : mesh.primitives) {
            if (!primitive.isSkinned())
                continue;
            vertices += primitive.vertexCount();
            allNormals = allNormals && primitive.normals.size() == primitive.vertexCount();
        }
        data.positions.reserve(3 * vertices);
        data.joints.reserve(4 * vertices);
        data.weights.reserve(4 * vertices);
        if (allNormals)
            data.normals.reserve(3 * vertices);
        for (const Primitive& primitive : mesh.primitives)
            if (primitive.isSkinned())
                appendPrimitive(primitive, data, allNormals);
        updateBlockInfluences(data);
        result.push_back(std::move(data));
    }
    return result;
}

void buildJointMatrices(const Skin& skin, std::span<const glm::mat4> worldMatrices, std::span<JointMatrix4x3> out)
{
    assert(out.size() == skin.joints.size());
    assert(skin.inverseBindMatrices.size() == skin.joints.size());
    for (std::size_t j = 0; j < skin.joints.size(); ++j) {
        assert(skin.joints[j] >= 0 && static_cast<std::size_t>(skin.joints[j]) < worldMatrices.size());
        const glm::mat4 m = worldMatrices[skin.joints[j]] * skin.inverseBindMatrices[j];
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c)
                out[j].rows[r][c] = m[c][r];
    }
}

} // namespace rigscope
