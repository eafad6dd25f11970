#pragma once
// The one test every file RigScope reads passes first (a model, an external buffer or image, a mapping
// profile): it must be a regular file. Opening a FIFO for reading blocks until a writer comes, and a device
// can be endless, so the test looks at the path with stat() and never opens it.

#include <string>

namespace rigscope::io {

// What `path` is when it exists but is not a regular file ("is a directory, not a file", "is a FIFO, not
// a regular file", "is a socket, not a regular file", "is a device or other special file, not a regular
// file"); empty for a regular file (or a symbolic link to one) and for a path that does not exist, which
// callers word themselves. The reason does not repeat the path.
std::string specialFileReason(const std::string& path);

} // namespace rigscope::io
