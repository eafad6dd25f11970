#pragma once
// A mapping profile: a bone mapping saved by bone name, so that it can be re-applied to the same rig or
// carried to another rig that uses the same names (possibly under another namespace or prefix). This
// header is the in-memory form; the JSON file format is described in core/profile/PROFILE_FORMAT.md and
// read/written by core/profile/profile_json.h.

#include "core/common/result.h"
#include "core/mapping/bone_mapping.h"
#include "core/rig/character.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rigscope {

inline constexpr const char* kMappingProfileFormat = "rigscope-mapping-profile";
// The newest version this build reads. Version 2 adds the second-tier types; a profile without any is written as
// version 1, which older builds still read (see PROFILE_FORMAT.md, "Versions").
inline constexpr int kMappingProfileVersion = 2;

// What rig the profile was made on; informational (applying never requires the same rig).
struct ProfileRig {
    std::string file;           // the model's file name (no folders), as it was when the profile was made
    int jointCount = 0;         // joints of the mapped skin, including those without an entry
    std::string jointNamesHash; // jointNamesHash() of all joints of the mapped skin, in skin order
};

struct ProfileBone {
    std::string name;                     // the joint's node name; non-empty, unique within a profile
    std::optional<HumanoidBoneType> type; // nullopt: not one of the 21 (then secondTier, or explicitly no type)
    bool setByHand = false;
    std::optional<HumanBone> secondTier = std::nullopt; // second-tier type (version 2); only when `type` is not

    std::optional<HumanBone> human() const { return type ? std::optional<HumanBone>(toHumanBone(*type)) : secondTier; }
};

struct MappingProfile {
    int version = kMappingProfileVersion;
    ProfileRig rig;
    MappingAlgorithm algorithm = MappingAlgorithm::Smart; // the mapper that made the entries not set by hand
    std::vector<ProfileBone> bones;                       // in the skin's joint order when made by makeMappingProfile
};

// FNV-1a 64-bit over the UTF-8 names joined by '\n' (no trailing separator), as 16 lower-case hex digits.
// The empty list hashes the empty string: "cbf29ce484222325".
std::string jointNamesHash(const std::vector<std::string>& names);

// The names of the skin's joints, in skin order (empty strings for out-of-range joint indices).
std::vector<std::string> jointNames(const Character& character, int skin);

// A profile of `mapping` (whose bones must be parallel to the joints of character.skins[mapping.skin]).
// `rigFile` is stored without its folders. Joints without a name, and every joint whose name another joint
// of the skin shares, cannot be addressed by name and get no entry (they still count in rig.jointCount and
// the hash); `skipped`, when given, receives their joint indices.
// The profile's version is the lowest that holds its entries: 1 without second-tier types, else 2.
MappingProfile makeMappingProfile(const Character& character, const BoneMapping& mapping, const std::string& rigFile,
                                  std::vector<int>* skipped = nullptr);

// The finding for the joints makeMappingProfile skipped ("exported profile: 2 joints without a unique name
// were left out (names shared by several joints: 'finger')"), or "" when none were.
std::string skippedJointsFinding(const Character& character, int skin, const std::vector<int>& skipped);

// The rules every profile obeys, checked on import and before export: supported version, non-empty unique
// names, at most one entry per type (of the 55), second-tier types only from version 2 on, jointCount >= 0,
// jointNamesHash of 16 lower-case hex digits. Errors have an empty file and a JSON path as place ("bones[3].type").
Result<void> validateMappingProfile(const MappingProfile& profile);

} // namespace rigscope
