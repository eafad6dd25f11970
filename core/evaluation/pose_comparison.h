#pragma once
// How far a clip's joints move from where another clip puts them: the largest world-space distance between
// the same joint posed by clip A and by clip B at the same time. The A/B comparison of an original clip
// and its keyframe reduction (both must target the character's nodes).
//
// A PoseComparison holds the scratch of one thread (local transforms, two sets of world matrices, key
// cursors); after construction nothing allocates. Lifetime: keeps a pointer to the CharacterEvaluation,
// which must outlive it.

#include "core/evaluation/character_evaluation.h"

#include <span>
#include <vector>

namespace rigscope {

// max over `joints` (node indices) of |translation(a[j]) - translation(b[j])|, in world units (metres for
// glTF); 0 for no joints. a and b are world matrices per node, of the same size.
double maxJointPositionError(std::span<const glm::mat4> a, std::span<const glm::mat4> b, std::span<const int> joints);

class PoseComparison {
public:
    explicit PoseComparison(const CharacterEvaluation& evaluation);

    // The joints compared: every joint of every skin, in node order.
    const std::vector<int>& joints() const { return m_joints; }

    // maxJointPositionError of `a` and `b` sampled at `time` seconds (world units). The clips need not
    // belong to the character; channels targeting nodes outside it are ignored, as the evaluator does.
    double maxJointError(const Clip& a, const Clip& b, float time);

private:
    const CharacterEvaluation* m_evaluation;
    std::vector<int> m_joints;
    std::vector<Transform> m_local;
    std::vector<glm::mat4> m_worldA, m_worldB;
    const Clip* m_clipA = nullptr;
    const Clip* m_clipB = nullptr;
    std::vector<std::uint32_t> m_cursorsA, m_cursorsB;
};

} // namespace rigscope
