#include "core/profile/mapping_formats.h"

#include "core/io/character_import.h"
#include "core/io/special_file.h"
#include "core/profile/engine_mappings.h"
#include "core/profile/profile_json.h"

#include <algorithm>

#include <QFile>
#include <QFileInfo>

#include "core/output/atomic_write.h"
#include "core/profile/mapping_extras.h"

namespace rigscope {

namespace {

Result<void> writeText(const QByteArray& bytes, const std::string& path)
{
    return writeFileAtomically(path, std::string_view(bytes.constData(), std::size_t(bytes.size())));
}

// The boneType extras of the first skin's joints, keyed by the joints' names as profileFromVrm keys the humanoid.
Result<ImportedMapping> fromBoneTypeExtras(const GltfDocument& document, const Character& character,
                                           const std::string& path)
{
    const char* none = "a glTF file without a VRM humanoid (VRMC_vrm or VRM) or boneType extras: no mapping to read";
    if (character.skins.empty())
        return Error{path, "skins", none};
    Result<std::vector<std::optional<HumanBone>>> extras = readHumanBoneExtras(document, 0);
    if (!extras)
        return extras.error();
    ImportedMapping out;
    out.format = MappingFormat::GltfExtras;
    out.profile.version = 1;
    const std::size_t slash = path.find_last_of("/\\");
    out.profile.rig.file = slash == std::string::npos ? path : path.substr(slash + 1);
    const std::vector<std::string> names = jointNames(character, 0);
    out.profile.rig.jointCount = int(names.size());
    out.profile.rig.jointNamesHash = jointNamesHash(names);
    for (std::size_t j = 0; j < extras->size() && j < names.size(); ++j) {
        const std::optional<HumanBone>& bone = (*extras)[j];
        const bool taken = std::any_of(out.profile.bones.begin(), out.profile.bones.end(),
                                       [&](const ProfileBone& b) { return b.name == names[j]; });
        if (!bone || names[j].empty() || taken)
            continue;
        ProfileBone entry;
        entry.name = names[j];
        entry.type = seedType(*bone);
        if (!entry.type) {
            entry.secondTier = *bone;
            out.profile.version = 2;
        }
        out.profile.bones.push_back(std::move(entry));
    }
    if (out.profile.bones.empty())
        return Error{path, "nodes", none};
    return out;
}

Result<ImportedMapping> fromGltf(const std::string& path)
{
    Result<GltfDocument> document = readGltfDocument(path);
    if (!document)
        return document.error();
    Result<Character> character = importCharacter(*document);
    if (!character) {
        Error error = character.error();
        if (error.file.empty())
            error.file = path;
        return error;
    }
    Result<std::optional<VrmHumanoid>> humanoid = readVrmHumanoid(*document);
    if (!humanoid)
        return humanoid.error();
    if (!*humanoid) {
        Result<ImportedMapping> extras = fromBoneTypeExtras(*document, *character, path);
        if (extras)
            extras->protection = document->protection; // the file's buffers and images stay protected too
        return extras;
    }
    ImportedMapping out;
    out.format = (*humanoid)->version == VrmVersion::V1 ? MappingFormat::Vrm1 : MappingFormat::Vrm0;
    out.profile = profileFromVrm(**humanoid, *character, path);
    out.protection = document->protection;
    return out;
}

Result<ImportedMapping> readMappingFile(const std::string& path);

} // namespace

const char* toString(MappingFormat format)
{
    switch (format) {
    case MappingFormat::Profile: return "RigScope profile";
    case MappingFormat::Vrm1: return "VRM 1.0";
    case MappingFormat::Vrm0: return "VRM 0.x";
    case MappingFormat::UnityHumanTemplate: return "Unity HumanTemplate";
    case MappingFormat::GodotBoneMap: return "Godot BoneMap";
    case MappingFormat::GltfExtras: return "glTF boneType extras";
    }
    return "?";
}

Result<std::vector<std::string>> exportMapping(MappingFormat format, const GltfDocument& document,
                                               const Character& character, const BoneMapping& mapping,
                                               const std::string& path, const MappingExportOptions& options)
{
    std::vector<std::string> findings;
    switch (format) {
    case MappingFormat::Vrm1:
    case MappingFormat::Vrm0:
        return writeVrm(document, character, mapping, format == MappingFormat::Vrm1 ? VrmVersion::V1 : VrmVersion::V0,
                        options.vrm, path, options.writeDespiteLicence);
    case MappingFormat::Profile: {
        std::vector<int> skipped;
        const MappingProfile profile = makeMappingProfile(
            character, mapping, QFileInfo(QString::fromStdString(document.path)).fileName().toStdString(), &skipped);
        if (!skipped.empty())
            findings.push_back(skippedJointsFinding(character, mapping.skin, skipped));
        if (Result<void> written = exportMappingProfile(profile, path); !written)
            return written.error();
        return findings;
    }
    case MappingFormat::UnityHumanTemplate: {
        const std::string name = options.assetName.empty()
                                     ? QFileInfo(QString::fromStdString(document.path)).completeBaseName().toStdString()
                                     : options.assetName;
        EngineMappingText text = serializeUnityHumanTemplate(character, mapping, name);
        if (Result<void> written = writeText(text.text, path); !written)
            return written.error();
        return std::move(text.findings);
    }
    case MappingFormat::GodotBoneMap: {
        EngineMappingText text = serializeGodotBoneMap(character, mapping);
        if (Result<void> written = writeText(text.text, path); !written)
            return written.error();
        findings = std::move(text.findings);
        findings.push_back("Godot BoneMap: joint names written as Godot names imported nodes ('.', ':', '@', '/', "
                           "'\"', '%' become '_')");
        return findings;
    }
    case MappingFormat::GltfExtras:
        if (Result<void> written = writeMappingExtras(document, mapping, path, options.writeDespiteLicence, &findings);
            !written)
            return written.error();
        return findings;
    }
    return findings;
}

Result<ImportedMapping> importMappingFile(const std::string& path)
{
    // Checked before opening: opening a FIFO would wait for a writer.
    if (std::string special = io::specialFileReason(path); !special.empty())
        return Error{path, {}, std::move(special)};
    Result<ImportedMapping> imported = readMappingFile(path);
    if (imported && !imported->protection)
        imported->protection = protectInputFile(path, InputFileRole::Mapping);
    return imported;
}

namespace {

Result<ImportedMapping> readMappingFile(const std::string& path)
{
    QFile input(QString::fromStdString(path));
    if (!input.open(QIODevice::ReadOnly))
        return Error{path, {}, "cannot read: " + input.errorString().toLower().toStdString()};
    const QByteArray head = input.peek(4096);
    if (head.startsWith("glTF"))
        return fromGltf(path);
    const QByteArray start = head.trimmed();
    if (start.startsWith("[gd_resource")) {
        if (input.size() > kMaxMappingProfileBytes)
            return Error{path, {}, "too large for a mapping (" + std::to_string(input.size()) + " bytes)"};
        Result<MappingProfile> profile = parseGodotBoneMap(input.readAll(), path);
        if (!profile)
            return profile.error();
        return ImportedMapping{std::move(*profile), MappingFormat::GodotBoneMap, {}};
    }
    if (start.startsWith("%YAML") || start.startsWith("HumanTemplate:") || head.contains("\nHumanTemplate:")) {
        if (input.size() > kMaxMappingProfileBytes)
            return Error{path, {}, "too large for a mapping (" + std::to_string(input.size()) + " bytes)"};
        Result<MappingProfile> profile = parseUnityHumanTemplate(input.readAll(), path);
        if (!profile)
            return profile.error();
        return ImportedMapping{std::move(*profile), MappingFormat::UnityHumanTemplate, {}};
    }
    if (start.startsWith('{')) {
        // Our profile names its format first; a glTF JSON file has an "asset" object and no "format".
        if (head.contains("\"asset\"") && !head.contains("\"rigscope-mapping-profile\""))
            return fromGltf(path);
        Result<MappingProfile> profile = importMappingProfile(path);
        if (!profile)
            return profile.error();
        return ImportedMapping{std::move(*profile), MappingFormat::Profile, {}};
    }
    return Error{path,
                 {},
                 "not a mapping file: expected a RigScope profile, a VRM/glTF file, a Unity HumanTemplate or a "
                 "Godot BoneMap"};
}

} // namespace

} // namespace rigscope
