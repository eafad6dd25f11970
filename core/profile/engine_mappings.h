#pragma once
// Mappings in the text formats game engines read: a Unity HumanTemplate asset (.ht, YAML: m_BoneTemplate maps
// HumanTrait bone names to the model's bone names) and a Godot 4 BoneMap resource (.tres over
// SkeletonProfileHumanoid: bone_map/<profile bone> = &"<skeleton bone>"). Fields, defaults and what is lost:
// core/profile/FORMATS.md. Both carry names only, so they are read as mapping profiles (applied by name).

#include "core/common/result.h"
#include "core/mapping/bone_mapping.h"
#include "core/profile/mapping_profile.h"
#include "core/rig/character.h"

#include <QByteArray>

#include <string>
#include <vector>

namespace rigscope {

// The text of one format and what it could not hold.
struct EngineMappingText {
    QByteArray text;
    std::vector<std::string> findings; // one line per bone (or group of bones) left out, naming joint and reason
};

// The text of each format for `mapping` (bones parallel to character.skins[mapping.skin].joints). `name` is the
// asset's m_Name (Unity). Every name written reads back exactly (parse* below) as the format spells it: YAML
// single- or double-quoted with escapes, Godot strings with escapes. Left out, each with a finding: bones whose
// joint name (as the format spells it) is shared by another joint of the skin, since both formats key bones by
// name; names the format cannot hold (not UTF-8; a NUL in Godot). Joints without a name are left out silently.
EngineMappingText serializeUnityHumanTemplate(const Character& character, const BoneMapping& mapping,
                                              const std::string& name);
EngineMappingText serializeGodotBoneMap(const Character& character, const BoneMapping& mapping);

// Godot's name for a glTF node after import: the characters Godot forbids in node names (. : @ / " %) become '_'.
std::string godotBoneName(const std::string& name);

// Parses either format into a profile (version 1 or 2, rig.file = `file` without folders). Errors name `file`
// and the line ("line 12"): not that kind of file, an unknown bone name, a bone given twice, a malformed line.
Result<MappingProfile> parseUnityHumanTemplate(const QByteArray& text, const std::string& file);
Result<MappingProfile> parseGodotBoneMap(const QByteArray& text, const std::string& file);

} // namespace rigscope
