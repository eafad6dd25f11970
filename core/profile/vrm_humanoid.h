#pragma once
// The VRM humanoid block of a glTF file: written as VRM 1.0's `VRMC_vrm` extension (specVersion, meta,
// humanoid.humanBones) or VRM 0.x's `VRM` extension (meta, humanoid.humanBones array), and read back from
// either. Field by field, with defaults and what is lost, in core/profile/FORMATS.md.
//
// Writing copies the document and adds the extension (the root `extensions` and `extensionsUsed`); every other
// part of the file is written back as it was read, as for the boneType extras.

#include "core/common/result.h"
#include "core/io/gltf_document.h"
#include "core/mapping/bone_mapping.h"
#include "core/profile/mapping_profile.h"
#include "core/rig/character.h"

#include <optional>
#include <string>
#include <vector>

namespace rigscope {

enum class VrmVersion : std::uint8_t { V1, V0 };

struct VrmMeta {
    std::string name;       // empty: the model's file name without folders and extension
    std::string author;     // empty: "unknown"
    std::string licenseUrl; // empty: kVrmDefaultLicenseUrl
};
inline constexpr const char* kVrmDefaultLicenseUrl = "https://vrm.dev/licenses/1.0/";

struct VrmHumanBoneEntry {
    HumanBone bone;
    int node = -1; // glTF node index
};

struct VrmHumanoid {
    VrmVersion version = VrmVersion::V1;
    std::vector<VrmHumanBoneEntry> bones; // in the file's order
};

// Adds the VRM extension for `mapping` (its bones parallel to the joints of skin mapping.skin of the document)
// to a copy of `document`. Fails, naming the document's file, when a bone VRM requires (1.0: 15; 0.x: those,
// chest and neck) is unmapped, listing the missing types; or when the document's skin does not match the
// mapping; or when it already has the other version's extension. Returns the findings: every meta field that
// took its default, and where the rest pose differs from what VRM expects (facing +Z, T-pose, positive scales).
struct VrmDocument {
    GltfDocument document;
    std::vector<std::string> findings;
};
Result<VrmDocument> withVrmHumanoid(const GltfDocument& document, const Character& character,
                                    const BoneMapping& mapping, VrmVersion version, const VrmMeta& meta);

// withVrmHumanoid written to `path` as a binary glTF (a .vrm is a .glb), atomically. The single place where
// VRM bytes reach the disk. Errors name `path` when writing fails.
Result<std::vector<std::string>> writeVrm(const GltfDocument& document, const Character& character,
                                          const BoneMapping& mapping, VrmVersion version, const VrmMeta& meta,
                                          const std::string& path);

// The document's VRM humanoid: VRMC_vrm when present, else VRM (0.x); nullopt when it has neither. Malformed
// blocks are Errors with the JSON place ("extensions.VRMC_vrm.humanoid.humanBones.leftHand.node"): not an
// object, an unknown bone name, a node that is not an index of the document, a node or bone given twice.
Result<std::optional<VrmHumanoid>> readVrmHumanoid(const GltfDocument& document);

// The humanoid as a mapping of skin `skin`'s joints (confidence 1); bones on nodes that are not joints of the
// skin are left out with a finding.
BoneMapping mappingFromVrm(const VrmHumanoid& humanoid, const Character& character, int skin,
                           std::vector<std::string>& findings);

// The humanoid as a mapping profile keyed by the nodes' names (for applying to another rig by name).
// Nodes without a name, or whose name an earlier bone's node has, are left out.
MappingProfile profileFromVrm(const VrmHumanoid& humanoid, const Character& character, const std::string& file);

} // namespace rigscope
