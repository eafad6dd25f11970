#pragma once
// Clip sampling and pose evaluation. Sampling follows the glTF 2.0 spec (Appendix C) exactly: STEP;
// LINEAR with shortest-arc slerp for rotations (normalised lerp when the two keys are nearly parallel);
// CUBICSPLINE Hermite with tangents scaled by the key interval, rotations normalised. Times before the
// first key / after the last clamp to the first / last key's value; a one-key channel is constant.
// Nodes no channel targets keep their rest transform.
// Evaluation writes into caller-owned arrays and never allocates: a clip is played frame after frame.
//
// Caller mistakes are assertions: a channel whose values do not match its keys (the importer never
// produces one), spans of the wrong size, a character whose parents form a cycle.

#include "core/rig/character.h"

#include <cstdint>
#include <span>
#include <vector>

namespace rigscope {

// Samples one channel at time t (seconds) into out[0..components). For rotations the result is a unit
// quaternion (x, y, z, w) (a rotation channel has 4 components; one of another width is sampled like a
// vector, unnormalised). `out` must hold channel.components floats. A channel without keys writes
// nothing. A NaN time samples the first key. The key interval is found by binary search.
void sampleChannel(const Channel& channel, float time, float* out);

// The same, for sequential playback: `cursor` remembers the key interval of the previous call (start it
// at 0, one per channel). Playing forwards costs O(1) per call; any jump falls back to binary search.
// The result is identical to sampleChannel's for every time and every cursor value.
void sampleChannel(const Channel& channel, float time, float* out, std::uint32_t& cursor);

// Precomputed once per character: a parent-before-child order of all nodes, so world matrices are
// evaluated without recursion. The evaluator keeps a pointer to the character: it must outlive the
// evaluator, and its node list must not change while the evaluator is used.
class PoseEvaluator {
public:
    explicit PoseEvaluator(const Character& character);

    std::size_t nodeCount() const { return m_parents.size(); }

    // local[i] = rest transform of node i. local.size() must be nodeCount().
    void restPose(std::span<Transform> local) const;

    // local = rest pose with every channel of `clip` sampled at `time` applied (weights channels and
    // channels targeting a node outside the character are ignored). local.size() must be nodeCount().
    void samplePose(const Clip& clip, float time, std::span<Transform> local) const;
    // The same with one playback cursor per channel of `clip` (cursors.size() == clip.channels.size(),
    // zero-initialised by the caller before the first frame).
    void samplePose(const Clip& clip, float time, std::span<Transform> local, std::span<std::uint32_t> cursors) const;

    // world[i] = world[parent] * local[i]. A node with a file matrix uses that matrix as its local unless
    // some clip of the character animates it (the spec forbids animating matrix nodes; when a file does
    // anyway, the animated TRS wins). Both spans must have nodeCount() elements.
    void computeWorldMatrices(std::span<const Transform> local, std::span<glm::mat4> world) const;

    // Every node exactly once, each after its parent.
    const std::vector<int>& topologicalOrder() const { return m_order; }

    // True when node i's local matrix is the file's matrix rather than its TRS.
    bool usesFileMatrix(int node) const { return m_useFileMatrix[static_cast<std::size_t>(node)] != 0; }

private:
    const Character* m_character;
    std::vector<int> m_parents;
    std::vector<int> m_order;
    std::vector<std::uint8_t> m_useFileMatrix;
};

} // namespace rigscope
