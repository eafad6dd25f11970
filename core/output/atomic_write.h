#pragma once
// The one way RigScope writes a file: every exporter of the CLI and the GUI (glTF documents, mapping profiles
// and engine formats, VRM, screenshots, future exports) calls writeFileAtomically.
//
// Contract:
//  - A destination that is an input, or a file an input references, is refused before anything is touched
//    (checkOutputDestination, core/output/input_protection.h): "refusing to write: it is the buffer 'x.bin' of
//    the input 'model.gltf'".
//  - The bytes go to a temporary file `.NAME.rigscope-XXXXXX` in the destination's folder
//    (core/output/temporary_files.h: removed on SIGINT, SIGTERM and SIGHUP), which is flushed to the disk
//    (fsync) and then renamed over the destination; the folder is synced afterwards so the rename survives a
//    crash.
//  - Every step is checked: open, each write (short writes are retried, EINTR too), fsync, close, rename.
//    On any failure the temporary file is removed and the destination is exactly as it was (absent, or the
//    old file untouched): never an empty or truncated file.
//  - The Error names `path`; its message is "cannot write: " and the system's reason as strerror words it
//    ("No space left on device", "Permission denied", "No such file or directory", ...).
//  - An existing destination keeps its permission bits; a new one gets 0666 minus the umask, as a plain
//    open() would give. A destination that is a symbolic link is replaced by the new file (its target is left
//    as it was), unless the link resolves to an input, which is refused.
//  - A destination that is a directory or another non-regular file (FIFO, device) is refused without
//    touching it.

#include "core/common/result.h"

#include <string>
#include <string_view>

namespace rigscope {

struct WriteOptions {
    // An input model the user asked to replace (optimize --force over its own FILE); see checkOutputDestination.
    std::string mayReplaceInput;
};

Result<void> writeFileAtomically(const std::string& path, std::string_view bytes, const WriteOptions& options = {});

} // namespace rigscope
