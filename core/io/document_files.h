#pragma once
// Internal to core/io: the files a glTF document was read from (the model, and every external buffer and
// image the parser opened), registered with the output layer (core/output/input_protection.h) so that no
// output replaces them while the document lives.

#include "core/output/input_protection.h"

#include <tiny_gltf.h>

#include <string>
#include <vector>

namespace rigscope::io {

// `path`: the model as the caller named it, registered itself when `modelRead` (readGltfDocument; a parse of
// bytes in memory read no model file). `folder`: where the URIs resolve; `filesRead`: what the parser opened
// (SafeFsContext::filesRead). Each read file is named by the buffer or image URI that leads to it.
ProtectedInputPtr protectDocumentFiles(const std::string& path, bool modelRead, const tinygltf::Model& model,
                                       const std::string& folder, const std::vector<std::string>& filesRead);

} // namespace rigscope::io
