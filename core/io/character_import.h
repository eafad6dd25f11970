#pragma once
// From a parsed glTF document to the rig model, with the semantic validation tinygltf does not do:
// joint indices within the skin, inverse bind matrix counts, node cycles, sampler times strictly
// increasing and finite, sampler output counts. Vertices with more than 4 influences keep the 4 largest,
// renormalised, and a warning says how many.
//
// Memory: an accessor is decoded once and every primitive that reads it holds the same array (Primitive's
// SharedArrays; so do primitives on the same JOINTS_n/WEIGHTS_n sets, and primitives without indices of one
// vertex count share their generated list), so the Character holds each accessor's data once. Consumers
// that lay primitives out for hot loops (skinned mesh data, vertex buffers) still copy each use, so the
// limit counts every use: the decoded mesh and skin data of one import, counted at every use, may not exceed
// kMaxDecodedBytesPerBufferByte times the bytes of all buffers plus kMaxVirtualBytesPerImport, and the part
// decoded from accessors without a bufferView (zeros, maybe sparse) may not exceed
// kMaxVirtualBytesPerImport. Beyond either, the import fails naming the accessor whose use crossed the
// limit. Animation samplers are not counted here (clip storage is another matter). Node transforms and
// normals that are not finite as 32-bit floats are refused ("nodes[3].translation[0]").

#include "core/common/result.h"
#include "core/io/gltf_document.h"
#include "core/rig/character.h"

#include <cstdint>

namespace rigscope {

inline constexpr std::uint64_t kMaxDecodedBytesPerBufferByte = 16;
inline constexpr std::uint64_t kMaxVirtualBytesPerImport = std::uint64_t(64) << 20;

Result<Character> importCharacter(const GltfDocument& document);

// readGltfDocument + importCharacter.
Result<Character> loadCharacter(const std::string& path, const ReadOptions& options = {});

} // namespace rigscope
