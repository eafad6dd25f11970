#pragma once
// A character file opened once: the parsed glTF document (what exporters write back), the rig model
// imported from it, and the evaluation data built from that. Immutable after opening and shared by
// pointer between the GUI's document, its panels and its worker threads, so nothing reads the file
// again or copies the character. (The editable bone mapping lives beside it, in the GUI's document.)

#include "core/common/result.h"
#include "core/evaluation/bind_pose_check.h"
#include "core/evaluation/character_evaluation.h"
#include "core/io/gltf_document.h"
#include "core/mapping/bone_mapping.h"
#include "core/rig/character.h"

#include <functional>
#include <memory>
#include <stop_token>
#include <string>

namespace rigscope {

struct OpenedCharacter {
    // Builds the evaluation data of `character` and checks its bind pose. `file` may be empty (a character
    // made in memory).
    OpenedCharacter(GltfDocument file, Character character);
    OpenedCharacter(const OpenedCharacter&) = delete; // the evaluation points into `character`
    OpenedCharacter& operator=(const OpenedCharacter&) = delete;

    bool hasFile() const { return static_cast<bool>(file.model); }

    GltfDocument file;
    Character character;
    CharacterEvaluation evaluation;
    BindPoseCheck bindPoseCheck; // does the bind box engines cull with hold the rest-pose mesh, and if not, why
};

using OpenedCharacterPtr = std::shared_ptr<const OpenedCharacter>;

// What openCharacterFile reports as it goes (stage 1 to kOpenStages), from the thread that runs it.
constexpr int kOpenStages = 4;
using OpenProgress = std::function<void(int stage, const char* what)>;

// The mapping a character opens with: `algorithm`'s mapping of skin `skin`, or, when its file declares a VRM
// humanoid, that humanoid (bones on nodes outside the skin left out, with a finding); a malformed humanoid
// leaves the mapper's mapping, with a finding that names the problem.
BoneMapping openingMapping(const OpenedCharacter& opened, MappingAlgorithm algorithm, int skin = 0);

struct OpenedFile {
    OpenedCharacterPtr character;
    BoneMapping mapping; // openingMapping of the character's first skin
};

// Reads, imports, evaluates and maps `path` (a VRM: its own humanoid is the mapping). Checks `stop` between the stages;
// a stop request gives the Error "opening cancelled" and nothing else (the partial work is dropped). Safe to run on any
// thread.
Result<OpenedFile> openCharacterFile(const std::string& path, std::stop_token stop = {},
                                     const OpenProgress& progress = {},
                                     MappingAlgorithm algorithm = MappingAlgorithm::Smart);

// The same steps for a character built in memory (no file behind it).
OpenedFile openCharacter(Character character, MappingAlgorithm algorithm = MappingAlgorithm::Smart);

} // namespace rigscope
