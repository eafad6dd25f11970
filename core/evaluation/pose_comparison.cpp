#include "core/evaluation/pose_comparison.h"

#include <algorithm>
#include <cassert>

namespace rigscope {

double maxJointPositionError(std::span<const glm::mat4> a, std::span<const glm::mat4> b, std::span<const int> joints)
{
    assert(a.size() == b.size());
    double worst = 0.0;
    for (const int joint : joints) {
        assert(joint >= 0 && std::size_t(joint) < a.size());
        // Differences in double: the error of a lossless reduction must read 0, not float noise of the sum.
        const glm::dvec3 d = glm::dvec3(a[std::size_t(joint)][3]) - glm::dvec3(b[std::size_t(joint)][3]);
        worst = std::max(worst, glm::length(d));
    }
    return worst;
}

PoseComparison::PoseComparison(const CharacterEvaluation& evaluation) : m_evaluation(&evaluation)
{
    const std::vector<std::uint8_t>& isJoint = evaluation.isJoint();
    for (std::size_t node = 0; node < isJoint.size(); ++node)
        if (isJoint[node])
            m_joints.push_back(int(node));
    const std::size_t nodes = evaluation.pose().nodeCount();
    m_local.resize(nodes);
    m_worldA.resize(nodes);
    m_worldB.resize(nodes);
}

double PoseComparison::maxJointError(const Clip& a, const Clip& b, float time)
{
    const PoseEvaluator& pose = m_evaluation->pose();
    // Cursors only speed up sequential sampling; a fresh set for another clip is always right. Sized here
    // once per clip (not per frame).
    if (&a != m_clipA) {
        m_clipA = &a;
        m_cursorsA.assign(a.channels.size(), 0u);
    }
    if (&b != m_clipB) {
        m_clipB = &b;
        m_cursorsB.assign(b.channels.size(), 0u);
    }
    pose.samplePose(a, time, m_local, m_cursorsA);
    pose.computeWorldMatrices(m_local, m_worldA);
    pose.samplePose(b, time, m_local, m_cursorsB);
    pose.computeWorldMatrices(m_local, m_worldB);
    return maxJointPositionError(m_worldA, m_worldB, m_joints);
}

} // namespace rigscope
