#pragma once
// Quoting data from a file (a URI, a name) inside a one-line message: control bytes would break the line or,
// as a NUL, end it early in C output; a megabyte-long value would drown it.

#include <cstddef>
#include <string>
#include <string_view>

namespace rigscope {

// `text` with control bytes (below 0x20, and 0x7f) written as \xNN, cut to at most `maxBytes` bytes of
// output followed by "..." when it was longer.
std::string printableText(std::string_view text, std::size_t maxBytes = 200);

} // namespace rigscope
