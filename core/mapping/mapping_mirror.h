#pragma once
// Mirror L/R: every sided bone of a mapping, of either tier (arms, legs, eyes, every finger), swapped with its
// twin on the other side, for a mapper or a file that read the sides the wrong way round. Centre bones are
// untouched. The swap is a bijection on sided bones, so every bone stays unique in the mapping.

#include "core/mapping/bone_mapping.h"

#include <vector>

namespace rigscope {

struct MirroredBone {
    int joint = -1;       // index into mapping.bones
    BoneAssignment after; // the twin bone, marked as set by hand (the artist asked for it)
};

// The bones that change, in joint order; empty when the mapping has no sided bone.
std::vector<MirroredBone> mirrorSides(const BoneMapping& mapping);

} // namespace rigscope
