#pragma once
// Every format a mapping travels in, behind two calls (for File > Export Mapping As... / Import Mapping From...
// and rigscope-cli map): our profile JSON, VRM 1.0 / 0.x (a copy of the model with the humanoid extension),
// Unity HumanTemplate (.ht), Godot BoneMap (.tres) and a copy of the model with boneType node extras. Formats
// are documented in core/profile/FORMATS.md.

#include "core/common/result.h"
#include "core/io/gltf_document.h"
#include "core/mapping/bone_mapping.h"
#include "core/output/input_protection.h"
#include "core/profile/mapping_profile.h"
#include "core/profile/vrm_humanoid.h"
#include "core/rig/character.h"

#include <string>
#include <vector>

namespace rigscope {

enum class MappingFormat : std::uint8_t { Profile, Vrm1, Vrm0, UnityHumanTemplate, GodotBoneMap, GltfExtras };
inline constexpr int kMappingFormatCount = 6;
// "RigScope profile", "VRM 1.0", "VRM 0.x", "Unity HumanTemplate", "Godot BoneMap", "glTF boneType extras"
const char* toString(MappingFormat format);

struct MappingExportOptions {
    VrmMeta vrm;           // VRM only; empty fields keep the file's VRM meta, else take the defaults (findings)
    std::string assetName; // Unity's m_Name; empty: the model's file name without extension
    // VRM and extras copies of a VRM whose licence forbids modification are refused unless set
    // (checkVrmModificationLicence, core/profile/vrm_meta.h).
    bool writeDespiteLicence = false;
};

// Writes `mapping` of `character` (read from `document`, the file named by document.path) to `path` in `format`,
// atomically: a failure leaves `path` untouched. Returns findings (defaults used, joints left out, VRM's rest-pose
// expectations). A problem of the mapping or the model (VRM's required bones unmapped, say) is an Error naming the
// model; a failure to write names `path` and says "cannot write".
Result<std::vector<std::string>> exportMapping(MappingFormat format, const GltfDocument& document,
                                               const Character& character, const BoneMapping& mapping,
                                               const std::string& path, const MappingExportOptions& options = {});

struct ImportedMapping {
    MappingProfile profile; // names to bones, applied with applyMappingProfile
    MappingFormat format = MappingFormat::Profile;
    // The file read (and a glTF file's buffers and images), protected from every output while this lives
    // (core/output/input_protection.h).
    ProtectedInputPtr protection;
};

// Reads a mapping from any supported file, told apart by content, not by name: a glTF/VRM file (binary magic
// "glTF", or JSON with "asset") whose VRM humanoid block is the mapping, or, without one, the boneType extras of
// its first skin's joints (format GltfExtras); our profile JSON (a "format" member);
// a Unity HumanTemplate ("HumanTemplate:" in YAML); a Godot BoneMap ("[gd_resource type=\"BoneMap\""). Anything
// else, and every malformed file, is a one-line Error naming the file.
Result<ImportedMapping> importMappingFile(const std::string& path);

} // namespace rigscope
