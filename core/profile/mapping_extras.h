#pragma once
// The mapping written into a glTF file as node extras, {"boneType": "upper-arm-left"}, which engines such as
// three.js expose as `userData.boneType`. Only the "boneType" key of the skin's joint nodes is touched:
// other extras keys, other nodes and everything else in the document are written back as they were read.

#include "core/common/result.h"
#include "core/io/gltf_document.h"
#include "core/mapping/bone_mapping.h"

#include <optional>
#include <string>
#include <vector>

namespace rigscope {

// Sets "boneType" on every joint of document.model->skins[mapping.skin] that has a type (either tier), and removes a
// stale "boneType" from joints that have none (an extras object left empty by that is dropped). Fails,
// leaving the model unchanged, when the skin does not exist in the document or its joint count differs
// from mapping.bones, or when a joint that needs the key has extras that are not a JSON object (they
// cannot take a key without losing what they hold); place "nodes[N].extras".
Result<void> addMappingExtras(GltfDocument& document, const BoneMapping& mapping);

// A deep copy of `document` (its own model) with addMappingExtras applied; `document` is not modified. Refused
// when the document is a VRM whose licence forbids modification, unless `writeDespiteLicence`
// (checkVrmModificationLicence, core/profile/vrm_meta.h).
Result<GltfDocument> withMappingExtras(const GltfDocument& document, const BoneMapping& mapping,
                                       bool writeDespiteLicence = false);

// withMappingExtras, written atomically to `path` (writeGltfDocument:
// .glb binary, otherwise .gltf). `document` itself is not modified. Errors name `path` when writing
// fails and the document's file when its content is the problem. `findings`, when given, gets the writer's
// (images embedded for an output in another folder).
Result<void> writeMappingExtras(const GltfDocument& document, const BoneMapping& mapping, const std::string& path,
                                bool writeDespiteLicence = false, std::vector<std::string>* findings = nullptr);

// The "boneType" extras of the joints of `skin`, parallel to its joints (nullopt where a joint has none).
// An unknown type string, a "boneType" that is not a string, or one that another joint of the skin also has, is an
// Error at "nodes[N].extras.boneType". Both tiers are read; readMappingExtras reports second-tier types as nullopt (not
// one of the 21).
Result<std::vector<std::optional<HumanBone>>> readHumanBoneExtras(const GltfDocument& document, int skin = 0);
Result<std::vector<std::optional<HumanoidBoneType>>> readMappingExtras(const GltfDocument& document, int skin = 0);

struct ExtrasApplyReport {
    int applied = 0;                // joints that took their "boneType"
    std::vector<int> clearedJoints; // joints that lost a mapper-given type claimed by another joint's extras
};
// Gives every joint with a "boneType" (`extras`, parallel to mapping.bones, as read by readHumanBoneExtras)
// that bone, with confidence 1 (setByHand false); a joint the mapper had given a bone some extras claim loses it.
// Joints without extras keep the mapper's choice.
ExtrasApplyReport applyBoneTypeExtras(const std::vector<std::optional<HumanBone>>& extras, BoneMapping& mapping);

} // namespace rigscope
