#pragma once
// Internal to core/io: tinygltf 2.7.0 serialises an element without any property (a scene `{}`, a node
// `{}`, a texture sampler with only defaults) as `null`, because its JSON value stays unset; glTF readers,
// RigScope's own included, refuse `"scenes":[null]`. This puts `{}` back.
//
// Only elements of the top-level arrays (scenes, nodes, samplers, materials, ...) are touched: a `null` there
// is never valid glTF, whereas `null` inside extras is the author's data and is kept.

#include "core/common/result.h"

#include <string>

namespace rigscope::io {

// `bytes` as tinygltf wrote them: JSON text, or a GLB whose JSON chunk is rewritten (core/io/serialized_json.h:
// re-padded, the BIN chunk moved along). Returned unchanged when no top-level
// element is null. An Error only when the bytes are not what tinygltf writes (a caller mistake upstream).
Result<std::string> restoreEmptyObjects(std::string bytes, bool binary);

} // namespace rigscope::io
