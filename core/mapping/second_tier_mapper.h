#pragma once
// The smart mapper's second tier: fingers, eyes and jaw, found below the hands and the head the first tier
// chose. Internal to core/mapping (called by mapSkeletonSmart).
//
// Fingers, per hand: the hand's child chains (through a palm bone that fans out into several chains) are
// finger candidates when they stay within reach of the hand (their root closer than 0.9 forearm lengths,
// their extent shorter than one) and no word of theirs says something else (twist, IK, prop, weapon...).
// A chain's bones are its deforming bones, with the nub (an unweighted leaf, or a leaf named end/nub/tip/leaf
// in a rig without weights) dropped. A chain longer than three drops, in turn: a last bone named as a tip
// (end/nub/tip/leaf: weighted tips, Ready Player Me's Index4, UE-style `_leaf`), first bones named metacarpal on a
// finger other than the thumb, the leaf at the end when it carries less than a quarter of the others' mean weight (a
// fingertip that deforms a little), and only then its first bones (the metacarpals of a nameless rig, which are not
// humanoid bones); a chain of one bone is no finger, and a hand with
// fewer than two chains has no fingers. The thumb is the chain lying farthest forward of the hand (the body's forward:
// left x up, with left from the upper arms and up from the hips to the head), the others follow in that order: index,
// middle, ring, little. Finger words in the names (thumb, index, middle, ring, pinky/little) decide instead when every
// chain has a distinct one; where the pose disagrees that is a finding. A thumb's three bones are metacarpal, proximal,
// distal; the other fingers' proximal, intermediate, distal (a two-bone chain gets the first two). Eyes and jaw:
// deforming bones below the head (at most three levels) whose words say eye / eyeball or jaw (not eyelid, eyebrow,
// lash, target...), the one closest to the head for each; eyes take their side from the name, else from the pose. When
// no face bone is named, nameless bones are read from the pose: the eyes are the pair of small bones mirrored about the
// head, level and in front of it, the farthest forward; the jaw the lowest centred bone in front of the head and below
// them (confidence 0.6). The upper chest is never chosen here: the first tier's chest is the bone the arms hang from.
// Confidence: 0.75, plus 0.2 when the name agrees (finger word, eye, jaw) and minus 0.2 when it disagrees; 0.6 for a
// hand with three fingers besides the thumb (taken as index, middle, ring).

#include "core/mapping/bone_mapping.h"
#include "core/mapping/skeleton_structure.h"

#include <array>
#include <string>
#include <vector>

namespace rigscope::mapping_detail {

// `seed` holds the first tier's joint per HumanoidBoneType (-1 when unmapped); `bones` (parallel to the
// view) receives second-tier assignments on bones that have no type; findings are appended.
void mapSecondTier(const SkeletonStructure& s, const std::array<int, kHumanoidBoneTypeCount>& seed,
                   std::vector<BoneAssignment>& bones, std::vector<std::string>& findings);

} // namespace rigscope::mapping_detail
