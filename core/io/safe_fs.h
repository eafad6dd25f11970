#pragma once
// Internal to core/io: the file access tinygltf is allowed while it parses one model. Every external
// buffer or image goes through these callbacks, which accept only regular files inside the model's
// folder (unless paths outside are allowed) and no larger than a limit. This is what defuses a URI such
// as "%00": tinygltf would otherwise open the folder itself and allocate its reported size (2^63 bytes).

#include <tiny_gltf.h>

#include <cstdint>
#include <string>

namespace rigscope::io {

struct SafeFsContext {
    std::string folder;         // canonical absolute path of the model's folder, no trailing slash
    bool allowOutside = false;  // accept regular files anywhere
    std::uint64_t maxBytes = 0; // largest file accepted
    std::string lastRefusal;    // why the last file was refused, for the error message
};

// Callbacks bound to `context`, which must outlive every tinygltf call that uses them. Writing is refused:
// core writes files itself, atomically.
tinygltf::FsCallbacks makeSafeFsCallbacks(SafeFsContext* context);

// Why `path` may not be read under `context`, or empty when it may.
std::string refuseReason(const SafeFsContext& context, const std::string& path);

} // namespace rigscope::io
