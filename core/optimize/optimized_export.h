#pragma once
// Writing optimized clips back into a glTF file with everything else kept as it was.
//
// The new document is a copy of the source in which:
//  - every animation channel that the importer turned into a clip channel gets a sampler whose input
//    accessor holds its key times (float, with min/max) and whose output accessor holds its values, at the
//    source output's component type (float, or the source's normalized integers: the kept keys were
//    dequantized from those integers, so re-quantizing gives them back exactly), or normalized SHORT for
//    rotations and [-1, 1] weights when ExportSettings::quantize (core/optimize/output_quantization.h);
//  - accessors are shared wherever their bytes are equal: channels whose times are identical (after
//    reduction, or because they still share the source's input) read one input accessor, identical outputs
//    one output accessor, and channels with identical sampler data and interpolation one sampler;
//  - all of that new animation data is packed into ONE bufferView of buffer 0;
//  - channels the importer did not import keep their original sampler data;
//  - the one glTF writer (core/io/gltf_writer.h) then drops the accessors and bufferViews nothing uses any
//    more, renumbers every index, and repacks the buffers. Meshes, images, materials, extras and extensions
//    are written back as read. Unsupported extensions are refused there (Error at "extensionsUsed").
//
// `optimized` must be the character imported from `source` (same clips, one per animation, same
// channels), with its clips reduced by KeyframeOptimizer.

#include "core/common/result.h"
#include "core/io/gltf_document.h"
#include "core/optimize/optimize_stats.h"
#include "core/rig/character.h"

#include <cstdint>
#include <string>
#include <vector>

namespace rigscope {

struct ExportSettings {
    bool quantize = false; // rotations and [-1, 1] weights as normalized SHORT (see output_quantization.h)
    bool binary = true;    // GLB; false: .gltf JSON with embedded buffers (chosen from the output path)
};

// Bytes of one value component of every clip channel's sampler output as it will be written
// ([clip][channel]; 4 for float, 1 or 2 for normalized integers; 2 for quantizable channels when
// `quantize`), for KeyframeOptimizer's statistics. Channels whose sampler cannot be found count as float.
std::vector<std::vector<int>> outputComponentBytes(const GltfDocument& source, const Character& character,
                                                   bool quantize = false);

Result<GltfDocument> buildOptimizedDocument(const GltfDocument& source, const Character& optimized,
                                            const ExportSettings& settings = {});

// Fills the byte statistics of `stats` (the optimizer's result for `optimized`) with what is really in the
// files, without writing anything: per track, bytesBefore is the size of its sampler's input and output
// accessors in the source file and bytesAfter the same in the optimized file (accessor data only: count x
// element size; padding and JSON are not counted). An accessor shared by several tracks is attributed to
// the FIRST track that uses it, in file order (clips, then channels), so the tracks' bytes add up to the
// file's animation data exactly and a track that reuses another's time array shows only its values.
// Clip and file totals are re-summed. stats.fileBytesBefore is the source file on disk (plus its external
// buffers), stats.fileBytesAfter the exact size the optimized file will have (built and serialised in
// memory). Errors as buildOptimizedDocument.
Result<void> measureExportBytes(const GltfDocument& source, const Character& optimized, FileStats& stats,
                                const ExportSettings& settings = {});

struct ExportOptions {
    bool allowOverwritingSource = false; // writing onto the source model file is refused unless set
    bool quantize = false;               // ExportSettings::quantize
    bool writeDespiteLicence = false;    // a VRM whose licence forbids modification is refused unless set
};

// buildOptimizedDocument + the one writer (atomic; .glb binary, else .gltf; images embedded when written to
// another folder, with a line in `findings`). Refuses an output path that is an input or a file an input
// references (core/output/input_protection.h); options.allowOverwritingSource allows the source model file
// itself, never its buffers or images. Refuses a VRM whose licence forbids modification unless
// options.writeDespiteLicence (checkVrmModificationLicence, core/profile/vrm_meta.h). A VRM's blocks are written
// back as read, whatever the output's suffix.
Result<void> exportOptimizedDocument(const GltfDocument& source, const Character& optimized,
                                     const std::string& outputPath, const ExportOptions& options = {},
                                     std::vector<std::string>* findings = nullptr);

} // namespace rigscope
