#pragma once
// A mapping of a skin's joints onto the humanoid taxonomy, and the mappers that produce one.

#include "core/mapping/human_bone.h"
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
const char* toString(MappingAlgorithm algorithm); // "smart", "meep"
std::optional<MappingAlgorithm> parseMappingAlgorithm(std::string_view text);

struct BoneAssignment {
    std::optional<HumanoidBoneType> type; // nullopt: not one of the 21 (helper, finger, twist, ...)
    float confidence = 0.0f;              // in [0, 1]; 0 when unassigned
    bool setByHand = false;               // an artist's edit (or a profile entry that was)
    // A second-tier bone (upper chest, jaw, eyes, fingers; tier 2 only): set only when `type` is not. Last, so
    // that {type, confidence, setByHand} initialisers keep their meaning.
    std::optional<HumanBone> secondTier = std::nullopt;
    // The file itself declares this bone (its VRM humanoid or "boneType" extras; see core/session/resolve_mapping.h):
    // neither a mapper's guess nor an artist's edit. Reverting such a bone to auto returns it to the file's value.
    bool declaredByFile = false;

    // The bone in the full set, whichever tier it is in; nullopt when the bone has none.
    std::optional<HumanBone> human() const { return type ? std::optional<HumanBone>(toHumanBone(*type)) : secondTier; }
    // Sets either field from a bone of the full set (and clears the other).
    void setHuman(std::optional<HumanBone> bone)
    {
        type = bone ? seedType(*bone) : std::nullopt;
        secondTier = bone && tierOf(*bone) == 2 ? bone : std::nullopt;
    }
};

struct BoneMapping {
    int skin = 0; // index into Character::skins
    MappingAlgorithm algorithm = MappingAlgorithm::Smart;
    bool declarationIgnored = false;   // mapped from scratch although the file declares a mapping (resolve_mapping.h)
    std::vector<BoneAssignment> bones; // parallel to skins[skin].joints
    std::vector<std::string> findings; // human-readable: missing types, ambiguous choices, side conflicts

    // Index into bones (== index into the skin's joints) of the bone with that type, or -1.
    int jointOf(HumanoidBoneType type) const;
    // Types no bone has, in canonical order.
    std::vector<HumanoidBoneType> missingTypes() const;
    // The same over the full set: index of the bone with that human bone (either tier), or -1.
    int jointOf(HumanBone bone) const;
    // Second-tier bones no bone has, in enum order.
    std::vector<HumanBone> missingSecondTier() const;
};

// Maps the joints of character.skins[skin]. A character without skins yields an empty mapping.
BoneMapping mapBones(const Character& character, MappingAlgorithm algorithm = MappingAlgorithm::Smart, int skin = 0);

} // namespace rigscope
