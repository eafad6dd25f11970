#pragma once
// What a viewer of an evaluated frame needs besides the frame itself, computed here so that every view
// (the GUI's viewport, screenshots, tests) agrees: the box to frame the camera on (the whole character, or
// one joint), and how strongly each vertex follows a chosen joint (the weight tint of the selected bone).

#include "core/evaluation/frame_evaluator.h"

#include <span>

namespace rigscope {

// The box that shows the whole character in this frame: its skinned and attached rigid vertices, every
// joint of every skin (helper bones such as IK targets may lie outside the mesh), and the corners of
// the rigid meshes no joint carries, placed by their nodes. Empty for an empty character.
Aabb framingBox(const CharacterEvaluation& evaluation, const PosedFrame& frame);

// The box that shows joint `jointNode` (a node index) in this frame: the joint and its child joints, the
// skinned vertices that follow it with a total weight of at least `minWeight`, and the rigid meshes it
// carries. A box smaller than half the bone (the distance to the parent joint; for a root, 5 % of the
// character's framingBox) is grown about its centre to that size, so framing a leaf bone without weights
// does not zoom onto a point. Empty when the node is not a joint (or is -1).
Aabb jointFramingBox(const CharacterEvaluation& evaluation, const PosedFrame& frame, int jointNode,
                     float minWeight = 0.1f);

// out[v] = the total weight with which vertex v of skinned mesh `mesh` follows node `jointNode` (0 when the
// node is not a joint of the mesh's skin, or is -1). out.size() must be the mesh's vertex count.
void computeJointInfluence(const CharacterEvaluation& evaluation, std::size_t mesh, int jointNode,
                           std::span<float> out);

// 1 when the rigid mesh moves with node `jointNode` (its carrying joint), else 0.
inline float rigidJointInfluence(const RigidMeshData& mesh, int jointNode)
{
    return jointNode >= 0 && mesh.carryingJoint == jointNode ? 1.0f : 0.0f;
}

} // namespace rigscope
