#pragma once
// The GLB container (binary glTF): a 12-byte header and chunks. Checked here, before tinygltf sees the
// bytes, because tinygltf 2.7.0 accepts a BIN chunk whose length runs to the end of the file and then
// reads 8 bytes past it (it forgets the chunk's own 8-byte header in its bound).

#include "core/common/result.h"

#include <cstddef>
#include <cstdint>

namespace rigscope::io {

struct GlbLayout {
    std::uint32_t declaredLength = 0; // header `length`: the bytes tinygltf may look at
    std::uint32_t jsonOffset = 20;    // where the JSON text starts
    std::uint32_t jsonLength = 0;
    bool hasBin = false;
    std::uint32_t binOffset = 0; // where the BIN payload starts (after its chunk header)
    std::uint32_t binLength = 0;
};

// True when the bytes start with the GLB magic "glTF".
bool hasGlbMagic(const unsigned char* data, std::size_t size);

// Checks the header and the first two chunks against each other and against `size` (the bytes actually
// read). Every chunk must lie wholly inside both the declared length and the file. Errors have place
// "GLB header" or "GLB chunk N" and say which length is inconsistent.
Result<GlbLayout> parseGlbLayout(const unsigned char* data, std::size_t size);

} // namespace rigscope::io
