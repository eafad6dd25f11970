#pragma once
// Applying a mapping profile onto a character's mapping: profile entries are matched to the skin's joints
// by name in four stages, each only among entries and joints the earlier stages left unmatched:
//   1. Exact: the names are byte-for-byte equal.
//   2. Namespace: equal after dropping everything up to the last ':' or '|' ("mixamorig:Hips" and
//      "mixamorig1:Hips" are both "Hips").
//   3. Prefix: equal after also dropping, on each side separately, the leading segments (text up to and
//      including a '_', '-', '.', ' ' or ':') that a strict majority of that side's names share
//      ("Armature_Hips" / "Bip01 Pelvis" / "CC_Base_Hip" lose "Armature_" / "Bip01 " / "CC_Base_").
//   4. Case-insensitive: the stage 3 names compared after Unicode case folding (last resort).
// Within a stage a match must be one-to-one: a name shared by several joints, or several entries, is a
// conflict and nothing is applied for it. See core/profile/PROFILE_FORMAT.md ("Applying a profile").

#include "core/mapping/bone_mapping.h"
#include "core/profile/mapping_profile.h"
#include "core/rig/character.h"

#include <string>
#include <vector>

namespace rigscope {

enum class ProfileMatchKind : std::uint8_t { Exact, Namespace, Prefix, CaseInsensitive };
const char* toString(ProfileMatchKind kind); // "exact", "namespace", "prefix", "case-insensitive"

struct ProfileMatch {
    int entry = -1; // index into MappingProfile::bones
    int joint = -1; // index into the skin's joints (and BoneMapping::bones)
    ProfileMatchKind kind = ProfileMatchKind::Exact;
};

struct ProfileApplyReport {
    std::vector<ProfileMatch> applied;  // in profile order
    std::vector<std::string> unmatched; // names of profile entries that matched no joint (and no conflict)
    // One human-readable line per conflict: a name matching several joints, a joint claimed by several
    // entries, or a type the profile gives to one bone while the mapper had given it to another (that other
    // bone loses the type).
    std::vector<std::string> conflicts;
    std::vector<int> clearedJoints; // joints that lost a mapper-given type to a profile entry
    bool sameRig = false;           // the profile's jointCount and jointNamesHash equal this skin's

    // Lines for the findings list: a summary, then unmatched entries, then each conflict.
    std::vector<std::string> findings() const;
};

// Applies `profile` onto `mapping` (whose bones must be parallel to character.skins[mapping.skin].joints).
// Matched joints take the entry's type and setByHand flag, with confidence 1 when typed and 0 when the
// entry says "no type". Unmatched joints keep what the mapper gave them, except when a profile entry
// claims their type (then they lose it and the report lists a conflict). mapping.findings is not changed.
ProfileApplyReport applyMappingProfile(const MappingProfile& profile, const Character& character, BoneMapping& mapping);

// The names of stages 2 and 3 for one side's names (exposed for tests and the documentation's examples).
std::vector<std::string> stripNamespaces(const std::vector<std::string>& names);
std::vector<std::string> stripCommonPrefixes(const std::vector<std::string>& names);

} // namespace rigscope
