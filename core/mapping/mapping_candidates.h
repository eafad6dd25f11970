#pragma once
// Ranked candidate bones for a humanoid type the mapping lacks (the body diagram's "missing" menu). The
// smart mapper does not keep per-bone scores for the types it left out, so the ranking is this simple,
// documented rule, computed from the names and the joint tree only:
//   score = name evidence for the type's role, in [-1, 1] (core/mapping/bone_vocabulary.h)
//         + 0.5 when the name's side matches a sided type
//         + 0.5 when the bone hangs below the bone of the type's nearest mapped taxonomy ancestor,
//           - 1.0 when it does not (it would break the hierarchy rule of mapping_checks.h)
//         - 0.5 when the bone already has another type (taking it would displace that one)
// Bones named for the other side of a sided type, bones set by hand to another type, and bones whose
// name says helper (twist, IK, finger, ...) with no evidence for the role are never candidates. Ties go
// to the lower joint index.

#include "core/mapping/bone_mapping.h"
#include "core/mapping/skeleton_analysis.h"

#include <vector>

namespace rigscope {

struct MappingCandidate {
    int joint = -1;     // index into mapping.bones
    float score = 0.0f; // higher is better; see the rule above
};

// At most `limit` candidates for `type`, best first. `view.names` and `view.parent` must be parallel to
// mapping.bones (asserted); nothing else of the view is read. Empty for an empty mapping.
std::vector<MappingCandidate> rankMappingCandidates(const BoneMapping& mapping, const SkeletonView& view,
                                                    HumanoidBoneType type, std::size_t limit = 5);

} // namespace rigscope
