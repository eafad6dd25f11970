#pragma once
// Clip sampling and pose evaluation. Sampling follows the glTF 2.0 spec exactly (STEP; LINEAR with
// shortest-arc slerp for rotations; CUBICSPLINE Hermite with tangents scaled by the key interval,
// rotations normalised). Times outside a channel's keys clamp to its first/last key. Nodes no channel
// targets keep their rest transform.
// Evaluation writes into caller-owned arrays and never allocates: a clip is played frame after frame.

#include "core/rig/character.h"

#include <span>
#include <vector>

namespace rigscope {

// Samples one channel at time t into out[0..components). For rotations the result is a unit quaternion
// (x, y, z, w). `out` must hold channel.components floats.
void sampleChannel(const Channel& channel, float time, float* out);

// Precomputed once per character: a parent-before-child order of all nodes, so world matrices are
// evaluated without recursion.
class PoseEvaluator {
public:
    explicit PoseEvaluator(const Character& character);

    std::size_t nodeCount() const { return m_parents.size(); }

    // local[i] = rest transform of node i.
    void restPose(std::span<Transform> local) const;

    // local = rest pose with every channel of `clip` sampled at `time` applied (weights channels ignored).
    void samplePose(const Clip& clip, float time, std::span<Transform> local) const;

    // world[i] = world[parent] * local[i] (a node with a file matrix uses that matrix as its local).
    void computeWorldMatrices(std::span<const Transform> local, std::span<glm::mat4> world) const;

    const std::vector<int>& topologicalOrder() const { return m_order; }

private:
    const Character* m_character;
    std::vector<int> m_parents;
    std::vector<int> m_order;
};

} // namespace rigscope
