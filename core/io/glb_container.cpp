#include "core/io/glb_container.h"

#include <cstring>

namespace rigscope::io {

namespace {

constexpr std::uint32_t kMagic = 0x46546C67;     // "glTF"
constexpr std::uint32_t kJsonChunk = 0x4E4F534A; // "JSON"
constexpr std::uint32_t kBinChunk = 0x004E4942;  // "BIN\0"

std::uint32_t readU32(const unsigned char* p)
{
    // GLB is little-endian; assemble bytewise so the reader does not depend on the host.
    return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
}

std::string num(std::uint64_t v)
{
    return std::to_string(v);
}

} // namespace

bool hasGlbMagic(const unsigned char* data, std::size_t size)
{
    return size >= 4 && readU32(data) == kMagic;
}

Result<GlbLayout> parseGlbLayout(const unsigned char* data, std::size_t size)
{
    if (size < 20)
        return makeError("GLB header", "file is " + num(size) + " bytes, shorter than a GLB header and chunk header");
    if (readU32(data) != kMagic)
        return makeError("GLB header", "magic is not 'glTF'");
    const std::uint32_t version = readU32(data + 4);
    if (version != 2)
        return makeError("GLB header", "version " + num(version) + " is not 2");

    GlbLayout layout;
    layout.declaredLength = readU32(data + 8);
    if (layout.declaredLength > size)
        return makeError("GLB header", "declared length " + num(layout.declaredLength) +
                                           " runs past the end of the file (" + num(size) + " bytes)");
    if (layout.declaredLength < 20)
        return makeError("GLB header",
                         "declared length " + num(layout.declaredLength) + " is shorter than the headers");

    layout.jsonLength = readU32(data + 12);
    const std::uint32_t jsonType = readU32(data + 16);
    if (jsonType != kJsonChunk)
        return makeError("GLB chunk 0", "first chunk is not of type JSON");
    if (layout.jsonLength == 0)
        return makeError("GLB chunk 0", "JSON chunk is empty");
    // 64-bit sums: a u32 length near 4 GiB must not wrap around to a small value.
    const std::uint64_t jsonEnd = 20ull + layout.jsonLength;
    if (jsonEnd > layout.declaredLength)
        return makeError("GLB chunk 0", "JSON chunk length " + num(layout.jsonLength) +
                                            " runs past the declared length " + num(layout.declaredLength));

    if (jsonEnd == layout.declaredLength)
        return layout; // no BIN chunk: allowed when every buffer has a uri
    if (jsonEnd + 8 > layout.declaredLength)
        return makeError("GLB chunk 1", "chunk header runs past the declared length " + num(layout.declaredLength));
    const std::uint32_t binLength = readU32(data + jsonEnd);
    const std::uint32_t binType = readU32(data + jsonEnd + 4);
    if (binType != kBinChunk)
        return makeError("GLB chunk 1", "second chunk is not of type BIN");
    const std::uint64_t binEnd = jsonEnd + 8 + binLength;
    if (binEnd > layout.declaredLength)
        return makeError("GLB chunk 1", "BIN chunk length " + num(binLength) + " runs past the declared length " +
                                            num(layout.declaredLength) + " (chunk ends at byte " + num(binEnd) + ")");
    if (binLength % 4 != 0)
        return makeError("GLB chunk 1", "BIN chunk length " + num(binLength) + " is not a multiple of 4");
    layout.hasBin = true;
    layout.binOffset = std::uint32_t(jsonEnd + 8);
    layout.binLength = binLength;
    return layout;
}

} // namespace rigscope::io
