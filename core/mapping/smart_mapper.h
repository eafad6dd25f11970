#pragma once
// The default mapper: names, sides, conventions, hierarchy and rest pose.
//
// How it decides (the reasons are in smart_mapper.cpp):
//  1. Names are normalised (name_normalizer.h) and read for evidence (bone_vocabulary.h). Bones whose names
//     say helper (twist, IK, pole, nub, finger, eye, prop, spring...) and bones that neither carry skin
//     weights nor have weighted descendants are never assigned (they are "ineligible"); the eligible bones
//     form a reduced tree (each one's parent is its nearest eligible ancestor).
//  2. Limbs come in mirrored pairs: two sibling subtrees of similar size and reach. The two largest pairs
//     that are not inside each other are tried as (legs, arms) both ways; a hypothesis is humanoid when the
//     spine (hips to the arms' branch) and the legs are roughly collinear, the feet lie well below the hips
//     and the hands above the feet. Among humanoid hypotheses the best total of rest-pose fit and name
//     evidence wins.
//  3. Hips = the lowest common ancestor of the legs' branch and the arms' branch, moved up to a weighted
//     parent sitting at the same place when that parent has no other branch (3ds Max Biped's Pelvis above
//     Spine). Spine/chest rule, whatever the number of segments S between hips and the branch the arms
//     hang from (call it the branch bone B): chest = B, spine = the segment just above the hips (or the one
//     whose name says spine/abdomen, lowest first); S = 1: spine = B and there is no chest; S >= 3: the
//     middle segments stay unmapped. Neck = the first bone of the central branch above the shoulder line;
//     head = the first bone of that branch that branches again (eyes, jaw, hair) or ends. When the arms
//     hang from the neck itself (Biped), B is the neck and chest is the segment below it.
//  4. Each limb is a main path (the child with the largest eligible subtree at every step). Arms:
//     [shoulder] upper-arm forearm [hand], chosen so that upper arm / forearm length is about 1.1, the hand
//     is where the fingers branch (or the end), and a shoulder only when a clavicle precedes the upper arm.
//     Legs: thigh shin foot [toe]: thigh / shin about 1.05, the foot low (the ankle), the toe the first bone
//     after it close to the floor; thigh bones sitting exactly on the hips or on their own child are skipped.
//  5. Sides: the names' side words when a pair's two subtrees disagree on them; otherwise the rest pose:
//     up from the feet to the arms' branch, forward from the ankles to the toes (else the glTF convention,
//     +Z forward for Y-up and -Y for Z-up), left = up x forward. A name/pose disagreement is reported.
//  6. Skeletons with two limb pairs that are not upright (quadrupeds) get the centre chain only (hips,
//     spine, chest, neck, head). Skeletons without limb pairs are mapped from names alone, and every type
//     whose bone is not below its taxonomy parent's bone is dropped.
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
