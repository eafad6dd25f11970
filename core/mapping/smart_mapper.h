#pragma once
// The default mapper: names, sides, conventions, hierarchy and rest pose.
//
// How it decides (the reasons are in smart_mapper.cpp):
//  1. Names are normalised (name_normalizer.h) and read for evidence (bone_vocabulary.h). Bones whose names
//     say helper (twist, IK, pole, nub, finger, eye, prop, spring...) and bones that deform nothing (no
//     skin weight in any skin, no rigid mesh hanging below them) and have no deforming descendant are never
//     assigned ("ineligible"); the eligible bones form a reduced tree (each one's parent is its nearest
//     eligible ancestor). A rig without any mesh counts every bone as deforming.
//  2. Limbs come in mirrored pairs: two sibling subtrees of similar size and reach whose ends lie apart. The
//     longest pairs are tried as (legs, arms) both ways. A hypothesis is rejected when the arms hang from an
//     ancestor of the legs' branch, when the legs' top is not well above their feet, when the hands are not
//     above the feet, or when some bone of the body hangs well below the feet (a skirt taken for legs). It is
//     humanoid (upright) when the spine continues the legs' line and the hands hang above 40% of the height
//     of the arms' branch. Among humanoid hypotheses the best total of rest-pose fit and name evidence wins.
//  3. Hips = the lowest common ancestor of the legs' branch and the arms' branch, moved up to a weighted
//     parent sitting at the same place when that parent has no other branch (3ds Max Biped's Pelvis above
//     Spine); a name saying hips decides between those. Spine/chest rule, whatever the number S of
//     segments between hips and the bone the arms hang from (the branch bone B): chest = B, spine = the
//     segment just above the hips (or the lowest one whose name says spine/abdomen), passing over segments
//     that sit on the hips, turn back down or carry no weights (offset-and-return pairs); S = 1: spine = B and
//     there is no chest; S >= 3: the middle segments stay unmapped. Neck = the first bone of B's upward
//     branch named neck, else the first one at or above the shoulder line; head = the bone where that branch
//     ends or splits again (eyes, jaw, hair), stepping back over a facial root that does not rise above it
//     and over the nub on top of the skull (a leaf named end/tip/leaf, or deforming less than a quarter of what the
//     bone below it deforms; in rigs without weights, a long leaf). When the arms hang from the neck itself
//     (Biped) B is the neck and chest is the segment below it.
//  4. Each limb is a main path (the child with the largest eligible subtree at every step), and every choice
//     of bones along it is scored. Arms, [shoulder] upper-arm forearm [hand]: upper arm / forearm length
//     about 1.1, straight elbow, the hand's deforming reach no longer than the forearm, a shoulder only when a
//     clavicle (shorter than 3/4 of the upper arm) precedes the upper arm, bones coinciding with their child
//     skipped. Legs, thigh shin [foot [toe]]: thigh / shin about 1.05, straight knee, the thigh at the hips'
//     height and not on the hips or on its own child, the foot low at the bottom of the vertical line (the
//     ankle), the toe the first bone after it near the floor and at least halfway, horizontally, from the ankle
//     to the foot's far end (not a subtalar or mid-foot joint). Skipped bones (twist segments) cost a little.
//  5. Sides: the names' side words when a pair's two subtrees disagree on them; otherwise the rest pose:
//     up from the feet to the arms' branch, forward from the ankles to the farthest bone of the feet (else the
//     way the knees bend, else the glTF convention: +Z forward for Y-up, -Y for Z-up), left = up x forward.
//     A name/pose disagreement is reported and the names are followed.
//  6. Skeletons with two limb pairs that are not upright (quadrupeds) get the centre chain only (hips,
//     spine, chest, neck, head). Skeletons without limb pairs are mapped from names alone. Finally every type
//     whose bone is not below its nearest mapped taxonomy ancestor's bone is dropped, with a finding.
//  7. The second tier (fingers, eyes, jaw) is found below the chosen hands and head: second_tier_mapper.h.
// Confidence: 0.75 for a structural choice, raised towards 1 by agreeing names and lowered by names that
// say otherwise, by side conflicts and by close alternatives.

#include "core/mapping/bone_mapping.h"
#include "core/mapping/skeleton_analysis.h"

#include <string>
#include <vector>

namespace rigscope {

struct SmartMappingResult {
    std::vector<BoneAssignment> bones; // parallel to view.names
    std::vector<std::string> findings;
};

SmartMappingResult mapSkeletonSmart(const SkeletonView& view);

} // namespace rigscope
