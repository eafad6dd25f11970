#pragma once
// The one way core writes a file: every exporter (glTF documents, mapping profiles, extras, future
// exports) calls writeFileAtomically.
//
// Contract:
//  - The bytes go to a temporary file in the destination's folder, which is flushed to the disk (fsync)
//    and then renamed over the destination; the folder is synced afterwards so the rename survives a crash.
//  - Every step is checked: open, each write (short writes are retried, EINTR too), fsync, close, rename.
//    On any failure the temporary file is removed and the destination is exactly as it was (absent, or the
//    old file untouched): never an empty or truncated file.
//  - The Error names `path`; its message is "cannot write: " and the system's reason as strerror words it
//    ("No space left on device", "Permission denied", "No such file or directory", ...).
//  - An existing destination keeps its permission bits; a new one gets 0666 minus the umask, as a plain
//    open() would give. A destination that is a symbolic link is written through: its target is replaced.
//  - A destination that is a directory or another non-regular file (FIFO, device) is refused without
//    touching it.

#include "core/common/result.h"

#include <string>
#include <string_view>

namespace rigscope {

Result<void> writeFileAtomically(const std::string& path, std::string_view bytes);

} // namespace rigscope
