#pragma once
// Bone names turned into lower-case ASCII tokens and a side, the input of the smart mapper's vocabulary.
//  - Full-width ASCII (U+FF01..U+FF5E) and the ideographic space become ASCII; a few Japanese (MMD) body
//    words become English ones (左 left, 右 right, 腕 arm, ひじ elbow, 足首 ankle, ...).
//  - Namespaces (`mixamorig:`, `mixamorig1:`, Maya `a|b` paths) are dropped: only the text after the last
//    ':' or '|' counts.
//  - Tokens split at every non-alphanumeric character, at camelCase humps (`LeftUpLeg` -> left up leg,
//    `LHipJoint` -> l hip joint) and between letters and digits (`Spine01` -> spine 01).
//  - Side: a token left/right, or l/r standing alone (`_l`, `.L`, `L_`, `Bip01 L Thigh`, `lThighBend`),
//    or glued to a known body word (`lthigh`, `rhand`). Side tokens are removed from `tokens`.
// Never fails: an empty or meaningless name gives no tokens and BodySide::Center with sideFromName false.

#include "core/mapping/humanoid_bone_type.h"

#include <string>
#include <string_view>
#include <vector>

namespace rigscope {

struct NormalizedName {
    std::vector<std::string> tokens; // lower-case ASCII, in name order, side tokens removed
    BodySide side = BodySide::Center;
    bool sideFromName = false; // a side word or affix was present
    bool sideConflict = false; // both a left and a right marker were present
};

NormalizedName normalizeBoneName(std::string_view name);

// Drops the leading tokens every name shares (a rig-wide prefix such as `bip 01` or `cc base`), keeping
// at least one token per name. Names with no tokens are ignored when finding the shared prefix.
void stripCommonLeadingTokens(std::vector<NormalizedName>& names);

} // namespace rigscope
