#pragma once
// Carrying an artist's hand edits from one version of a character to the next (the file was re-exported
// and reloaded): edits are identified by the joint's name, since joint indices change when the DCC tool
// adds or removes bones. An edit whose joint no longer exists (renamed or deleted) is dropped and named,
// never lost silently.

#include "core/mapping/bone_mapping.h"
#include "core/rig/character.h"

#include <string>
#include <vector>

namespace rigscope {

struct HandEdit {
    std::string joint; // the joint's node name
    BoneAssignment assignment;
};

struct HandEditTransfer {
    std::vector<std::string> kept;    // joint names whose edit was applied
    std::vector<std::string> dropped; // joint names not found among the new skin's joints
};

// The bones of `mapping` set by hand, by joint name, in joint order; with `automatic` (the mapper's answer
// for the same skin), also the bones whose humanoid bone differs from it (a profile's entries, a mirror).
// Joints without a name cannot be found again and are listed with an empty name (dropped on transfer).
std::vector<HandEdit> collectHandEdits(const Character& character, const BoneMapping& mapping,
                                       const BoneMapping* automatic = nullptr);

// Applies `edits` to `mapping` (a mapping of `character`'s skin mapping.skin): each edit's assignment
// replaces the bone of the same name (the first joint of that name), and a bone the mapper had given the
// same humanoid bone loses it (a type belongs to one bone). The order of `kept` and `dropped` follows `edits`.
HandEditTransfer applyHandEdits(const Character& character, BoneMapping& mapping, const std::vector<HandEdit>& edits);

} // namespace rigscope
