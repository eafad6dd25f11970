#pragma once
// Internal to core/io: inconsistencies in real files that the ecosystem (three.js, Godot, Blender) reads,
// accepted here with a warning that names the violation. Each rule accepts bookkeeping that disagrees
// with itself, never a read outside the data the file holds.
//
// Rule 1, GLB buffer shorter than its BIN chunk (the Khronos validator: BUFFER_VIEW_TOO_LONG): when
// buffers[0] of a GLB has no uri, a byteLength below the BIN chunk's length and bufferViews reaching past
// byteLength but not past the chunk (Godot's exporter wrote such files), the buffer takes the chunk's bytes
// up to the farthest such view; three.js reads the views from the whole chunk the same way. Views past
// the chunk are still refused (structural validation), as is a byteLength above the chunk (preflight), and
// images stay bounded by byteLength (tinygltf decodes them from its copy of byteLength bytes, before this rule).

#include <tiny_gltf.h>

#include <cstddef>
#include <string>
#include <vector>

namespace rigscope::io {

// Applies rule 1 to a model tinygltf parsed from a GLB whose BIN chunk is `bin` (`binLength` bytes;
// null/0 when there is none). Appends one warning per rule applied.
void acceptShortGlbBuffer(tinygltf::Model& model, const unsigned char* bin, std::size_t binLength,
                          std::vector<std::string>& warnings);

} // namespace rigscope::io
