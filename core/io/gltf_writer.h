#pragma once
// The one glTF writer behind every export (optimized clips, mapping extras, future engine exporters):
//  - compactGltfModel: garbage-collects accessors and bufferViews nothing refers to, renumbers every
//    reference to them, repacks every buffer from the bufferViews that remain and drops emptied buffers;
//  - serializeGltfModel: the bytes of a .glb or an embedded-buffer .gltf, in memory (so a size can be known
//    before anything is written);
//  - writeGltfDocument (declared in gltf_document.h): serializeGltfModel, then writeFileAtomically
//    (core/output/atomic_write.h), so a failure leaves the destination untouched and says the system's reason.
// Internal to core (it includes tinygltf); other folders use it through gltf_document.h and the exporters.

#include "core/common/result.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace tinygltf {
class Model;
}

namespace rigscope::io {

// Compaction in place. Accessors referenced from meshes (attributes, indices, morph targets), skins,
// animation samplers and EXT_mesh_gpu_instancing are kept; bufferViews referenced from kept accessors
// (including sparse indices/values), images and KHR_draco_mesh_compression are kept; the rest is dropped.
// Kept items keep their order. Each buffer is rebuilt from its kept views in bufferView order, every view
// starting at a multiple of 4 (zero padding), and a buffer left empty is dropped (byteLength must be >= 1).
// Extensions that could hold other accessor/bufferView/buffer indices cannot be renumbered safely: when
// `extensionsUsed` names one outside the supported list (KHR_materials_*, KHR_texture_transform,
// KHR_texture_basisu, EXT_texture_webp, EXT_texture_avif, KHR_lights_punctual, KHR_mesh_quantization,
// KHR_xmp_json_ld, KHR_draco_mesh_compression, EXT_mesh_gpu_instancing, and VRM's: VRM, VRMC_vrm,
// VRMC_springBone, VRMC_node_constraint, VRMC_materials_mtoon) the model is refused, unchanged,
// with an Error at "extensionsUsed" naming it; a bufferView on a missing buffer or past its end is an
// Error at "bufferViews[i]" (the file's index), the model again unchanged.
// `file` names the document in errors.
Result<void> compactGltfModel(tinygltf::Model& model, const std::string& file);

// Points every reference to an accessor at the first accessor with the same description (type, component
// type, normalized, count, min/max, name, extras, extensions) and the same bytes, for non-sparse accessors
// whose elements are tightly packed (others are left alone). The decoded data of every mesh, skin and
// animation is unchanged; the duplicates are left unreferenced for compactGltfModel to drop. Returns how
// many accessors were merged.
std::size_t mergeIdenticalAccessors(tinygltf::Model& model);

// The bytes of the file `model` would be written as: GLB (buffer 0 in the BIN chunk, whatever its uri)
// when `binary`, else compact JSON with buffers embedded as data URIs; numbers in their shortest spelling
// (core/io/serialized_json.h). Images are written as read (core/io/image_passthrough.h). Errors (out of memory,
// tinygltf refusing) name `file`.
Result<std::string> serializeGltfModel(const tinygltf::Model& model, bool binary, const std::string& file);

// True when `path` ends in .glb (any case): the format serializeGltfModel should be asked for.
bool isBinaryGltfPath(const std::string& path);

// The bytes of a file on disk as the glTF it is: the file itself plus the external (non data-URI) buffers
// `model` names relative to it. 0 for a file that cannot be read.
std::uint64_t gltfFileBytesOnDisk(const tinygltf::Model& model, const std::string& path);

} // namespace rigscope::io
