#include "core/evaluation/viewing.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace rigscope {

namespace {

void extendByPlacedCorners(Aabb& box, const RigidMeshData& rigid, const glm::mat4& world)
{
    Aabb local;
    for (std::size_t i = 0; i + 2 < rigid.positions.size(); i += 3)
        local.extend(glm::vec3(rigid.positions[i], rigid.positions[i + 1], rigid.positions[i + 2]));
    for (int corner = 0; corner < 8 && !local.isEmpty(); ++corner) {
        const glm::vec3 c(corner & 1 ? local.max.x : local.min.x, corner & 2 ? local.max.y : local.min.y,
                          corner & 4 ? local.max.z : local.min.z);
        box.extend(glm::vec3(world * glm::vec4(c, 1.0f)));
    }
}

} // namespace

Aabb framingBox(const CharacterEvaluation& evaluation, const PosedFrame& frame)
{
    Aabb box;
    if (!frame.bounds.character.box.isEmpty() && isFinite(frame.bounds.character.box))
        box.extend(frame.bounds.character.box);
    for (std::size_t node = 0; node < frame.world.size(); ++node)
        if (evaluation.isJoint()[node])
            box.extend(glm::vec3(frame.world[node][3]));
    for (const RigidMeshData& rigid : evaluation.rigidMeshes()) {
        if (rigid.isAttached())
            continue; // already in the character's box
        extendByPlacedCorners(box, rigid, frame.world[std::size_t(rigid.node)]);
    }
    return box;
}

Aabb jointFramingBox(const CharacterEvaluation& evaluation, const PosedFrame& frame, int jointNode, float minWeight)
{
    Aabb box;
    const Character& character = evaluation.character();
    const std::vector<std::uint8_t>& isJoint = evaluation.isJoint();
    if (jointNode < 0 || std::size_t(jointNode) >= isJoint.size() || !isJoint[std::size_t(jointNode)] ||
        frame.world.size() != isJoint.size())
        return box;
    const auto position = [&frame](int node) { return glm::vec3(frame.world[std::size_t(node)][3]); };
    box.extend(position(jointNode));
    for (int child : character.nodes[std::size_t(jointNode)].children)
        if (isJoint[std::size_t(child)])
            box.extend(position(child));

    std::vector<float> influence;
    for (std::size_t mesh = 0; mesh < evaluation.skinnedMeshes().size(); ++mesh) {
        influence.resize(evaluation.skinnedMeshes()[mesh].vertexCount());
        computeJointInfluence(evaluation, mesh, jointNode, influence);
        const std::span<const float> positions = frame.skinnedPositions(mesh);
        for (std::size_t v = 0; v < influence.size(); ++v)
            if (influence[v] >= minWeight && influence[v] > 0.0f)
                box.extend(glm::vec3(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]));
    }
    for (const RigidMeshData& rigid : evaluation.rigidMeshes())
        if (rigid.carryingJoint == jointNode)
            extendByPlacedCorners(box, rigid, frame.world[std::size_t(rigid.node)]);

    float minHalf = 0.0f;
    int parent = character.nodes[std::size_t(jointNode)].parent;
    while (parent >= 0 && !isJoint[std::size_t(parent)])
        parent = character.nodes[std::size_t(parent)].parent;
    if (parent >= 0)
        minHalf = 0.5f * glm::length(position(jointNode) - position(parent));
    if (!(minHalf > 0.0f)) {
        const Aabb all = framingBox(evaluation, frame);
        minHalf = all.isEmpty() ? 0.0f : 0.05f * glm::length(all.size());
    }
    const float half = 0.5f * glm::length(box.size());
    if (half < minHalf) {
        const glm::vec3 grow(minHalf / std::sqrt(3.0f));
        const glm::vec3 centre = box.center();
        box = Aabb{};
        box.extend(centre - grow);
        box.extend(centre + grow);
    }
    return box;
}

void computeJointInfluence(const CharacterEvaluation& evaluation, std::size_t meshIndex, int jointNode,
                           std::span<float> out)
{
    const SkinnedMeshData& mesh = evaluation.skinnedMeshes()[meshIndex];
    assert(out.size() == mesh.vertexCount());
    std::fill(out.begin(), out.end(), 0.0f);
    if (jointNode < 0)
        return;
    // A node may appear more than once in a skin's joint list; every slot naming it counts.
    const std::vector<int>& joints = evaluation.character().skins[std::size_t(mesh.skin)].joints;
    std::vector<std::uint8_t> matches(joints.size(), 0);
    bool any = false;
    for (std::size_t j = 0; j < joints.size(); ++j)
        if (joints[j] == jointNode)
            matches[j] = 1, any = true;
    if (!any)
        return;
    for (std::size_t v = 0; v < mesh.vertexCount(); ++v)
        for (std::size_t k = 0; k < 4; ++k)
            if (matches[mesh.joints[4 * v + k]])
                out[v] += mesh.weights[4 * v + k];
}

} // namespace rigscope
