#pragma once
// Internal to core/io: the file access tinygltf is allowed while it parses one model. Every external
// buffer or image goes through these callbacks, which accept only regular files inside the model's
// folder (unless paths outside are allowed) and no larger than a limit. This is what defuses a URI such
// as "%00": tinygltf would otherwise open the folder itself and allocate its reported size (2^63 bytes).

#include <tiny_gltf.h>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace rigscope::io {

struct SafeFsContext {
    std::string folder;         // canonical absolute path of the model's folder, no trailing slash
    bool allowOutside = false;  // accept regular files anywhere
    std::uint64_t maxBytes = 0; // largest file accepted
    // The last file refused inside the model's folder, for the error message: its URI as tinygltf asked for
    // it (relative to the folder) and why (refuseReason). tinygltf's second probe, relative to the current
    // directory, is refused like any other but not recorded: it would hide the reason with "does not exist".
    std::string refusedUri;
    std::string lastRefusal;
    // Every refusal inside the folder by URI (as refusedUri), so that each image warning can say why.
    std::map<std::string, std::string> refusals;
    // Files that several URIs of the model name (canonical paths, findRepeatedFiles): read from disk once,
    // later requests are served from `readOnce`, which lives as long as the context.
    std::set<std::string> repeatedFiles;
    std::map<std::string, std::shared_ptr<const std::vector<unsigned char>>> readOnce;
    std::function<void(const std::string& path)> onDiskRead; // called before each read from disk (may be empty)
    std::vector<std::string> filesRead; // every file read, as tinygltf named it: what the outputs must not replace
};

// Fills context.repeatedFiles from the buffers' and images' URIs in `json` (data: URIs aside; files that do
// not exist are left to the callbacks to refuse). Invalid JSON leaves it empty.
void findRepeatedFiles(SafeFsContext& context, std::string_view json);

// Callbacks bound to `context`, which must outlive every tinygltf call that uses them. Writing is refused:
// core writes files itself, atomically.
tinygltf::FsCallbacks makeSafeFsCallbacks(SafeFsContext* context);

// Why `path` may not be read under `context`, or empty when it may. The reason does not repeat the path
// ("is a directory, not a file", "does not exist", "is larger than the limit of N bytes (M bytes)",
// "resolves outside the model's folder (a symbolic link)", "is a FIFO, not a regular file", ...).
std::string refuseReason(const SafeFsContext& context, const std::string& path);

} // namespace rigscope::io
