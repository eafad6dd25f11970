#pragma once
// The VRM humanoid block of a glTF file: written as VRM 1.0's `VRMC_vrm` extension (specVersion, meta,
// humanoid.humanBones) or VRM 0.x's `VRM` extension (meta, humanoid.humanBones array), and read back from
// either. Field by field, with defaults and what is lost, in core/profile/FORMATS.md.
//
// Writing copies the document and adds the extension (the root `extensions` and `extensionsUsed`); every other
// part of the file is written back as it was read, as for the boneType extras. Over a VRM of the same version
// the file's block is kept whole and only its humanoid's humanBones follow the mapping; over the other version
// the humanoid and the meta are converted and the old version's blocks are dropped, with findings (meta:
// core/profile/vrm_meta.h; what is not carried over: core/profile/vrm_version_change.h).

#include "core/common/result.h"
#include "core/io/gltf_document.h"
#include "core/mapping/bone_mapping.h"
#include "core/profile/mapping_profile.h"
#include "core/profile/vrm_meta.h"
#include "core/rig/character.h"

#include <optional>
#include <string>
#include <vector>

namespace rigscope {

struct VrmHumanBoneEntry {
    HumanBone bone;
    int node = -1; // glTF node index
};

struct VrmHumanoid {
    VrmVersion version = VrmVersion::V1;
    std::vector<VrmHumanBoneEntry> bones; // in the file's order
};

// Adds the VRM extension for `mapping` (its bones parallel to the joints of skin mapping.skin of the document)
// to a copy of `document`. The humanBones written: where the file has a VRM humanoid, its bones in the file's
// order, each kept (as written, limits and extras included, when the file's humanoid is `version`'s) when the
// mapping puts that bone on the same node, given the mapping's node when it moved, dropped when the mapping gives
// its joint no such bone; bones on nodes that are not joints of the skin (which the mapping cannot speak for)
// are kept; then the mapping's other bones in the humanoid table's order. Fails, naming the document's file, when a
// bone VRM requires (1.0: 15; 0.x: those, chest and neck) is not among them, listing the missing types; when the
// document's skin does not match the mapping; when the file's VRM humanoid is malformed (readVrmHumanoid's errors);
// when the file's VRM licence forbids modification and not `writeDespiteLicence` (checkVrmModificationLicence; with it,
// the finding says so). Returns the findings: meta fields that took their default, what a change of version does not
// carry over, and where the rest pose differs from what VRM expects (facing +Z, T-pose, positive scales).
struct VrmDocument {
    GltfDocument document;
    std::vector<std::string> findings;
};
Result<VrmDocument> withVrmHumanoid(const GltfDocument& document, const Character& character,
                                    const BoneMapping& mapping, VrmVersion version, const VrmMeta& meta,
                                    bool writeDespiteLicence = false);

// withVrmHumanoid written to `path` as a binary glTF (a .vrm is a .glb), atomically. The single place where
// VRM bytes reach the disk. Errors name `path` when writing fails.
Result<std::vector<std::string>> writeVrm(const GltfDocument& document, const Character& character,
                                          const BoneMapping& mapping, VrmVersion version, const VrmMeta& meta,
                                          const std::string& path, bool writeDespiteLicence = false);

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
