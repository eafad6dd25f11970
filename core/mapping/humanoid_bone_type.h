#pragma once
// The humanoid bone taxonomy: 21 canonical types, in this order (the order is part of the contract: the
// seed-compatible mapper breaks ties by it), and the tree they form.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace rigscope {

enum class HumanoidBoneType : std::uint8_t {
    Hips, Spine, Chest, Neck, Head,
    ShoulderLeft, ShoulderRight,
    UpperArmLeft, UpperArmRight,
    ForearmLeft, ForearmRight,
    HandLeft, HandRight,
    ThighLeft, ThighRight,
    ShinLeft, ShinRight,
    FootLeft, FootRight,
    ToeLeft, ToeRight,
};

inline constexpr int kHumanoidBoneTypeCount = 21;

// All types in canonical order.
const std::array<HumanoidBoneType, kHumanoidBoneTypeCount>& allHumanoidBoneTypes();

// "hips", "spine", ..., "toe-right".
std::string_view toString(HumanoidBoneType type);

// Exact, case-sensitive match of the canonical strings; nullopt otherwise.
std::optional<HumanoidBoneType> parseHumanoidBoneType(std::string_view text);

// The parent in the taxonomy tree (hips -> spine -> chest -> neck -> head; chest -> shoulder -> upper-arm
// -> forearm -> hand; hips -> thigh -> shin -> foot -> toe). nullopt for hips.
std::optional<HumanoidBoneType> parentType(HumanoidBoneType type);

enum class BodySide : std::uint8_t { Center, Left, Right };
BodySide sideOf(HumanoidBoneType type);
// The same type on the other side (itself for centre types).
HumanoidBoneType mirrored(HumanoidBoneType type);

inline int toIndex(HumanoidBoneType type) { return static_cast<int>(type); }

} // namespace rigscope
