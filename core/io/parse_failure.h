#pragma once
// Internal to core/io: an Error with a place for a file tinygltf refused. tinygltf 2.7.0's messages name no
// element ("Failed to decode 'uri' : <the whole data URI> in Buffer", "File not found : x.bin", "Invalid
// `byteLength'..."); this finds the element it stopped at and words the problem:
//  - the place is the first element tinygltf did not finish, found by comparing the arrays of the JSON
//    with what tinygltf had parsed so far (it parses arrays in a fixed order and stops at the first
//    failure): "buffers[2]", "accessors[7]", ...; "asset" for the asset, no place for the top level;
//  - a refused external file names the URI and the real reason (a directory, a FIFO, a symbolic link out
//    of the folder, over the size limit, absent), from SafeFsContext;
//  - a data URI that does not decode says why (not base64, a bad character and where, or a decoded
//    length that is not byteLength), never echoing the URI;
//  - anything else is tinygltf's first line, with data URIs elided and at most 300 bytes.

#include "core/common/result.h"
#include "core/io/safe_fs.h"

#include <string>
#include <string_view>
#include <vector>

namespace rigscope::io {

// `json`: the text tinygltf parsed; `partial`: the model as tinygltf left it; `err`: its error text.
// The Error has no file (the caller adds it).
Error explainParseFailure(std::string_view json, const tinygltf::Model& partial, const std::string& err,
                          const SafeFsContext& fs);

// tinygltf's warnings, one per line, with an image the callbacks refused given its real reason: its
// "File not found : URI" and "Failed to load external 'uri' for image[N] ..." lines become one line,
// "images[N]: uri 'URI' <reason>; the image is kept as a reference" (tinygltf says "not found" whatever
// the refusal was). Other lines are kept as they are.
std::vector<std::string> explainLoadWarnings(std::vector<std::string> warnings, const SafeFsContext& fs);

} // namespace rigscope::io
