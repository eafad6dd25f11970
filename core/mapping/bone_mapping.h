#pragma once
// A mapping of a skin's joints onto the humanoid taxonomy, and the mappers that produce one.

#include "core/mapping/humanoid_bone_type.h"
#include "core/rig/character.h"

#include <optional>
#include <string>
#include <vector>

namespace rigscope {

enum class MappingAlgorithm : std::uint8_t {
    Smart, // the default: names, sides, conventions, hierarchy and rest pose
    Meep,  // the seed engine's Levenshtein greedy, reproduced exactly
};
const char* toString(MappingAlgorithm algorithm);             // "smart", "meep"
std::optional<MappingAlgorithm> parseMappingAlgorithm(std::string_view text);

struct BoneAssignment {
    std::optional<HumanoidBoneType> type; // nullopt: not one of the 21 (helper, finger, twist, ...)
    float confidence = 0.0f;              // in [0, 1]; 0 when unassigned
    bool setByHand = false;               // an artist's edit (or a profile entry that was)
};

struct BoneMapping {
    int skin = 0;                        // index into Character::skins
    MappingAlgorithm algorithm = MappingAlgorithm::Smart;
    std::vector<BoneAssignment> bones;   // parallel to skins[skin].joints
    std::vector<std::string> findings;   // human-readable: missing types, ambiguous choices, side conflicts

    // Index into bones (== index into the skin's joints) of the bone with that type, or -1.
    int jointOf(HumanoidBoneType type) const;
    // Types no bone has, in canonical order.
    std::vector<HumanoidBoneType> missingTypes() const;
};

// Maps the joints of character.skins[skin]. A character without skins yields an empty mapping.
BoneMapping mapBones(const Character& character, MappingAlgorithm algorithm = MappingAlgorithm::Smart,
                     int skin = 0);

} // namespace rigscope
