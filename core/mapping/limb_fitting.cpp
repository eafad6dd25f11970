#include "core/mapping/limb_fitting.h"

#include <algorithm>
#include <cmath>

namespace rigscope::mapping_detail {

namespace {

float ratioCost(float length, float reference, float expected)
{
    if (length <= 1e-9f || reference <= 1e-9f)
        return 10.0f;
    const float r = std::log(length / (expected * reference));
    return 6.0f * r * r;
}

float angleBetween(const glm::vec3& a, const glm::vec3& b)
{
    const float la = glm::length(a);
    const float lb = glm::length(b);
    if (la <= 1e-9f || lb <= 1e-9f)
        return 0.0f;
    return std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0f, 1.0f));
}

float heightOf(const SkeletonStructure& s, const BodyFrame& frame, int joint)
{
    return glm::dot(s.pos(joint), frame.up) - frame.floor;
}

// Assigning a bone that carries no weight (a control bone above the deforming ones) is possible but worse.
float unweightedCost(const SkeletonStructure& s, int joint)
{
    return joint >= 0 && s.view->hasWeights && !s.view->weighted[static_cast<std::size_t>(joint)] ? 1.0f : 0.0f;
}

} // namespace

float evidenceFor(const SkeletonStructure& s, int joint, BoneRole role)
{
    return joint < 0 ? 0.0f : s.evidence[static_cast<std::size_t>(joint)].role[static_cast<std::size_t>(role)];
}

ArmFit fitArm(const SkeletonStructure& s, int root, const BodyFrame& frame)
{
    std::vector<int> path = s.mainPath(root);
    // Limbs are short: a longer main path runs into fingers or spring chains, never into arm types.
    if (path.size() > 12)
        path.resize(12);
    const int m = static_cast<int>(path.size());
    const float tiny = 0.02f * frame.height;
    ArmFit best;
    if (m < 2)
        return best;
    for (int h = 1; h <= m; ++h) { // h == m: no hand bone
        const bool hasHand = h < m;
        for (int e = 1; e < (hasHand ? h : m); ++e) {
            for (int u = 0; u < e; ++u) {
                const int upper = path[static_cast<std::size_t>(u)];
                const int fore = path[static_cast<std::size_t>(e)];
                const int hand = hasHand ? path[static_cast<std::size_t>(h)] : -1;
                int shoulder = u >= 1 ? path[static_cast<std::size_t>(u - 1)] : -1;
                if (u >= 2 && glm::length(s.pos(upper) - s.pos(shoulder)) < tiny)
                    shoulder = path[static_cast<std::size_t>(u - 2)];

                const float upperLength = glm::length(s.pos(fore) - s.pos(upper));
                const float foreLength = hasHand ? glm::length(s.pos(hand) - s.pos(fore))
                                                 : s.fullReach[static_cast<std::size_t>(fore)] / 1.7f;
                float cost = ratioCost(upperLength, foreLength, 1.1f);
                if (hasHand) {
                    const float handLength = s.fullReach[static_cast<std::size_t>(hand)];
                    if (handLength > 1.2f * foreLength)
                        cost += 3.0f * (handLength / foreLength - 1.2f);
                } else {
                    cost += 1.0f + 1.5f * static_cast<float>(m - 1 - e);
                }
                // Bones skipped between the chosen ones (twist segments) and before the chain.
                cost += 0.3f * static_cast<float>((e - u - 1) + (hasHand ? h - e - 1 : 0));
                if (shoulder >= 0) {
                    // A clavicle is short next to the upper arm; a "shoulder" as long as the arm is the arm.
                    const float clavicle = glm::length(s.pos(upper) - s.pos(shoulder));
                    if (clavicle < tiny)
                        cost += 1.0f;
                    if (clavicle > 0.75f * upperLength)
                        cost += 6.0f * (clavicle / upperLength - 0.75f);
                }
                if (u + 1 < m && glm::length(s.pos(path[static_cast<std::size_t>(u + 1)]) - s.pos(upper)) < tiny)
                    cost += 2.0f;
                // The rest pose has straight elbows (T or A pose).
                if (hasHand)
                    cost += 5.0f * angleBetween(s.pos(fore) - s.pos(upper), s.pos(hand) - s.pos(fore));
                cost += unweightedCost(s, shoulder) + unweightedCost(s, upper) + unweightedCost(s, fore) +
                        unweightedCost(s, hand);
                const float names = evidenceFor(s, shoulder, BoneRole::Shoulder) +
                                    evidenceFor(s, upper, BoneRole::UpperArm) +
                                    evidenceFor(s, fore, BoneRole::Forearm) + evidenceFor(s, hand, BoneRole::Hand);
                const float score = kNameWeight * names - cost;
                if (score > best.score)
                    best = {score, shoulder, upper, fore, hand};
            }
        }
    }
    return best;
}

