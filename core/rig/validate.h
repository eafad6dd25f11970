#pragma once
// Model-level validation of a Character, for data that did not come straight from importCharacter
// (edited in the GUI, built in code) and as the importer's last check. It names the place with the glTF
// arrays the Character mirrors ("nodes[3]", "skins[0].joints[2]", "meshes[1].primitives[0]",
// "animations[2].channels[5]"), so the messages read the same as import errors.

#include "core/common/result.h"
#include "core/rig/character.h"

namespace rigscope {

// Fails on the first problem: parent/children links that disagree, node cycles, references out of range
// (mesh, skin, skeleton, joints, channel targets, scene roots), inverse bind matrix count != joint count,
// primitive arrays of different lengths, joint indices >= the joint count of a skin applied to the mesh,
// triangle indices >= the vertex count, key times not finite or not strictly increasing, and value counts
// that do not match key count * components (* 3 for CUBICSPLINE).
Result<void> validate(const Character& character);

} // namespace rigscope
