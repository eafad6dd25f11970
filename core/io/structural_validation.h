#pragma once
// Internal to core/io: the checks on a parsed glTF model that need no accessor data, which tinygltf 2.7.0
// mostly does not do: every index refers to an existing element, every enum has a spec value, every
// bufferView and accessor range lies inside its buffer (64-bit overflow-safe), the node graph is a forest
// (no cycles, no node with two parents), inverse bind matrix counts match joint counts, and animation
// sampler output counts match input counts (3x for CUBICSPLINE, times the morph target count for weights).
// Checks that need the data (key times, joint and vertex indices) happen during import.

#include "core/common/result.h"

#include <tiny_gltf.h>

namespace rigscope::io {

// The first problem found, with its place ("accessors[12]", "nodes[3].children[1]", ...), or success.
Result<void> validateGltfStructure(const tinygltf::Model& model);

} // namespace rigscope::io
