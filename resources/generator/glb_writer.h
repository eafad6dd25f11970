#pragma once
// Assembles the sample character as a glTF 2.0 model (one skinned mesh, one skin over every joint, one
// material, the clips) and writes it as a binary .glb with tinygltf's writer. The bytes depend only on
// the inputs: no time stamps, no unordered containers.

#include "body_mesh.h"
#include "clips.h"
#include "skeleton.h"

#include <string>
#include <vector>

namespace sample {

// Returns false (with a message in `error`) when the file cannot be written.
bool writeSampleGlb(const Skeleton& skeleton, const BodyMesh& mesh, const std::vector<ClipData>& clips,
                    const std::string& path, std::string& error);

} // namespace sample
