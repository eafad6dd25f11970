#pragma once
// A VRM written as the other version than the file's: the old version's blocks leave the copy (a file holds one
// VRM version), and what they held that the new version's block does not carry is named, one finding per kind.
// Internal to core/profile (it includes tinygltf through the model it edits).

#include "core/profile/vrm_meta.h"

#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace rigscope {

// Removes from `model` every block of the VRM version other than `version`: for VRM 1.0 output the `VRM`
// extension; for VRM 0.x output `VRMC_vrm` and every other `VRMC_` extension (spring bones, node constraints,
// MToon materials) from every object that carries extensions (core/io/extension_holders.h), and their names
// from extensionsUsed and extensionsRequired. Appends, for each kind of content the removed blocks held
// (expressions, first person, look-at, spring bones, MToon materials, node constraints, the humanoid's bone
// settings), one finding; none when the model has no other-version block.
void dropOtherVrmVersion(tinygltf::Model& model, VrmVersion version, std::vector<std::string>& findings);

} // namespace rigscope
