#include "core/mapping/human_bone.h"

#include <cassert>
#include <string>
#include <vector>

namespace rigscope {

namespace {

using B = HumanBone;

// Every name lives in this one arena so that the table can hand out string_views.
struct NameArena {
    std::vector<std::string> storage;
    std::string_view keep(std::string text)
    {
        storage.push_back(std::move(text));
        return storage.back();
    }
};

struct BodyRow {
    B bone;
    std::optional<B> parent;
    bool vrmRequired, vrm0Required;
    const char* rigscope;
    const char* vrm1;  // also the VRM 0.x name for these bones
    const char* unity; // HumanBodyBones and HumanTrait agree on these
    const char* godot;
};

// Body, head and limb bones, one row each, in enum order. Neck and shoulders hang from the upper chest in
// the humanoid tree (from the chest when a rig has no upper chest: the tree is read as "nearest mapped ancestor").
constexpr BodyRow kBodyRows[] = {
    {B::Hips, std::nullopt, true, true, "hips", "hips", "Hips", "Hips"},
    {B::Spine, B::Hips, true, true, "spine", "spine", "Spine", "Spine"},
    {B::Chest, B::Spine, false, true, "chest", "chest", "Chest", "Chest"},
    {B::Neck, B::UpperChest, false, true, "neck", "neck", "Neck", "Neck"},
    {B::Head, B::Neck, true, true, "head", "head", "Head", "Head"},
    {B::ShoulderLeft, B::UpperChest, false, false, "shoulder-left", "leftShoulder", "LeftShoulder", "LeftShoulder"},
    {B::ShoulderRight, B::UpperChest, false, false, "shoulder-right", "rightShoulder", "RightShoulder",
     "RightShoulder"},
    {B::UpperArmLeft, B::ShoulderLeft, true, true, "upper-arm-left", "leftUpperArm", "LeftUpperArm", "LeftUpperArm"},
    {B::UpperArmRight, B::ShoulderRight, true, true, "upper-arm-right", "rightUpperArm", "RightUpperArm",
     "RightUpperArm"},
    {B::ForearmLeft, B::UpperArmLeft, true, true, "forearm-left", "leftLowerArm", "LeftLowerArm", "LeftLowerArm"},
    {B::ForearmRight, B::UpperArmRight, true, true, "forearm-right", "rightLowerArm", "RightLowerArm", "RightLowerArm"},
    {B::HandLeft, B::ForearmLeft, true, true, "hand-left", "leftHand", "LeftHand", "LeftHand"},
    {B::HandRight, B::ForearmRight, true, true, "hand-right", "rightHand", "RightHand", "RightHand"},
    {B::ThighLeft, B::Hips, true, true, "thigh-left", "leftUpperLeg", "LeftUpperLeg", "LeftUpperLeg"},
    {B::ThighRight, B::Hips, true, true, "thigh-right", "rightUpperLeg", "RightUpperLeg", "RightUpperLeg"},
    {B::ShinLeft, B::ThighLeft, true, true, "shin-left", "leftLowerLeg", "LeftLowerLeg", "LeftLowerLeg"},
    {B::ShinRight, B::ThighRight, true, true, "shin-right", "rightLowerLeg", "RightLowerLeg", "RightLowerLeg"},
    {B::FootLeft, B::ShinLeft, true, true, "foot-left", "leftFoot", "LeftFoot", "LeftFoot"},
    {B::FootRight, B::ShinRight, true, true, "foot-right", "rightFoot", "RightFoot", "RightFoot"},
    {B::ToeLeft, B::FootLeft, false, false, "toe-left", "leftToes", "LeftToes", "LeftToes"},
    {B::ToeRight, B::FootRight, false, false, "toe-right", "rightToes", "RightToes", "RightToes"},
    {B::UpperChest, B::Chest, false, false, "upper-chest", "upperChest", "UpperChest", "UpperChest"},
    {B::Jaw, B::Head, false, false, "jaw", "jaw", "Jaw", "Jaw"},
    {B::EyeLeft, B::Head, false, false, "eye-left", "leftEye", "LeftEye", "LeftEye"},
    {B::EyeRight, B::Head, false, false, "eye-right", "rightEye", "RightEye", "RightEye"},
};

// The finger bones follow in enum order: per finger, per segment, left then right.
struct FingerRow {
    const char* finger;                  // lower case
    std::array<const char*, 3> segments; // VRM 1.0 segment names, base first
    std::array<const char*, 3> vrm0;     // VRM 0.x (and Unity) segment names
};
constexpr FingerRow kFingers[] = {
    {"thumb", {"metacarpal", "proximal", "distal"}, {"proximal", "intermediate", "distal"}},
    {"index", {"proximal", "intermediate", "distal"}, {"proximal", "intermediate", "distal"}},
    {"middle", {"proximal", "intermediate", "distal"}, {"proximal", "intermediate", "distal"}},
    {"ring", {"proximal", "intermediate", "distal"}, {"proximal", "intermediate", "distal"}},
    {"little", {"proximal", "intermediate", "distal"}, {"proximal", "intermediate", "distal"}},
};

std::string capitalised(std::string text)
{
    if (!text.empty())
        text[0] = char(text[0] - 'a' + 'A');
    return text;
}

struct Table {
    NameArena arena;
    std::array<HumanBoneInfo, kHumanBoneCount> rows{};
};

void fill(Table& table)
{
    table.arena.storage.reserve(kHumanBoneCount * 6);
    for (const BodyRow& row : kBodyRows) {
        HumanBoneInfo& out = table.rows[std::size_t(toIndex(row.bone))];
        out = {row.bone,
               row.parent,
               row.vrmRequired,
               row.vrm0Required,
               {row.rigscope, row.vrm1, row.vrm1, row.unity, row.unity, row.godot}};
    }
    int index = toIndex(B::ThumbMetacarpalLeft);
    for (const FingerRow& finger : kFingers) {
        for (std::size_t segment = 0; segment < 3; ++segment) {
            for (const char* side : {"left", "right"}) {
                const auto bone = static_cast<B>(index);
                // The first segment hangs from the hand, the others from the segment before on the same side.
                const bool left = std::string_view(side) == "left";
                const std::optional<B> parent =
                    segment == 0 ? (left ? B::HandLeft : B::HandRight) : std::optional<B>(static_cast<B>(index - 2));
                const std::string Side = capitalised(side);
                const std::string Finger = capitalised(finger.finger);
                const std::string segment1 = finger.segments[segment];
                const std::string segment0 = finger.vrm0[segment];
                HumanBoneInfo& out = table.rows[std::size_t(index)];
                out.bone = bone;
                out.parent = parent;
                out.vrmRequired = out.vrm0Required = false;
                auto& n = out.names;
                auto& arena = table.arena;
                n[std::size_t(HumanBoneNaming::RigScope)] =
                    arena.keep(std::string(finger.finger) + "-" + segment1 + "-" + side);
                n[std::size_t(HumanBoneNaming::Vrm1)] = arena.keep(side + Finger + capitalised(segment1));
                n[std::size_t(HumanBoneNaming::Vrm0)] = arena.keep(side + Finger + capitalised(segment0));
                n[std::size_t(HumanBoneNaming::UnityBodyBones)] = arena.keep(Side + Finger + capitalised(segment0));
                n[std::size_t(HumanBoneNaming::UnityTrait)] =
                    arena.keep(Side + " " + Finger + " " + capitalised(segment0));
                n[std::size_t(HumanBoneNaming::Godot)] = arena.keep(Side + Finger + capitalised(segment1));
                ++index;
            }
        }
    }
    assert(index == kHumanBoneCount);
}

const Table& table()
{
    // Filled in place: the views point into the arena, which must not move.
    static const Table* const built = [] {
        auto* t = new Table;
        fill(*t);
        return t;
    }();
    return *built;
}

} // namespace

const std::array<HumanBoneInfo, kHumanBoneCount>& humanBoneTable()
{
    return table().rows;
}

const HumanBoneInfo& info(HumanBone bone)
{
    assert(toIndex(bone) >= 0 && toIndex(bone) < kHumanBoneCount);
    return humanBoneTable()[std::size_t(toIndex(bone))];
}

std::optional<HumanoidBoneType> seedType(HumanBone bone)
{
    if (tierOf(bone) != 1)
        return std::nullopt;
    return static_cast<HumanoidBoneType>(toIndex(bone));
}

std::string_view toString(HumanBone bone)
{
    return nameIn(bone, HumanBoneNaming::RigScope);
}

std::string_view nameIn(HumanBone bone, HumanBoneNaming naming)
{
    return info(bone).names[std::size_t(naming)];
}

std::optional<HumanBone> parseHumanBone(std::string_view text, HumanBoneNaming naming)
{
    for (const HumanBoneInfo& row : humanBoneTable()) {
        if (row.names[std::size_t(naming)] == text)
            return row.bone;
    }
    return std::nullopt;
}

BodySide sideOf(HumanBone bone)
{
    const std::string_view name = toString(bone);
    if (name.ends_with("-left"))
        return BodySide::Left;
    if (name.ends_with("-right"))
        return BodySide::Right;
    return BodySide::Center;
}

HumanBone mirrored(HumanBone bone)
{
    // Sided bones come in (left, right) pairs, left first, in both tiers.
    switch (sideOf(bone)) {
    case BodySide::Center: return bone;
    case BodySide::Left: return static_cast<HumanBone>(toIndex(bone) + 1);
    case BodySide::Right: return static_cast<HumanBone>(toIndex(bone) - 1);
    }
    return bone;
}

} // namespace rigscope
