#pragma once
// What a bone's name says about its role, from the words of the conventions artists meet. Conventions
// the vocabulary was written from (documented here because the words are traps as often as clues):
//  - Mixamo / Maya HumanIK: Hips Spine Spine1 Spine2 Neck Head; LeftShoulder (clavicle) LeftArm (upper arm)
//    LeftForeArm LeftHand; LeftUpLeg LeftLeg (the SHIN) LeftFoot LeftToeBase; Character1_ prefixes.
//  - Unreal mannequin: pelvis (the hips), spine_01.., clavicle_l upperarm_l lowerarm_l hand_l, thigh_l
//    calf_l foot_l ball_l (the toe), *_twist_01_*, ik_* bones.
//  - Rigify / Blender metarig: DEF-/ORG-/MCH- prefixes, spine.001, shoulder.L (clavicle), upper_arm.L,
//    forearm.L, hand.L, thigh.L, shin.L, foot.L, toe.L, heel.02.L, palm.01.L (metacarpals).
//  - VRoid / VRM: J_Bip_C_Hips, J_Bip_L_Shoulder (clavicle), J_Bip_L_UpperArm, J_Bip_L_LowerArm,
//    J_Bip_L_UpperLeg, J_Bip_L_LowerLeg, J_Bip_L_ToeBase, J_Sec_* spring bones.
//  - Daz Genesis: hip, pelvis (a helper under hip), abdomenLower, chestUpper, neckLower, lCollar (clavicle),
//    lShldrBend (the UPPER ARM) lShldrTwist, lForearmBend, lHand, lThighBend, lShin, lFoot, lMetatarsals, lToe.
//  - Character Creator: CC_Base_Hip (hips), CC_Base_Pelvis (a helper the thighs hang from), CC_Base_Waist,
//    CC_Base_Spine01, CC_Base_L_Clavicle, CC_Base_L_Upperarm, CC_Base_L_Forearm, CC_Base_L_Calf.
//  - 3ds Max Biped: Bip01 Pelvis, Bip01 L Clavicle, Bip01 L UpperArm, Bip01 L Forearm, Bip01 L Calf,
//    Bip01 L Toe0, *Nub end bones.
//  - SMPL / motion capture (CMU BVH): L_Hip (the THIGH), L_Knee, L_Ankle (the foot), L_Foot (the TOE),
//    L_Collar, L_Shoulder (the UPPER ARM), L_Elbow, L_Wrist (the hand); LHipJoint helpers.
//  - MMD (Japanese): 左肩 shoulder, 左腕 arm, 左ひじ elbow, 左手首 wrist, 左足 leg (the thigh), 左ひざ knee,
//    左足首 ankle, 上半身 upper body, 下半身 lower body, センター centre, 捩 twist, ＩＫ.
//  - 3ds Max CAT: Ribcage (chest), LArmCollarbone, LArm1/LArm2, LArmPalm (the HAND), LLegAnkle (foot),
//    LLegDigit11 (a TOE; LArmDigit11 is a finger): palm and digit are helpers unless the name says their limb.
// Because of those traps, a word gives graded evidence for several roles; the smart mapper lets the
// skeleton's structure and rest pose decide between them.

#include "core/mapping/humanoid_bone_type.h"
#include "core/mapping/name_normalizer.h"

#include <array>

namespace rigscope {

// A sideless position in the humanoid: the 21 types folded by side.
enum class BoneRole : std::uint8_t {
    Hips,
    Spine,
    Chest,
    Neck,
    Head,
    Shoulder,
    UpperArm,
    Forearm,
    Hand,
    Thigh,
    Shin,
    Foot,
    Toe,
};
inline constexpr int kBoneRoleCount = 13;

BoneRole roleOf(HumanoidBoneType type);
// The type of a role on a side (centre roles ignore the side; sided roles need Left or Right).
HumanoidBoneType typeOf(BoneRole role, BodySide side);

struct NameEvidence {
    bool known = false;  // some body word was recognised
    bool helper = false; // a word of something that is none of the 21: twist, finger, IK, nub, eye, prop, spring...
    std::array<float, kBoneRoleCount> role{}; // evidence per role in [-1, 1]; all 0 when nothing is known
};

NameEvidence nameEvidence(const NormalizedName& name);

} // namespace rigscope
