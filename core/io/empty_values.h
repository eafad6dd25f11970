#pragma once
// Internal to core/io: empty arrays, empty objects and nulls inside extras and extensions survive a read and a
// write. tinygltf 2.7.0 drops them on both sides: its reader leaves `"materialValues": []`, `"keywordMap": {}`
// or `null` out of the parsed value (an array loses the element, so later indices shift), and its writer writes
// an empty array or object as `null`. VRM blocks hold many of them.
//  - Reading: restoreDroppedValues puts them back into the parsed values from the original JSON text that
//    tinygltf keeps of every extras and extensions (SetStoreOriginalJSONForExtrasAndExtensions), leaving every
//    other value as tinygltf parsed it; the kept text is then released.
//  - Writing: markEmptyValues replaces each of them by a marker string no file holds, and restoreEmptyValues
//    turns the markers' JSON spelling back into `[]`, `{}` and `null` in the serialised bytes.

#include "core/common/result.h"

#include <string>

namespace tinygltf {
class Model;
}

namespace rigscope::io {

// After a load with the original JSON kept: the dropped empty arrays, objects and nulls back in place.
void restoreDroppedValues(tinygltf::Model& model);

// True when an extras or extensions value of `model` holds an empty array or object or a null (at any depth).
bool hasEmptyValues(const tinygltf::Model& model);

// Replaces, in every extras and extensions value of `model`, each empty array, empty object and null by its
// marker.
void markEmptyValues(tinygltf::Model& model);

// `bytes` as serialised from a marked model (JSON text, or a GLB whose JSON chunk is rewritten) with the
// markers back as `[]`, `{}` and `null`. Errors as rewriteSerializedJson (core/io/serialized_json.h).
Result<std::string> restoreEmptyValues(std::string bytes, bool binary);

} // namespace rigscope::io
