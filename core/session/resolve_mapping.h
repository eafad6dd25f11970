#pragma once
// The one rule that decides a character's mapping, for the GUI and the CLI alike: the bones the file declares
// (its VRM humanoid, else the "boneType" extras of its joints) come first; the types the file does not declare
// are filled by the chosen mapper; every bone where the mapper reads the rig otherwise is a finding.
//
// The declaration is read once, when the file is opened (readDeclaredMapping), and kept beside the character
// (OpenedCharacter::declaredMapping), so that re-mapping with another algorithm, reverting a bone to its automatic
// value and reloading all resolve against the same declaration without reading the file again.

#include "core/common/result.h"
#include "core/io/gltf_document.h"
#include "core/mapping/bone_mapping.h"
#include "core/rig/character.h"

#include <optional>
#include <string>
#include <vector>

namespace rigscope {

enum class MappingDeclaration : std::uint8_t {
    None,           // the file declares no mapping (or it was ignored)
    VrmHumanoid,    // VRMC_vrm (1.0) or VRM (0.x) humanoid.humanBones
    BoneTypeExtras, // {"boneType": ...} in the joints' node extras (what RigScope writes with --write-extras)
};
// "none", "VRM humanoid", "boneType extras"
const char* toString(MappingDeclaration declaration);

// What a file says about the mapping of one skin's joints.
struct DeclaredMapping {
    MappingDeclaration by = MappingDeclaration::None;
    int skin = 0;
    std::vector<std::optional<HumanBone>> bones; // parallel to skins[skin].joints; empty when `by` is None
    std::vector<std::string> notes;              // what could not be used (a VRM bone on a node that is no joint)

    bool empty() const { return by == MappingDeclaration::None; }
    int declaredCount() const;
};

// Reads the declaration of `document` for skin `skin` of `character` (imported from it): the VRM humanoid when
// the file has one, else the boneType extras. A file with neither, or a character without that skin, gives an
// empty declaration. A malformed VRM humanoid or boneType extra is an Error with its place (see
// readVrmHumanoid, readHumanBoneExtras); the error's file is the document's path.
Result<DeclaredMapping> readDeclaredMapping(const GltfDocument& document, const Character& character, int skin = 0);

struct MappingRequest {
    MappingAlgorithm algorithm = MappingAlgorithm::Smart;
    int skin = 0;
    bool ignoreDeclaration = false; // map from scratch, as if the file declared nothing

    // The request that made `mapping` (to compute its automatic answer again: re-map, Revert to Auto, reload).
    static MappingRequest of(const BoneMapping& mapping)
    {
        return {mapping.algorithm, mapping.skin, mapping.declarationIgnored};
    }
};

// mapBones(character, request.algorithm, request.skin), then every declared bone of `declared` (when it is about
// that skin and not ignored) replaces the mapper's answer for its joint, with confidence 1 and declaredByFile set;
// a joint the mapper had given a bone that the file declares elsewhere loses it. The mapper's findings come first,
// then one line naming the declaration and how many bones it gave, then one finding per joint where the mapper's
// answer differs from the declaration, then the declaration's notes.
BoneMapping resolveMapping(const Character& character, const DeclaredMapping& declared, const MappingRequest& request);

// The combination step alone, on a mapping the caller has already computed (the GUI maps on a worker and combines
// there too). `mapped` must be the mapper's mapping of declared.skin; otherwise it is returned as it is.
BoneMapping withDeclaredBones(const Character& character, const DeclaredMapping& declared, BoneMapping mapped);

} // namespace rigscope
