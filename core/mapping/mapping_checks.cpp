#include "core/mapping/mapping_checks.h"

#include "core/mapping/name_normalizer.h"

#include <cassert>

namespace rigscope {

bool isJointBelow(const SkeletonView& view, int ancestor, int joint)
{
    if (joint < 0 || static_cast<std::size_t>(joint) >= view.parent.size())
        return false;
    // Bounded by the joint count so that a cyclic parent array (hand-made data) terminates.
    int up = view.parent[static_cast<std::size_t>(joint)];
    for (std::size_t steps = 0; up >= 0 && static_cast<std::size_t>(up) < view.size() && steps < view.size(); ++steps) {
        if (up == ancestor)
            return true;
        up = view.parent[static_cast<std::size_t>(up)];
    }
    return false;
}

namespace {

std::string quoted(const SkeletonView& view, int joint)
{
    // Appended piecewise: GCC 12 reports a false -Wrestrict on "'" + name + "'".
    std::string text(1, '\'');
    text += view.names[static_cast<std::size_t>(joint)];
    text += '\'';
    return text;
}

} // namespace

const char* toString(MappingRule rule)
{
    switch (rule) {
    case MappingRule::Side: return "side";
    case MappingRule::Hierarchy: return "hierarchy";
    }
    return "?";
}

std::vector<MappingViolation> checkMappingRules(const BoneMapping& mapping, const SkeletonView& view)
{
    assert(view.names.size() == mapping.bones.size() && view.parent.size() == mapping.bones.size());
    std::vector<MappingViolation> violations;
    for (const HumanBoneInfo& entry : humanBoneTable()) {
        const HumanBone bone = entry.bone;
        const int joint = mapping.jointOf(bone);
        if (joint < 0)
            continue;
        const BodySide side = sideOf(bone);
        if (side != BodySide::Center) {
            const NormalizedName name = normalizeBoneName(view.names[static_cast<std::size_t>(joint)]);
            // A name with both markers ("Left_Hand_R") says nothing reliable about its side.
            if (name.sideFromName && !name.sideConflict && name.side != BodySide::Center && name.side != side)
                violations.push_back({MappingRule::Side, joint, bone, -1, {}});
        }
        for (std::optional<HumanBone> up = entry.parent; up; up = info(*up).parent) {
            const int above = mapping.jointOf(*up);
            if (above < 0)
                continue;
            if (!isJointBelow(view, above, joint))
                violations.push_back({MappingRule::Hierarchy, joint, bone, above, *up});
            break;
        }
    }
    return violations;
}

std::string describeViolation(const MappingViolation& violation, const SkeletonView& view)
{
    const std::string type(toString(violation.bone));
    if (violation.rule == MappingRule::Side) {
        const char* named = sideOf(violation.bone) == BodySide::Left ? "right" : "left";
        return "side: " + quoted(view, violation.joint) + " is named " + named + " but mapped to " + type;
    }
    return "hierarchy: " + type + " " + quoted(view, violation.joint) + " is not below " +
           std::string(toString(violation.ancestorBone)) + " " + quoted(view, violation.ancestorJoint);
}

int countMapperViolations(const BoneMapping& mapping, const std::vector<MappingViolation>& violations)
{
    std::vector<bool> counted(mapping.bones.size(), false);
    int count = 0;
    for (const MappingViolation& violation : violations) {
        const auto joint = static_cast<std::size_t>(violation.joint);
        if (joint >= mapping.bones.size() || counted[joint] || mapping.bones[joint].setByHand)
            continue;
        counted[joint] = true;
        ++count;
    }
    return count;
}

std::string missingTypesFinding(const BoneMapping& mapping)
{
    return missingTypesFinding(mapping.missingTypes());
}

std::string missingTypesFinding(const std::vector<HumanoidBoneType>& missing)
{
    if (missing.empty())
        return {};
    std::string text = "missing types:";
    for (HumanoidBoneType type : missing) {
        text += ' ';
        text += toString(type);
    }
    return text;
}

std::string secondTierCoverageFinding(const BoneMapping& mapping)
{
    const std::vector<HumanBone> missing = mapping.missingSecondTier();
    if (missing.empty())
        return "second tier: all " + std::to_string(kSecondTierBoneCount) + " mapped";
    if (int(missing.size()) == kSecondTierBoneCount)
        return "second tier: none mapped (fingers, eyes, jaw, upper chest)";
    std::string text = "second tier: " + std::to_string(kSecondTierBoneCount - int(missing.size())) + " of " +
                       std::to_string(kSecondTierBoneCount) + " mapped; missing:";
    for (HumanBone bone : missing) {
        text += ' ';
        text += toString(bone);
    }
    return text;
}

std::vector<std::string> withCurrentMissingTypes(const std::vector<std::string>& findings, const BoneMapping& mapping)
{
    static constexpr std::string_view kMissingPrefix = "missing types:";
    std::vector<std::string> lines;
    for (const std::string& line : findings) {
        if (line.compare(0, kMissingPrefix.size(), kMissingPrefix) != 0)
            lines.push_back(line);
    }
    if (std::string missing = missingTypesFinding(mapping); !missing.empty())
        lines.push_back(std::move(missing));
    return lines;
}

std::vector<std::string> findingsFor(const BoneMapping& mapping, const SkeletonView& view)
{
    std::vector<std::string> lines = withCurrentMissingTypes(mapping.findings, mapping);
    for (const MappingViolation& violation : checkMappingRules(mapping, view))
        lines.push_back(describeViolation(violation, view));
    return lines;
}

} // namespace rigscope