LegFit fitLeg(const SkeletonStructure& s, int root, int branch, const BodyFrame& frame)
{
    std::vector<int> path = s.mainPath(root);
    if (path.size() > 10)
        path.resize(10);
    const int m = static_cast<int>(path.size());
    const float tiny = 0.02f * frame.height;
    LegFit best;
    if (m < 2)
        return best;
    auto at = [&](int i) { return path[static_cast<std::size_t>(i)]; };
    auto horizontal = [&](const glm::vec3& v) { return v - glm::dot(v, frame.up) * frame.up; };
    auto farEnd = [&](int j) { return s.extreme[static_cast<std::size_t>(j)]; };
    for (int t = 0; t + 1 < m; ++t) {
        for (int k = t + 1; k < m; ++k) {
            for (int f = k + 1; f <= m; ++f) { // f == m: no foot bone
                const bool hasFoot = f < m;
                for (int o = f + 1; o <= m + 1; ++o) { // o >= m: no toe bone
                    const bool hasToe = hasFoot && o < m;
                    if (!hasFoot && o != m + 1)
                        continue;
                    if (hasFoot && o == m + 1)
                        continue;
                    const int thigh = at(t);
                    const int shin = at(k);
                    const int foot = hasFoot ? at(f) : -1;
                    const int toe = hasToe ? at(o) : -1;
                    const float thighLength = glm::length(s.pos(shin) - s.pos(thigh));
                    const float shinLength =
                        hasFoot ? glm::length(s.pos(foot) - s.pos(shin)) : s.fullReach[static_cast<std::size_t>(shin)];
                    const float legLength = thighLength + shinLength;
                    float cost = ratioCost(thighLength, shinLength, 1.05f);
                    if (glm::length(s.pos(thigh) - s.pos(branch)) < tiny)
                        cost += 2.0f;
                    // The thigh starts at the hips, not halfway down the leg.
                    const float drop = glm::dot(s.pos(branch) - s.pos(thigh), frame.up);
                    cost += 6.0f * std::max(0.0f, drop / std::max(legLength, 1e-9f) - 0.15f);
                    if (glm::length(s.pos(at(t + 1)) - s.pos(thigh)) < tiny)
                        cost += 2.0f;
                    // Straight knees in the rest pose: a pelvis helper before the thigh bends the line.
                    if (hasFoot)
                        cost += 5.0f * angleBetween(s.pos(shin) - s.pos(thigh), s.pos(foot) - s.pos(shin));
                    cost += 0.3f * static_cast<float>(t + (k - t - 1) + (hasFoot ? f - k - 1 : 0));
                    if (hasFoot) {
                        const float footHeight = heightOf(s, frame, foot);
                        // The ankle ends the leg's vertical line; a bone reached by a flat segment is in the foot.
                        const glm::vec3 into = s.pos(foot) - s.pos(at(f - 1));
                        if (std::abs(glm::dot(into, frame.up)) < 0.5f * glm::length(into))
                            cost += 3.0f;
                        cost += 8.0f * std::max(0.0f, footHeight / legLength - 0.15f);
                        if (hasToe) {
                            const float toeHeight = heightOf(s, frame, toe);
                            // The toe bone starts at the ball of the foot, on the floor.
                            cost += 20.0f * std::max(0.0f, toeHeight - 0.35f * footHeight) / legLength;
                            // ...ahead of the ankle, most of the way to the foot's far end: bones between the
                            // ankle and the heel (a subtalar joint) or mid-foot are not the toe.
                            const float extent = glm::length(horizontal(s.pos(farEnd(foot)) - s.pos(foot)));
                            if (extent > tiny) {
                                const float ahead = glm::length(horizontal(s.pos(toe) - s.pos(foot)));
                                cost += 4.0f * std::max(0.0f, 0.5f - ahead / extent);
                            }
                            cost += 0.3f * static_cast<float>(o - f - 1);
                        } else if (f + 1 < m) {
                            cost += 0.8f;
                        }
                    } else {
                        cost += 1.5f;
                    }
                    cost += unweightedCost(s, thigh) + unweightedCost(s, shin) + unweightedCost(s, foot) +
                            unweightedCost(s, toe);
                    const float names = evidenceFor(s, thigh, BoneRole::Thigh) + evidenceFor(s, shin, BoneRole::Shin) +
                                        evidenceFor(s, foot, BoneRole::Foot) + evidenceFor(s, toe, BoneRole::Toe);
                    const float score = kNameWeight * names - cost;
                    if (score > best.score)
                        best = {score, thigh, shin, foot, toe};
                }
            }
        }
    }
    return best;
}

} // namespace rigscope::mapping_detail
