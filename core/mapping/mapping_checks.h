#pragma once
// Rule checks on a bone mapping as it stands (after the mapper, a profile or the artist's edits), and the
// findings lines that describe it. Pure functions over core data: the GUI calls them after every edit, the
// CLI may call them on the mapper's answer.
//
// The rules:
// Both tiers are checked: the 21 types and the second tier (eyes, every finger bone).
//  - Side: a sided bone (shoulder-left ... toe-right, eye-left, index-proximal-left, ...) on a bone whose name says
//    the other side (see
//    core/mapping/name_normalizer.h: a name with both a left and a right marker says nothing). A bone whose
//    name has no side word is never a side violation: the smart mapper decides sides from the rest pose.
//  - Hierarchy: a bone must hang below (be a proper descendant of, in the joint tree) the bone of its nearest
//    mapped ancestor in the humanoid tree (core/mapping/human_bone.h: HumanBoneInfo::parent, VRM 1.0's tree, which
//    for the 21 types is the taxonomy's parentType with the upper chest between chest and neck). So a child
//    above its parent, or beside it in another branch, is a violation (a hand below its own index finger, an
//    index finger under the other hand); an unmapped ancestor is skipped.
//    This is the rule the smart mapper enforces on its own answer, applied to any mapping.

#include "core/mapping/bone_mapping.h"
#include "core/mapping/skeleton_analysis.h"

#include <string>
#include <vector>

namespace rigscope {

// Below this confidence an assignment is a guess the artist should look at (the smart mapper's structural
// choice without agreeing names scores 0.75; a close alternative or a side conflict lowers it).
inline constexpr float kLowMappingConfidence = 0.5f;

enum class MappingRule : std::uint8_t {
    Side,      // a left type on a bone named right, or the reverse
    Hierarchy, // not below the bone of the nearest mapped taxonomy ancestor
};
const char* toString(MappingRule rule); // "side", "hierarchy"

struct MappingViolation {
    MappingRule rule = MappingRule::Side;
    int joint = -1;           // the bone whose type breaks the rule (index into mapping.bones)
    HumanBone bone{};         // that bone's humanoid bone (either tier)
    int ancestorJoint = -1;   // Hierarchy: the bone of the nearest mapped humanoid ancestor; -1 for Side
    HumanBone ancestorBone{}; // Hierarchy: that ancestor's humanoid bone
};

// Every violation of `mapping`, ordered by bone (HumanBone order: the 21, then the second tier), side before
// hierarchy for one bone.
// Only `view.names` and `view.parent` are read; they must be parallel to mapping.bones (asserted), as
// buildSkeletonView gives them. A parent chain is walked at most size() steps, so a malformed (cyclic)
// parent array cannot hang it. Unassigned bones and out-of-range parents are ignored.
std::vector<MappingViolation> checkMappingRules(const BoneMapping& mapping, const SkeletonView& view);

// True when `joint` is a proper descendant of `ancestor` in view.parent (a bone is not below itself). The
// walk stops after size() steps and at an out-of-range parent, so malformed parents cannot hang it.
bool isJointBelow(const SkeletonView& view, int ancestor, int joint);

// One line for the findings list, naming the bones, e.g.
//   "side: 'RightUpLeg' is named right but mapped to thigh-left"
//   "hierarchy: shin-right 'Spine1' is not below thigh-right 'RightUpLeg'"
std::string describeViolation(const MappingViolation& violation, const SkeletonView& view);

// Number of distinct bones that the mapper (not the artist: setByHand is false) assigned and that break a
// rule: what the GUI's banner tells about the seed-compatible mapper's answer.
int countMapperViolations(const BoneMapping& mapping, const std::vector<MappingViolation>& violations);

// "missing types: foot-left toe-left" for the types no bone has, or "" when all 21 are mapped. The smart
// mapper ends its findings with this line; findingsFor replaces it with the current one.
std::string missingTypesFinding(const BoneMapping& mapping);
// The same line for a given list of types (in the order given); "" for an empty list.
std::string missingTypesFinding(const std::vector<HumanoidBoneType>& missing);

// `findings` without their "missing types:" lines, which go stale once the mapping changes (a profile
// applied, the file's own mapping used, an edit), followed by the line for `mapping` as it stands (none
// when all 21 are mapped): so a listing of findings and of `mapping.missingTypes()` always agree.
std::vector<std::string> withCurrentMissingTypes(const std::vector<std::string>& findings, const BoneMapping& mapping);

// The second tier's coverage in one line: "second tier: 30 of 34 mapped; missing: upper-chest jaw eye-left eye-right",
// "second tier: all 34 mapped", or "second tier: none mapped (fingers, eyes, jaw, upper chest)". Never fails.
std::string secondTierCoverageFinding(const BoneMapping& mapping);

// The findings of `mapping` as it stands: its own findings (the mapper's or the profile's notes, which
// describe how it was made) without their stale "missing types:" line, then the current missing types,
// then one line per rule violation (describeViolation). Never fails; same preconditions as checkMappingRules.
std::vector<std::string> findingsFor(const BoneMapping& mapping, const SkeletonView& view);

} // namespace rigscope
