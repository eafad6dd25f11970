#pragma once
// The compact evaluation data of one character, built once from the rig model and then read-only: the
// pose evaluator (parent-first node order), one SkinnedMeshData per skinned mesh node, every unskinned
// triangle primitive placed by its node, and the bind-pose bounds of the skinned meshes. Being immutable,
// one CharacterEvaluation is shared by every thread that evaluates frames of the character (each with its
// own FrameEvaluator, which holds the per-frame scratch).
//
// Rigid meshes: a mesh without a skin on a node under a joint (RobotExpressive's head and torso) moves
// with the skeleton. Engines cull the whole character, so such a mesh counts in the character's bounds;
// a rigid mesh that no joint carries (a prop beside the character) is drawn but not counted.
//
// Lifetime: keeps a pointer to `character`, which must outlive this object and not change.

#include "core/animation/pose.h"
#include "core/bounds/aabb.h"
#include "core/bounds/bounding_sphere.h"
#include "core/rig/character.h"
#include "core/skinning/skinning.h"

#include <cstdint>
#include <span>
#include <vector>

namespace rigscope {

// One unskinned triangle primitive, in its node's local space (drawn with the node's world matrix).
struct RigidMeshData {
    int node = -1;
    int mesh = -1;
    int primitive = -1;
    int carryingJoint = -1;             // nearest ancestor node (or the node itself) that is a skin joint, or -1
    std::vector<float> positions;       // 3 per vertex, local
    std::vector<float> normals;         // 3 per vertex, or empty
    std::vector<std::uint32_t> indices; // triangle list

    bool isAttached() const { return carryingJoint >= 0; }
    std::size_t vertexCount() const { return positions.size() / 3; }
};

struct BoundsPair {
    Aabb box;
    Sphere sphere;
};

class CharacterEvaluation {
public:
    explicit CharacterEvaluation(const Character& character);

    const Character& character() const { return *m_character; }
    const PoseEvaluator& pose() const { return m_pose; }
    const std::vector<SkinnedMeshData>& skinnedMeshes() const { return m_skinned; }
    const std::vector<RigidMeshData>& rigidMeshes() const { return m_rigid; }
    // Largest skin joint count over the skinned meshes: the joint-matrix scratch a frame needs.
    std::size_t maxJointCount() const { return m_maxJoints; }
    std::size_t skinnedVertexCount() const;
    std::size_t attachedRigidVertexCount() const;

    // Bind pose of all skinned meshes: the stored POSITION bind shape placed by the rest-pose world matrix of
    // the node that instances it, the volume an engine that never skins its bounds culls with (three.js
    // before r151 culled a SkinnedMesh this way). Mixamo files place the mesh under an armature scaled
    // 0.01 that the joints do not carry, so this box is 100x too small there: that is the real error such
    // an engine makes, and what the bind-pose comparison reports.
    const BoundsPair& bindPose() const { return m_bindPose; }
    // The support points of the bind-pose sphere: indices into the skinned meshes' vertices, concatenated
    // in skinnedMeshes() order (what frame evaluators start their spheres from, FrameEvaluator).
    const std::vector<std::uint32_t>& bindPoseSupport() const { return m_bindSupport; }

    // Per node: 1 when it is a joint of some skin.
    const std::vector<std::uint8_t>& isJoint() const { return m_isJoint; }

private:
    const Character* m_character;
    PoseEvaluator m_pose;
    std::vector<SkinnedMeshData> m_skinned;
    std::vector<RigidMeshData> m_rigid;
    std::vector<std::uint8_t> m_isJoint;
    std::size_t m_maxJoints = 0;
    BoundsPair m_bindPose;
    std::vector<std::uint32_t> m_bindSupport;
};

} // namespace rigscope
