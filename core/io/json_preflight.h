#pragma once
// Checks on the glTF JSON that must happen before tinygltf parses it, because tinygltf would act on the
// bad value before anyone could look at the parsed model:
// - integer properties (indices into arrays, enums, sparse counts) outside 0..INT_MAX: tinygltf casts
//   them to int and they wrap silently into valid-looking indices; likewise the node indices of a VRM
//   humanoid (extensions.VRMC_vrm / extensions.VRM), which must also be below the node count;
// - image bufferView ranges: tinygltf hands &buffer[byteOffset] with byteLength to the image decoder
//   without checking either against the buffer;
// - properties tinygltf does check, but with messages that name no place (byteStride, accessor type,
//   primitive indices, GLB buffer length): checked first so the error says where;
// - external URIs that leave the model's folder ("../", absolute paths, schemes) or decode to control
//   bytes such as "%00" (tinygltf then opens the folder itself and allocates its "size").
// - a number beyond a double (1e400), which nlohmann reports without a place: located and named.
// Call after checkJsonNesting: the walk recurses once per nesting level.

#include "core/common/result.h"

#include <cstddef>
#include <string>
#include <string_view>

namespace rigscope::io {

struct PreflightOptions {
    bool allowPathsOutsideFolder = false;
    long long glbBinLength = -1; // the BIN chunk payload length of a GLB (0: no BIN chunk), -1 for .gltf
};

// Fails with the place of the first offending value (e.g. "meshes[0].primitives[0].indices",
// "images[1]", "buffers[0].uri") or with place "JSON" when the text is not a JSON object.
Result<void> preflightGltfJson(std::string_view json, const PreflightOptions& options);

// "line L, column C (byte B)" for nlohmann's parse_error::byte (1-based: the byte it stopped at). Lines and
// columns count from 1, columns in UTF-8 characters; B counts from 0 (exposed for tests).
std::string textPosition(std::string_view text, std::size_t byte);

// Percent-decodes a URI the way tinygltf does before opening it (exposed for tests).
std::string decodeUriPercent(std::string_view uri);

} // namespace rigscope::io
