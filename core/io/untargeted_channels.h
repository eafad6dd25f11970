#pragma once
// Internal to core/io: animation channels without a target node. glTF allows `channel.target.node` to be
// absent (the channel then animates nothing core glTF knows, and readers ignore it), but tinygltf 2.7.0
// requires it: it silently drops such a channel while reading, and writes the -1 it stands for as
// `"node": -1` (which no reader accepts). Dropping them would change the file, and an animation left with
// no channel is not written at all, so every later clip would move to another index.
//  - restoreUntargetedChannels puts them back into the model after reading, at their place, with
//    target_node = -1 (their sampler, path, extras and extensions as the file has them);
//  - dropUntargetedNodeIndices removes the `"node": -1` again from the JSON tinygltf writes.
// The importer reports them ("no target node; channel ignored") and no clip channel is made of them.

#include "core/common/result.h"

#include <string>
#include <string_view>

namespace tinygltf {
class Model;
}

namespace rigscope::io {

// True when tinygltf's error text `err` says it dropped such a channel: only then is `json` parsed again.
bool droppedUntargetedChannels(const std::string& err);

// `json`: the text tinygltf parsed into `model` (checked by the preflight). Channels whose target has no
// node are inserted into model.animations[a].channels at their index in the file.
void restoreUntargetedChannels(tinygltf::Model& model, std::string_view json);

// True when some channel of `model` has no target node (dropUntargetedNodeIndices is then needed).
bool hasUntargetedChannels(const tinygltf::Model& model);

// `bytes` as tinygltf wrote them (JSON text, or a GLB: core/io/serialized_json.h) without the
// `"node": -1` of channel targets. Errors as rewriteSerializedJson.
Result<std::string> dropUntargetedNodeIndices(std::string bytes, bool binary);

} // namespace rigscope::io
