#include "core/evaluation/viewing.h"

#include <algorithm>
#include <cassert>

namespace rigscope {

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
        Aabb local;
        for (std::size_t i = 0; i + 2 < rigid.positions.size(); i += 3)
            local.extend(glm::vec3(rigid.positions[i], rigid.positions[i + 1], rigid.positions[i + 2]));
        for (int corner = 0; corner < 8 && !local.isEmpty(); ++corner) {
            const glm::vec3 c(corner & 1 ? local.max.x : local.min.x, corner & 2 ? local.max.y : local.min.y,
                              corner & 4 ? local.max.z : local.min.z);
            box.extend(glm::vec3(frame.world[std::size_t(rigid.node)] * glm::vec4(c, 1.0f)));
        }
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
