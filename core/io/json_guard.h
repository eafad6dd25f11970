#pragma once
// Bounds the nesting depth of a JSON text before any parser sees it. tinygltf 2.7.0 walks `extras`
// recursively, so a value nested ~20,000 levels deep overflows the stack; this scan is iterative.

#include "core/common/result.h"

#include <cstdint>
#include <string_view>

namespace rigscope::io {

// Scans `json` once, aware of strings and escapes (brackets inside strings do not count). Fails with place
// "JSON" when objects/arrays nest deeper than `maxDepth`, or when brackets do not balance. Other syntax
// errors are left to the parser.
Result<void> checkJsonNesting(std::string_view json, std::uint32_t maxDepth);

} // namespace rigscope::io
