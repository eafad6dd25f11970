#pragma once
// Internal to core/io: rewriting the JSON text of glTF bytes as tinygltf serialised them, after the fact.
//  - rewriteSerializedJson: applies a text rewrite to the whole .gltf, or to a GLB's JSON chunk (re-padded
//    with spaces to a multiple of 4, the BIN chunk moved along unchanged, the header length updated);
//  - compactJsonNumbers: every number token in its shortest spelling of the same decimal value. tinygltf
//    (nlohmann::json) writes a whole double as `2.0` and exponents as `e-08`; a file read as `[2,2,2]` would
//    otherwise grow by two bytes per number every time it is written. The value a reader parses is exactly
//    the same (the digits are not rounded, only redundant zeros, `.` and `+` go).

#include "core/common/result.h"

#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace rigscope::io {

// `rewrite` gets the JSON text and returns the new text, or nullopt to keep the bytes as they are. An Error
// (place "GLB" or "JSON") only when `bytes` are not what tinygltf writes: a caller mistake upstream.
Result<std::string> rewriteSerializedJson(std::string bytes, bool binary,
                                          const std::function<std::optional<std::string>(std::string_view)>& rewrite);

// `json` with each number token outside strings shortened: trailing zeros of the fraction and a fraction
// of only zeros dropped (`2.50` -> `2.5`, `2.0` -> `2`), and in the exponent the `+` sign and leading zeros
// dropped (`1e+05` -> `1e5`, `6.9e-08` -> `6.9e-8`; `1e-00` -> `1`). Everything else, strings included, is
// copied as it is. Text that is not valid JSON is copied with the same rules applied to what looks like
// numbers; it never fails.
std::string compactJsonNumbers(std::string_view json);

} // namespace rigscope::io
