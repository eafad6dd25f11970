#pragma once
// Which bones of one limb's main path are which types: every admissible choice is scored by how well its
// rest-pose proportions fit a human limb plus what the names say, and the best is kept. Internal to
// core/mapping; the rules are summarised in smart_mapper.h.

#include "core/mapping/skeleton_structure.h"

namespace rigscope::mapping_detail {

struct BodyFrame {
    glm::vec3 up{0.0f, 1.0f, 0.0f}; // unit
    float height = 1.0f;            // feet to the arms' branch, file units
    float floor = 0.0f;             // lowest leg bone along `up`
};

struct ArmFit {
    float score = -1e30f; // higher is better
    int shoulder = -1, upperArm = -1, forearm = -1, hand = -1;
};

struct LegFit {
    float score = -1e30f;
    int thigh = -1, shin = -1, foot = -1, toe = -1;
};

// Weight of name evidence against rest-pose fit (a unit of evidence is worth this much fit).
inline constexpr float kNameWeight = 1.5f;

ArmFit fitArm(const SkeletonStructure& s, int root, const BodyFrame& frame);
LegFit fitLeg(const SkeletonStructure& s, int root, int branch, const BodyFrame& frame);

// Name evidence of a bone for a role (0 for -1).
float evidenceFor(const SkeletonStructure& s, int joint, BoneRole role);

} // namespace rigscope::mapping_detail
