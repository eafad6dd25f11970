#include "core/evaluation/helper_joints.h"

#include <algorithm>

namespace rigscope {

namespace {

// Nearest ancestor of `node` that is a joint, or -1.
int parentJoint(const Character& character, const std::vector<std::uint8_t>& isJoint, int node)
{
    for (int p = character.nodes[std::size_t(node)].parent; p >= 0; p = character.nodes[std::size_t(p)].parent)
        if (isJoint[std::size_t(p)])
            return p;
    return -1;
}

} // namespace

std::vector<std::uint8_t> classifyHelperJoints(const CharacterEvaluation& evaluation)
{
    const Character& character = evaluation.character();
    const std::vector<std::uint8_t>& isJoint = evaluation.isJoint();
    const std::size_t nodes = character.nodes.size();
    std::vector<std::uint8_t> helper(nodes, 0);

    std::vector<std::uint8_t> weighted(nodes, 0);
    for (const SkinnedMeshData& mesh : evaluation.skinnedMeshes()) {
        const std::vector<int>& joints = character.skins[std::size_t(mesh.skin)].joints;
        for (std::size_t k = 0; k < mesh.weights.size(); ++k) {
            const std::size_t slot = mesh.joints[k];
            if (mesh.weights[k] > 0.0f && slot < joints.size() && joints[slot] >= 0 &&
                std::size_t(joints[slot]) < nodes)
                weighted[std::size_t(joints[slot])] = 1;
        }
    }
    for (const RigidMeshData& rigid : evaluation.rigidMeshes())
        if (rigid.isAttached())
            weighted[std::size_t(rigid.carryingJoint)] = 1;
    if (std::find(weighted.begin(), weighted.end(), std::uint8_t(1)) == weighted.end())
        return helper;

    // A weighted node marks every ancestor as having weight below it (parents-first order, walked backwards).
    const std::vector<int>& order = evaluation.pose().topologicalOrder();
    std::vector<std::uint8_t> carries = weighted; // the node or something below it is weighted
    for (auto it = order.rbegin(); it != order.rend(); ++it) {
        const int parent = character.nodes[std::size_t(*it)].parent;
        if (parent >= 0 && carries[std::size_t(*it)])
            carries[std::size_t(parent)] = 1;
    }

    std::vector<Transform> local(nodes);
    std::vector<glm::mat4> world(nodes);
    evaluation.pose().restPose(local);
    evaluation.pose().computeWorldMatrices(local, world);
    const auto position = [&world](int node) { return glm::vec3(world[std::size_t(node)][3]); };
    std::vector<float> boneLength(nodes, 0.0f); // to the parent joint; 0 for roots
    std::vector<int> parentOf(nodes, -1);
    std::vector<float> weightedLengths;
    for (std::size_t node = 0; node < nodes; ++node) {
        if (!isJoint[node])
            continue;
        parentOf[node] = parentJoint(character, isJoint, int(node));
        if (parentOf[node] < 0)
            continue;
        boneLength[node] = glm::length(position(int(node)) - position(parentOf[node]));
        if (weighted[node] && boneLength[node] > 0.0f)
            weightedLengths.push_back(boneLength[node]);
    }
    std::vector<float> longestWeightedChild(nodes, 0.0f);
    for (std::size_t node = 0; node < nodes; ++node)
        if (isJoint[node] && weighted[node] && parentOf[node] >= 0)
            longestWeightedChild[std::size_t(parentOf[node])] =
                std::max(longestWeightedChild[std::size_t(parentOf[node])], boneLength[node]);
    float median = 0.0f;
    if (!weightedLengths.empty()) {
        const auto middle = weightedLengths.begin() + std::ptrdiff_t(weightedLengths.size() / 2);
        std::nth_element(weightedLengths.begin(), middle, weightedLengths.end());
        median = *middle;
    }

    // Parents first, so that what hangs under a helper (a pole under an IK control) is a helper too.
    for (const int index : order) {
        const std::size_t node = std::size_t(index);
        if (!isJoint[node] || carries[node])
            continue;
        const int parent = parentOf[node];
        // Under a helper, or hanging from a structural joint (unweighted, weighted joints below it: Root_Ctrl >
        // Ft_IK_Lf beside Root_Ctrl > Pelvis): a control, whatever the distance.
        const bool structural = parent >= 0 && !weighted[std::size_t(parent)] && carries[std::size_t(parent)];
        if (parent < 0 || helper[std::size_t(parent)] || structural) {
            helper[node] = 1;
            continue;
        }
        // Beside weighted siblings, compare with them; at a chain's tip, with the bone it would continue.
        const float nearby = longestWeightedChild[std::size_t(parent)] > 0.0f
                                 ? longestWeightedChild[std::size_t(parent)]
                                 : boneLength[std::size_t(parent)];
        const float reference = std::max(nearby, median);
        helper[node] = boneLength[node] > kHelperDistanceFactor * reference ? 1 : 0;
    }
    return helper;
}

} // namespace rigscope
