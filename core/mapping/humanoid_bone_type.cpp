#include "core/mapping/humanoid_bone_type.h"

#include <cassert>

namespace rigscope {

namespace {

constexpr std::array<std::string_view, kHumanoidBoneTypeCount> kNames = {
    "hips",           "spine",          "chest",           "neck",         "head",          "shoulder-left",
    "shoulder-right", "upper-arm-left", "upper-arm-right", "forearm-left", "forearm-right", "hand-left",
    "hand-right",     "thigh-left",     "thigh-right",     "shin-left",    "shin-right",    "foot-left",
    "foot-right",     "toe-left",       "toe-right",
};

constexpr std::array<HumanoidBoneType, kHumanoidBoneTypeCount> makeAll()
{
    std::array<HumanoidBoneType, kHumanoidBoneTypeCount> all{};
    for (int i = 0; i < kHumanoidBoneTypeCount; ++i)
        all[static_cast<std::size_t>(i)] = static_cast<HumanoidBoneType>(i);
    return all;
}

constexpr std::array<HumanoidBoneType, kHumanoidBoneTypeCount> kAll = makeAll();

} // namespace

const std::array<HumanoidBoneType, kHumanoidBoneTypeCount>& allHumanoidBoneTypes()
{
    return kAll;
}

std::string_view toString(HumanoidBoneType type)
{
    const int index = toIndex(type);
    assert(index >= 0 && index < kHumanoidBoneTypeCount);
    return kNames[static_cast<std::size_t>(index)];
}

std::optional<HumanoidBoneType> parseHumanoidBoneType(std::string_view text)
{
    for (int i = 0; i < kHumanoidBoneTypeCount; ++i) {
        if (kNames[static_cast<std::size_t>(i)] == text)
            return static_cast<HumanoidBoneType>(i);
    }
    return std::nullopt;
}

std::optional<HumanoidBoneType> parentType(HumanoidBoneType type)
{
    using T = HumanoidBoneType;
    switch (type) {
    case T::Hips: return std::nullopt;
    case T::Spine: return T::Hips;
    case T::Chest: return T::Spine;
    case T::Neck: return T::Chest;
    case T::Head: return T::Neck;
    case T::ShoulderLeft:
    case T::ShoulderRight: return T::Chest;
    case T::UpperArmLeft: return T::ShoulderLeft;
    case T::UpperArmRight: return T::ShoulderRight;
    case T::ForearmLeft: return T::UpperArmLeft;
    case T::ForearmRight: return T::UpperArmRight;
    case T::HandLeft: return T::ForearmLeft;
    case T::HandRight: return T::ForearmRight;
    case T::ThighLeft:
    case T::ThighRight: return T::Hips;
    case T::ShinLeft: return T::ThighLeft;
    case T::ShinRight: return T::ThighRight;
    case T::FootLeft: return T::ShinLeft;
    case T::FootRight: return T::ShinRight;
    case T::ToeLeft: return T::FootLeft;
    case T::ToeRight: return T::FootRight;
    }
    return std::nullopt;
}

BodySide sideOf(HumanoidBoneType type)
{
    const int index = toIndex(type);
    // Sided types come in (left, right) pairs from shoulder-left on.
    if (index < toIndex(HumanoidBoneType::ShoulderLeft))
        return BodySide::Center;
    return (index - toIndex(HumanoidBoneType::ShoulderLeft)) % 2 == 0 ? BodySide::Left : BodySide::Right;
}

HumanoidBoneType mirrored(HumanoidBoneType type)
{
    switch (sideOf(type)) {
    case BodySide::Center: return type;
    case BodySide::Left: return static_cast<HumanoidBoneType>(toIndex(type) + 1);
    case BodySide::Right: return static_cast<HumanoidBoneType>(toIndex(type) - 1);
    }
    return type;
}

} // namespace rigscope
