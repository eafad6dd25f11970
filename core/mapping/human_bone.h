#pragma once
// The full humanoid set: the 55 bones that VRM 1.0, Unity's Avatar (HumanBodyBones) and Godot's
// SkeletonProfileHumanoid share. Tier 1 is the seed taxonomy (HumanoidBoneType, unchanged: the first 21
// values here are the same types in the same order); tier 2 adds the upper chest, jaw, eyes and fingers.
//
// One table (human_bone.cpp) gives for each bone its RigScope string, its parent in the humanoid tree,
// whether VRM 1.0 (and VRM 0.x) requires it, and its names in VRM 1.0, VRM 0.x, Unity (HumanBodyBones and
// HumanTrait.BoneName) and Godot. Sources: the VRMC_vrm-1.0 humanoid specification (bone list, parents,
// required set; chest and neck were also required in 0.x; 0.x names the thumb Proximal/Intermediate/Distal
// where 1.0 says Metacarpal/Proximal/Distal), Unity's HumanBodyBones and HumanTrait reference (finger
// names with spaces in HumanTrait), Godot 4's SkeletonProfileHumanoid reference (VRM 1.0 names
// capitalised, under a "Root" bone that is not a humanoid bone).

#include "core/mapping/humanoid_bone_type.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace rigscope {

// clang-format off
enum class HumanBone : std::uint8_t {
    // Tier 1: exactly HumanoidBoneType.
    Hips, Spine, Chest, Neck, Head,
    ShoulderLeft, ShoulderRight, UpperArmLeft, UpperArmRight, ForearmLeft, ForearmRight, HandLeft, HandRight,
    ThighLeft, ThighRight, ShinLeft, ShinRight, FootLeft, FootRight, ToeLeft, ToeRight,
    // Tier 2.
    UpperChest, Jaw, EyeLeft, EyeRight,
    ThumbMetacarpalLeft, ThumbMetacarpalRight, ThumbProximalLeft, ThumbProximalRight, ThumbDistalLeft, ThumbDistalRight,
    IndexProximalLeft, IndexProximalRight, IndexIntermediateLeft, IndexIntermediateRight, IndexDistalLeft, IndexDistalRight,
    MiddleProximalLeft, MiddleProximalRight, MiddleIntermediateLeft, MiddleIntermediateRight, MiddleDistalLeft, MiddleDistalRight,
    RingProximalLeft, RingProximalRight, RingIntermediateLeft, RingIntermediateRight, RingDistalLeft, RingDistalRight,
    LittleProximalLeft, LittleProximalRight, LittleIntermediateLeft, LittleIntermediateRight, LittleDistalLeft, LittleDistalRight,
};
// clang-format on

inline constexpr int kHumanBoneCount = 55;
inline constexpr int kSecondTierBoneCount = kHumanBoneCount - kHumanoidBoneTypeCount; // 34

// The naming schemes the table knows.
enum class HumanBoneNaming : std::uint8_t {
    RigScope,       // "hips", "index-intermediate-right" (kebab-case, side last)
    Vrm1,           // VRMC_vrm humanoid.humanBones keys: "hips", "rightIndexIntermediate"
    Vrm0,           // VRM 0.x humanoid.humanBones[].bone
    UnityBodyBones, // UnityEngine.HumanBodyBones: "RightIndexIntermediate"
    UnityTrait,     // HumanTrait.BoneName, the keys of a HumanTemplate: "Right Index Intermediate"
    Godot,          // SkeletonProfileHumanoid bone names: "RightIndexIntermediate"
};

struct HumanBoneInfo {
    HumanBone bone;
    std::optional<HumanBone> parent;       // in the humanoid tree (VRM 1.0's); nullopt for hips
    bool vrmRequired;                      // VRM 1.0 requires it (15 bones)
    bool vrm0Required;                     // VRM 0.x required it (those 15, chest and neck)
    std::array<std::string_view, 6> names; // indexed by HumanBoneNaming
};

// All 55 in enum order.
const std::array<HumanBoneInfo, kHumanBoneCount>& humanBoneTable();
const HumanBoneInfo& info(HumanBone bone);

inline int toIndex(HumanBone bone)
{
    return static_cast<int>(bone);
}
inline int tierOf(HumanBone bone)
{
    return toIndex(bone) < kHumanoidBoneTypeCount ? 1 : 2;
}

inline HumanBone toHumanBone(HumanoidBoneType type)
{
    return static_cast<HumanBone>(toIndex(type));
}
// The seed type of a tier-1 bone; nullopt for tier 2.
std::optional<HumanoidBoneType> seedType(HumanBone bone);

std::string_view toString(HumanBone bone); // the RigScope name
std::string_view nameIn(HumanBone bone, HumanBoneNaming naming);
// Exact, case-sensitive match; nullopt when the name is none of the naming's 55.
std::optional<HumanBone> parseHumanBone(std::string_view text, HumanBoneNaming naming = HumanBoneNaming::RigScope);

BodySide sideOf(HumanBone bone);
HumanBone mirrored(HumanBone bone); // itself for centre bones

} // namespace rigscope
