#include "core/evaluation/character_evaluation.h"

#include "core/evaluation/rigid_transform.h"

#include <algorithm>

namespace rigscope {

CharacterEvaluation::CharacterEvaluation(const Character& character)
    : m_character(&character), m_pose(character), m_skinned(buildSkinnedMeshData(character))
{
    m_isJoint.assign(character.nodes.size(), 0);
    for (const Skin& skin : character.skins)
        for (int node : skin.joints)
            if (node >= 0 && std::size_t(node) < m_isJoint.size())
                m_isJoint[std::size_t(node)] = 1;
    for (const SkinnedMeshData& mesh : m_skinned)
        m_maxJoints = std::max(m_maxJoints, mesh.jointCount);

    for (std::size_t node = 0; node < character.nodes.size(); ++node) {
        const Node& n = character.nodes[node];
        if (n.mesh < 0 || std::size_t(n.mesh) >= character.meshes.size())
            continue;
        // The nearest joint at or above the node carries it; the walk is bounded by the node count, so a
        // cycle (refused by validation anyway) cannot hang it.
        int carrier = int(node);
        for (std::size_t steps = 0; carrier >= 0 && steps <= character.nodes.size(); ++steps) {
            if (m_isJoint[std::size_t(carrier)])
                break;
            carrier = character.nodes[std::size_t(carrier)].parent;
        }
        const std::vector<Primitive>& primitives = character.meshes[std::size_t(n.mesh)].primitives;
        for (std::size_t p = 0; p < primitives.size(); ++p) {
            const Primitive& primitive = primitives[p];
            // A skinned node's skinned primitives are in m_skinned; anything else is placed by its node.
            if ((n.skin >= 0 && primitive.isSkinned()) || primitive.mode != 4 || primitive.positions.empty())
                continue;
            RigidMeshData rigid;
            rigid.node = int(node);
            rigid.mesh = n.mesh;
            rigid.primitive = int(p);
            rigid.carryingJoint = carrier;
            rigid.positions.reserve(3 * primitive.positions.size());
            for (const glm::vec3& v : primitive.positions)
                rigid.positions.insert(rigid.positions.end(), {v.x, v.y, v.z});
            if (primitive.normals.size() == primitive.positions.size()) {
                rigid.normals.reserve(3 * primitive.normals.size());
                for (const glm::vec3& v : primitive.normals)
                    rigid.normals.insert(rigid.normals.end(), {v.x, v.y, v.z});
            }
            rigid.indices.assign(primitive.indices.begin(), primitive.indices.end());
            m_rigid.push_back(std::move(rigid));
        }
    }

    // The bind pose is evaluated once, here.
    std::vector<Transform> local(m_pose.nodeCount());
    std::vector<glm::mat4> world(m_pose.nodeCount());
    m_pose.restPose(local);
    m_pose.computeWorldMatrices(local, world);
    std::vector<float> placed(3 * skinnedVertexCount());
    std::size_t offset = 0;
    for (const SkinnedMeshData& mesh : m_skinned) {
        const std::span<float> out(placed.data() + offset, mesh.positions.size());
        m_bindPose.box.extend(transformPoints(world[std::size_t(mesh.node)], mesh.positions, out));
        offset += mesh.positions.size();
    }
    MinimalSphereContext cold;
    m_bindPose.sphere = computeMinimalSphere(placed, m_bindPose.box, cold);
    m_bindSupport.assign(cold.supportIndices().begin(), cold.supportIndices().end());
}

std::size_t CharacterEvaluation::skinnedVertexCount() const
{
    std::size_t n = 0;
    for (const SkinnedMeshData& mesh : m_skinned)
        n += mesh.vertexCount();
    return n;
}

std::size_t CharacterEvaluation::attachedRigidVertexCount() const
{
    std::size_t n = 0;
    for (const RigidMeshData& mesh : m_rigid)
        if (mesh.isAttached())
            n += mesh.vertexCount();
    return n;
}

} // namespace rigscope
