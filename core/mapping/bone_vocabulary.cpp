#include "core/mapping/bone_vocabulary.h"

#include <algorithm>
#include <cassert>
#include <string_view>

namespace rigscope {

namespace {

struct Word {
    std::string_view text;
    BoneRole role;
    float strength;
};

using R = BoneRole;

// Compounds are matched on two consecutive tokens joined, before single tokens, so that `up leg` is a
// thigh and not half a shin.
constexpr Word kWords[] = {
    {"hips", R::Hips, 1.0f},        {"pelvis", R::Hips, 0.9f},       {"cog", R::Hips, 0.6f},
    {"hip", R::Hips, 0.7f},         {"hip", R::Thigh, 0.6f},         {"root", R::Hips, 0.2f},
    {"center", R::Hips, 0.4f},      {"centre", R::Hips, 0.4f},       {"waist", R::Hips, 0.4f},
    {"waist", R::Spine, 0.6f},      {"lowerbody", R::Hips, 0.5f},    {"upperbody", R::Spine, 0.8f},
    {"upperbody", R::Chest, 0.5f},  {"spine", R::Spine, 0.8f},       {"spine", R::Chest, 0.6f},
    {"abdomen", R::Spine, 0.8f},    {"abdomen", R::Chest, 0.3f},     {"torso", R::Spine, 0.7f},
    {"torso", R::Chest, 0.5f},      {"back", R::Spine, 0.6f},        {"back", R::Chest, 0.5f},
    {"lumbar", R::Spine, 0.8f},     {"belly", R::Spine, 0.7f},       {"stomach", R::Spine, 0.7f},
    {"chest", R::Chest, 1.0f},      {"chest", R::Spine, 0.4f},       {"upperchest", R::Chest, 1.0f},
    {"thorax", R::Chest, 1.0f},     {"ribcage", R::Chest, 1.0f},     {"ribs", R::Chest, 0.8f},
    {"neck", R::Neck, 1.0f},        {"neck", R::Head, 0.2f},         {"head", R::Head, 1.0f},
    {"skull", R::Head, 1.0f},       {"cranium", R::Head, 1.0f},      {"clavicle", R::Shoulder, 1.0f},
    {"clav", R::Shoulder, 1.0f},    {"collar", R::Shoulder, 1.0f},   {"collarbone", R::Shoulder, 1.0f},
    {"scapula", R::Shoulder, 0.9f}, {"shoulder", R::Shoulder, 0.8f}, {"shoulder", R::UpperArm, 0.5f},
    {"shldr", R::UpperArm, 0.9f},   {"shldr", R::Shoulder, 0.3f},    {"upperarm", R::UpperArm, 1.0f},
    {"uparm", R::UpperArm, 1.0f},   {"humerus", R::UpperArm, 1.0f},  {"arm", R::UpperArm, 0.7f},
    {"arm", R::Forearm, 0.2f},      {"forearm", R::Forearm, 1.0f},   {"lowerarm", R::Forearm, 1.0f},
    {"lowarm", R::Forearm, 1.0f},   {"loarm", R::Forearm, 1.0f},     {"elbow", R::Forearm, 0.8f},
    {"radius", R::Forearm, 0.9f},   {"ulna", R::Forearm, 0.9f},      {"hand", R::Hand, 1.0f},
    {"wrist", R::Hand, 0.8f},       {"thigh", R::Thigh, 1.0f},       {"upleg", R::Thigh, 1.0f},
    {"upperleg", R::Thigh, 1.0f},   {"femur", R::Thigh, 1.0f},       {"leg", R::Thigh, 0.5f},
    {"leg", R::Shin, 0.6f},         {"lowerleg", R::Shin, 1.0f},     {"lowleg", R::Shin, 1.0f},
    {"loleg", R::Shin, 1.0f},       {"calf", R::Shin, 1.0f},         {"shin", R::Shin, 1.0f},
    {"knee", R::Shin, 0.8f},        {"tibia", R::Shin, 0.9f},        {"crus", R::Shin, 0.9f},
    {"foot", R::Foot, 0.9f},        {"foot", R::Toe, 0.3f},          {"ankle", R::Foot, 0.9f},
    {"toe", R::Toe, 1.0f},          {"toes", R::Toe, 1.0f},          {"toebase", R::Toe, 1.0f},
    {"ball", R::Toe, 0.9f},
};

// Words of bones that are none of the 21. Whatever else the name says, such a bone stays unmapped.
constexpr std::string_view kHelperWords[] = {
    // twist and corrective segments
    "twist",
    "roll",
    "helper",
    "hlp",
    "aux",
    "corrective",
    "correct",
    "share",
    "bendy",
    // IK, controls and rig mechanics
    "ik",
    "pole",
    "target",
    "tgt",
    "ctrl",
    "control",
    "mch",
    "org",
    "wgt",
    "locator",
    "effector",
    "upvector",
    "cancel",
    "master",
    "groove",
    "null",
    "dummy",
    // ends
    "nub",
    "end",
    "tip",
    "top",
    "leaf",
    // fingers, palm and foot details
    "thumb",
    "index",
    "middle",
    "ring",
    "pinky",
    "pinkie",
    "little",
    "finger",
    "fingers",
    "fing",
    "digit",
    "pink",
    "carpal",
    "metacarpal",
    "metatarsal",
    "metatarsals",
    "phalanx",
    "phalange",
    "palm",
    "heel",
    "nail",
    // face
    "eye",
    "eyes",
    "eyeball",
    "jaw",
    "tongue",
    "teeth",
    "tooth",
    "brow",
    "eyebrow",
    "lid",
    "eyelid",
    "lip",
    "lips",
    "mouth",
    "nose",
    "ear",
    "cheek",
    "chin",
    "face",
    "facial",
    // props and attachments
    "prop",
    "weapon",
    "gun",
    "sword",
    "shield",
    "bag",
    "backpack",
    "holster",
    "socket",
    "attach",
    "attachment",
    "mount",
    "slot",
    "camera",
    "cam",
    // spring / secondary
    "hair",
    "skirt",
    "cloth",
    "cape",
    "coat",
    "tail",
    "spring",
    "sec",
    "bust",
    "breast",
    "boob",
    "jiggle",
    "physics",
    "phys",
    "dyn",
    "dynamic",
    "wing",
    "ribbon",
    "hood",
    "belt",
    "tie",
    "accessory",
    "acc",
    "sleeve",
    "butt",
    "glute",
};

constexpr std::string_view kGluedHelperWords[] = {
    "twist",  "thumb",  "index",  "middle", "pinky",  "finger", "skirt",  "spring", "breast",
    "weapon", "helper", "target", "carpal", "jiggle", "sleeve", "ribbon", "hair",   "tail",
};

} // namespace

BoneRole roleOf(HumanoidBoneType type)
{
    const int index = toIndex(type);
    if (index <= toIndex(HumanoidBoneType::Head))
        return static_cast<BoneRole>(index);
    return static_cast<BoneRole>(toIndex(HumanoidBoneType::ShoulderLeft) +
                                 (index - toIndex(HumanoidBoneType::ShoulderLeft)) / 2);
}

HumanoidBoneType typeOf(BoneRole role, BodySide side)
{
    const int index = static_cast<int>(role);
    if (index <= static_cast<int>(BoneRole::Head))
        return static_cast<HumanoidBoneType>(index);
    assert(side != BodySide::Center);
    const int base = toIndex(HumanoidBoneType::ShoulderLeft) + 2 * (index - static_cast<int>(BoneRole::Shoulder));
    return static_cast<HumanoidBoneType>(base + (side == BodySide::Right ? 1 : 0));
}

NameEvidence nameEvidence(const NormalizedName& name)
{
    NameEvidence out;
    const std::vector<std::string>& tokens = name.tokens;
    auto has = [&](std::string_view word) { return std::find(tokens.begin(), tokens.end(), word) != tokens.end(); };
    const bool neck = has("neck");
    // 3ds Max CAT names limb parts after the limb: LArmPalm is the hand, LLegDigit11 a toe (LArmDigit11 a finger).
    // A palm or digit named without its limb (Rigify's palm.01, a HandPalm) stays a helper.
    const bool armPalm = has("palm") && has("arm");
    const bool legDigit = has("digit") && has("leg") && !has("arm");
    for (const std::string& token : tokens) {
        if ((armPalm && token == "palm") || (legDigit && token == "digit"))
            continue;
        // Character Creator's neck bones are NeckTwist01/02: a twisting neck is still the neck.
        if (neck && (token == "twist" || token == "roll"))
            continue;
        // Daz's lMid1 is a finger, Kinect's SpineMid is the spine: "mid" is a finger only on a side.
        if (token == "mid" && name.sideFromName)
            out.helper = true;
        if (std::find(std::begin(kHelperWords), std::end(kHelperWords), token) != std::end(kHelperWords))
            out.helper = true;
        // Lower-case exports glue words together (upperarmtwist, handindex, ponytail): the long, unambiguous
        // helper words count inside a token too.
        for (const std::string_view word : kGluedHelperWords) {
            if (token.size() > word.size() && token.find(word) != std::string::npos)
                out.helper = true;
        }
    }
    std::vector<bool> used(tokens.size(), false);
    auto apply = [&](std::string_view word) {
        bool matched = false;
        for (const Word& entry : kWords) {
            if (entry.text != word)
                continue;
            float& slot = out.role[static_cast<std::size_t>(entry.role)];
            slot = std::max(slot, entry.strength);
            matched = true;
        }
        return matched;
    };
    for (std::size_t i = 0; i + 1 < tokens.size(); ++i) {
        if (used[i])
            continue;
        if (apply(tokens[i] + tokens[i + 1])) {
            used[i] = used[i + 1] = true;
            out.known = true;
        }
    }
    for (std::size_t i = 0; i < tokens.size(); ++i) {
        if (!used[i] && apply(tokens[i]))
            out.known = true;
    }
    if (armPalm || legDigit) {
        float& slot = out.role[static_cast<std::size_t>(armPalm ? R::Hand : R::Toe)];
        slot = std::max(slot, 1.0f);
        out.known = true;
    }
    if (out.known) {
        // A recognised word that does not fit a role counts against it.
        for (float& value : out.role) {
            if (value == 0.0f)
                value = -0.4f;
        }
    }
    return out;
}

} // namespace rigscope
