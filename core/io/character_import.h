#pragma once
// From a parsed glTF document to the rig model, with the semantic validation tinygltf does not do:
// joint indices within the skin, inverse bind matrix counts, node cycles, sampler times strictly
// increasing and finite, sampler output counts. Vertices with more than 4 influences keep the 4 largest,
// renormalised, and a warning says how many.

#include "core/common/result.h"
#include "core/io/gltf_document.h"
#include "core/rig/character.h"

namespace rigscope {

Result<Character> importCharacter(const GltfDocument& document);

// readGltfDocument + importCharacter.
Result<Character> loadCharacter(const std::string& path, const ReadOptions& options = {});

} // namespace rigscope
