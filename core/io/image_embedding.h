#pragma once
// Internal to core/io: a copy of a model written to another folder than the one it was read from keeps no
// relative image URI, since the image file is not beside the copy. Such images are embedded, from the encoded
// bytes read with the model (core/io/image_passthrough.h): in a .glb as a bufferView of buffer 0 (the BIN
// chunk), in a .gltf as a data: URI. Embedding rather than copying the files: the output is then one file that
// opens anywhere, and nothing is written beside it that the user did not name.

#include <tiny_gltf.h>

#include <cstdint>
#include <string>
#include <vector>

namespace rigscope::io {

// True when `output` lies in another folder than `source` (both compared after resolving symbolic links); false
// when `source` is empty (a document made in memory has no folder its URIs are relative to).
bool writtenToAnotherFolder(const std::string& source, const std::string& output);

struct ImageEmbedding {
    std::vector<std::string> embedded; // the URIs of the images embedded, in image order
    std::vector<std::string> missing;  // URIs whose file was not read with the model: kept, they will not resolve
};

// Embeds every image given by a relative (non data:) URI. An external image keeps only its URI after reading
// (image_passthrough.h), so its bytes are read here from `sourcePath`'s folder, under the reader's rules: a regular
// file inside that folder (after resolving links), at most `maxFileBytes`; each distinct file is read once, and in
// a .glb the images naming one file share one bufferView. A file that cannot be read so is listed in `missing`.
// For a bufferView the mimeType is taken from the bytes (PNG, JPEG, WebP, KTX2), else from the URI's extension,
// else kept as the file said.
ImageEmbedding embedExternalImages(tinygltf::Model& model, bool binary, const std::string& sourcePath,
                                   std::uint64_t maxFileBytes = 2ull << 30);

// The findings describing `embedding` (none when nothing was embedded or missing).
std::vector<std::string> describeImageEmbedding(const ImageEmbedding& embedding);

} // namespace rigscope::io
