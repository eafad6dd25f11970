#include "core/mapping/mapping_candidates.h"

#include "core/mapping/bone_vocabulary.h"
#include "core/mapping/mapping_checks.h"
#include "core/mapping/name_normalizer.h"

#include <algorithm>
#include <cassert>

namespace rigscope {

std::vector<MappingCandidate> rankMappingCandidates(const BoneMapping& mapping, const SkeletonView& view,
                                                    HumanoidBoneType type, std::size_t limit)
{
    assert(view.names.size() == mapping.bones.size() && view.parent.size() == mapping.bones.size());
    int ancestorJoint = -1;
    for (std::optional<HumanoidBoneType> up = parentType(type); up && ancestorJoint < 0; up = parentType(*up))
        ancestorJoint = mapping.jointOf(*up);
    const BodySide side = sideOf(type);
    const auto role = static_cast<std::size_t>(roleOf(type));

    std::vector<MappingCandidate> candidates;
    for (std::size_t j = 0; j < mapping.bones.size(); ++j) {
        const BoneAssignment& bone = mapping.bones[j];
        if (bone.type == type || (bone.type && bone.setByHand))
            continue;
        const NormalizedName name = normalizeBoneName(view.names[j]);
        const bool namedSide = name.sideFromName && !name.sideConflict && name.side != BodySide::Center;
        if (side != BodySide::Center && namedSide && name.side != side)
            continue;
        const NameEvidence evidence = nameEvidence(name);
        if (evidence.helper && evidence.role[role] <= 0.0f)
            continue;
        float score = evidence.role[role];
        if (side != BodySide::Center && namedSide)
            score += 0.5f;
        if (ancestorJoint >= 0)
            score += isJointBelow(view, ancestorJoint, static_cast<int>(j)) ? 0.5f : -1.0f;
        if (bone.type)
            score -= 0.5f;
        candidates.push_back({static_cast<int>(j), score});
    }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const MappingCandidate& a, const MappingCandidate& b) { return a.score > b.score; });
    if (candidates.size() > limit)
        candidates.resize(limit);
    return candidates;
}

} // namespace rigscope
