#pragma once
// Internal to core/io: reading glTF accessors into flat arrays, for every layout the spec allows: any
// component type, normalized integers, byteStride interleaving, matrix column padding, accessors without a
// bufferView (zeros) and sparse substitution. Ranges are checked here with 64-bit overflow-safe arithmetic,
// so a reader call on an unchecked model fails cleanly instead of reading out of bounds.

#include "core/common/result.h"

#include <tiny_gltf.h>

#include <cstdint>
#include <string>
#include <vector>

namespace rigscope::io {

// Byte layout of one accessor element. components == 0 means the componentType/type pair is invalid.
struct ElementLayout {
    int components = 0;     // scalars per element (16 for MAT4)
    int componentBytes = 0; // 1, 2 or 4
    int rows = 0;           // rows per column (components for non-matrix types)
    int columns = 0;        // 1 for non-matrix types
    int columnStride = 0;   // bytes between columns: matrix columns start on 4-byte boundaries
    int elementBytes = 0;   // bytes one element occupies when tightly packed
};
ElementLayout elementLayout(int componentType, int type);

std::string accessorPlace(int index); // "accessors[12]"

// The most element bytes accepted for an accessor without a bufferView (all zeros, maybe sparse): such
// accessors cost memory without costing file bytes, so a tiny file could otherwise ask for gigabytes.
constexpr std::uint64_t kMaxVirtualAccessorBytes = std::uint64_t(64) << 20;

// Checks that accessor `index` (and its sparse parts) lie inside their bufferViews and that those lie
// inside their buffers. Errors have place "accessors[i]" (or "accessors[i].sparse...").
Result<void> checkAccessorRanges(const tinygltf::Model& model, int index);
// Checks bufferViews[index] against its buffer.
Result<void> checkBufferViewRange(const tinygltf::Model& model, int index);

// count * components floats; normalized integers map to [0,1] / [-1,1] as the spec says, other integers
// convert by value.
Result<std::vector<float>> readAccessorAsFloats(const tinygltf::Model& model, int index);
// count * components unsigned integers; the component type must be UNSIGNED_BYTE/SHORT/INT.
Result<std::vector<std::uint32_t>> readAccessorAsUints(const tinygltf::Model& model, int index);

} // namespace rigscope::io
