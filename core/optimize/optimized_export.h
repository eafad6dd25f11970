#pragma once
// Writing optimized clips back into a glTF file with everything else kept as it was.
//
// The new document is a copy of the source in which:
//  - every animation channel that the importer turned into a clip channel gets a fresh sampler (one per
//    channel, in channel order; channels keep their order and targets) whose input accessor holds the
//    optimized key times (float, with min/max) and whose output accessor holds the values at the source
//    output's component type (float, or re-quantized normalized integers: the kept keys were dequantized
//    from those integers, so re-quantizing gives them back exactly);
//  - channels the importer did not import keep their original sampler data;
//  - the old sampler accessors nothing uses any more are dropped, with the bufferViews only they used;
//    every buffer is repacked from the bufferViews that remain (4-byte aligned, in bufferView order), and
//    every index into accessors and bufferViews is renumbered (meshes, skins, animations, images, sparse
//    accessors, KHR_draco_mesh_compression, EXT_mesh_gpu_instancing).
// Extensions that could hold other accessor/bufferView/buffer indices cannot be renumbered safely: a
// source that uses (extensionsUsed) an extension outside the supported list is refused with an Error
// naming it, rather than written wrong.
//
// `optimized` must be the character imported from `source` (same clips, one per animation, same
// channels), with its clips reduced by KeyframeOptimizer.

#include "core/common/result.h"
#include "core/io/gltf_document.h"
#include "core/rig/character.h"

#include <string>
#include <vector>

namespace rigscope {

// Bytes of one value component of every clip channel's sampler output in the source file
// ([clip][channel]; 4 for float, 1 or 2 for normalized integers), for KeyframeOptimizer's statistics.
// Channels whose sampler cannot be found count as float.
std::vector<std::vector<int>> outputComponentBytes(const GltfDocument& source, const Character& character);

Result<GltfDocument> buildOptimizedDocument(const GltfDocument& source, const Character& optimized);

struct ExportOptions {
    bool allowOverwritingSource = false; // writing onto the source file is refused unless set
};

// buildOptimizedDocument + writeGltfDocument (atomic). Refuses an output path that names the source file
// (same file after resolving links) unless options.allowOverwritingSource.
Result<void> exportOptimizedDocument(const GltfDocument& source, const Character& optimized,
                                     const std::string& outputPath, const ExportOptions& options = {});

} // namespace rigscope
