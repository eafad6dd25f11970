// rigscope-cli map: maps the first skin's joints onto the humanoid taxonomy, optionally applies a mapping
// profile, exports one, or writes the mapping into a copy of the model as node extras.

#include "app/cli/cli_command.h"
#include "app/cli/cli_output.h"

#include "core/io/character_import.h"
#include "core/io/gltf_document.h"
#include "core/mapping/bone_mapping.h"
#include "core/mapping/mapping_checks.h"
#include "core/output/input_protection.h"
#include "core/profile/mapping_extras.h"
#include "core/profile/mapping_formats.h"
#include "core/profile/mapping_profile.h"
#include "core/profile/profile_apply.h"
#include "core/profile/profile_json.h"
#include "core/session/resolve_mapping.h"

#include <QFileInfo>

#include <algorithm>
#include <cmath>
#include <optional>

namespace rigscope::cli {

namespace {

QString qs(std::string_view text)
{
    return QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size()));
}

double roundedConfidence(float confidence)
{
    // Three decimals: enough to rank bones, and stable across compilers in the printed JSON.
    return std::round(double(confidence) * 1000.0) / 1000.0;
}

Error namingFile(Error error, const std::string& path)
{
    if (error.file.empty())
        error.file = path;
    return error;
}

struct MapRun {
    Character character;
    BoneMapping mapping;
    bool seedOnly = false; // --types seed: second-tier bones are shown (and exported) as untyped
    std::optional<ProfileApplyReport> profileReport;
    std::vector<std::string> findings; // the mapper's, then the profile's, then the export's
};

QJsonObject toJson(const MapRun& run, const QString& file, const QString& profilePath)
{
    QJsonArray bones;
    const std::vector<int> noJoints;
    const std::vector<int>& joints =
        run.character.skins.empty() ? noJoints : run.character.skins[std::size_t(run.mapping.skin)].joints;
    for (std::size_t i = 0; i < run.mapping.bones.size(); ++i) {
        const BoneAssignment& bone = run.mapping.bones[i];
        const int node = joints[i];
        const std::optional<HumanBone> human = bone.human();
        QJsonObject entry;
        entry.insert(QStringLiteral("index"), int(i));
        entry.insert(QStringLiteral("node"), node);
        entry.insert(QStringLiteral("name"), qs(run.character.nodes[std::size_t(node)].name));
        entry.insert(QStringLiteral("type"), human ? QJsonValue(qs(toString(*human))) : QJsonValue());
        entry.insert(QStringLiteral("tier"), human ? QJsonValue(tierOf(*human)) : QJsonValue());
        entry.insert(QStringLiteral("confidence"), roundedConfidence(human ? bone.confidence : 0.0f));
        entry.insert(QStringLiteral("setByHand"), bone.setByHand);
        entry.insert(QStringLiteral("source"), !human                ? QJsonValue()
                                               : bone.setByHand      ? QJsonValue(QStringLiteral("hand"))
                                               : bone.declaredByFile ? QJsonValue(QStringLiteral("file"))
                                                                     : QJsonValue(QStringLiteral("mapper")));
        bones.append(entry);
    }
    QJsonArray missing;
    for (HumanoidBoneType type : run.mapping.missingTypes())
        missing.append(qs(toString(type)));
    QJsonArray findings;
    for (const std::string& finding : run.findings)
        findings.append(qs(finding));

    QJsonObject root;
    root.insert(QStringLiteral("file"), file);
    root.insert(QStringLiteral("algorithm"), QLatin1String(toString(run.mapping.algorithm)));
    root.insert(QStringLiteral("skin"), run.character.skins.empty() ? QJsonValue() : QJsonValue(run.mapping.skin));
    root.insert(QStringLiteral("bones"), bones);
    root.insert(QStringLiteral("missing"), missing);
    if (!run.seedOnly) {
        QJsonArray missingSecondTier;
        for (HumanBone bone : run.mapping.missingSecondTier())
            missingSecondTier.append(qs(toString(bone)));
        root.insert(QStringLiteral("missingSecondTier"), missingSecondTier);
    }
    root.insert(QStringLiteral("findings"), findings);
    if (run.profileReport) {
        const ProfileApplyReport& report = *run.profileReport;
        QJsonArray unmatched, conflicts;
        for (const std::string& name : report.unmatched)
            unmatched.append(qs(name));
        for (const std::string& conflict : report.conflicts)
            conflicts.append(qs(conflict));
        QJsonObject profile;
        profile.insert(QStringLiteral("file"), profilePath);
        profile.insert(QStringLiteral("applied"), int(report.applied.size()));
        profile.insert(QStringLiteral("unmatched"), unmatched);
        profile.insert(QStringLiteral("conflicts"), conflicts);
        profile.insert(QStringLiteral("sameRig"), report.sameRig);
        root.insert(QStringLiteral("profile"), profile);
    }
    return root;
}

QString toTable(const MapRun& run, const QString& file)
{
    QString out;
    const std::vector<int> noJoints;
    const std::vector<int>& joints =
        run.character.skins.empty() ? noJoints : run.character.skins[std::size_t(run.mapping.skin)].joints;
    if (run.character.skins.empty()) {
        out += printable(file) + QStringLiteral(": no skin, nothing to map\n");
    } else {
        out += QStringLiteral("%1: skin %2, %3 joints, algorithm %4\n")
                   .arg(printable(file), QString::number(run.mapping.skin), QString::number(joints.size()),
                        QLatin1String(toString(run.mapping.algorithm)));
    }
    std::vector<QString> names;
    int nameWidth = 4;
    for (int node : joints) {
        names.push_back(printable(run.character.nodes[std::size_t(node)].name));
        nameWidth = std::max(nameWidth, int(names.back().size()));
    }
    if (!joints.empty())
        out += QStringLiteral("%1  %2  %3  %4\n")
                   .arg(QStringLiteral("#"), 4)
                   .arg(QStringLiteral("bone"), -nameWidth)
                   .arg(QStringLiteral("type"), -24)
                   .arg(QStringLiteral("confidence"));
    for (std::size_t i = 0; i < run.mapping.bones.size(); ++i) {
        const BoneAssignment& bone = run.mapping.bones[i];
        const std::optional<HumanBone> human = bone.human();
        const QString type = human ? qs(toString(*human)) : QStringLiteral("-");
        const QString confidence = human ? QString::number(roundedConfidence(bone.confidence), 'f', 3) +
                                               (bone.setByHand        ? QStringLiteral(" (by hand)")
                                                : bone.declaredByFile ? QStringLiteral(" (file)")
                                                                      : QString())
                                         : QString();
        QString line = QStringLiteral("%1  ").arg(int(i), 4) + names[i].leftJustified(nameWidth) +
                       QStringLiteral("  %1  %2").arg(type.leftJustified(24), confidence);
        while (line.endsWith(QLatin1Char(' '))) // unassigned rows end in padding
            line.chop(1);
        out += line + QLatin1Char('\n');
    }
    QStringList missing;
    for (HumanoidBoneType type : run.mapping.missingTypes())
        missing << qs(toString(type));
    out += QStringLiteral("missing: %1\n")
               .arg(missing.isEmpty() ? QStringLiteral("none") : missing.join(QStringLiteral(", ")));
    for (const std::string& finding : run.findings)
        out += QStringLiteral("finding: ") + printable(finding) + QLatin1Char('\n');
    return out;
}

} // namespace

int runMap(const QStringList& arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Map the bones of FILE's first skin onto the humanoid bone types: the 21 of the first tier and "
                       "the 34 of the second (fingers, eyes, jaw, upper chest).\n"
                       "Exit codes: 0 success, 1 an output could not be written, 2 bad usage, 3 unreadable or "
                       "invalid model or profile."));
    parser.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("The glTF 2.0 model (.gltf or .glb)."));
    const QCommandLineOption algorithmOption(QStringLiteral("algorithm"),
                                             QStringLiteral("Mapper: smart (default) or meep (the seed engine's)."),
                                             QStringLiteral("name"), QStringLiteral("smart"));
    const QCommandLineOption profileOption(
        QStringLiteral("profile"),
        QStringLiteral("Apply this mapping after mapping: a RigScope profile, a Unity .ht, a "
                       "Godot BoneMap .tres, or a glTF/VRM file's VRM humanoid "
                       "(told apart by content), matched by joint name."),
        QStringLiteral("IN"));
    const QCommandLineOption exportOption(QStringLiteral("export-profile"),
                                          QStringLiteral("Write the resulting mapping as a profile."),
                                          QStringLiteral("OUT.json"));
    const QCommandLineOption extrasOption(
        QStringLiteral("write-extras"),
        QStringLiteral("Write a copy of FILE with node extras {\"boneType\": ...} on the mapped joints."),
        QStringLiteral("OUT.glb"));
    const QCommandLineOption jsonOption(QStringLiteral("json"), QStringLiteral("Print JSON instead of a table."));
    const QCommandLineOption typesOption(
        QStringLiteral("types"),
        QStringLiteral("Which bones to map: all (default: the 21 and the second tier, fingers, eyes, jaw, upper "
                       "chest) or seed (the 21 only)."),
        QStringLiteral("all|seed"), QStringLiteral("all"));
    const QCommandLineOption ignoreExtrasOption(
        QStringLiteral("ignore-extras"),
        QStringLiteral(
            "Map from scratch even when FILE carries its own mapping (\"boneType\" extras or a VRM humanoid; by "
            "default that is used)."));
    const QCommandLineOption vrmOption(
        QStringLiteral("write-vrm"),
        QStringLiteral("Write a copy of FILE with the VRM humanoid extension (a .vrm is a binary glTF)."),
        QStringLiteral("OUT.vrm"));
    const QCommandLineOption vrmVersionOption(QStringLiteral("vrm-version"),
                                              QStringLiteral("VRM version for --write-vrm: 1 (default, VRMC_vrm) or 0 "
                                                             "(the VRM 0.x extension)."),
                                              QStringLiteral("1|0"), QStringLiteral("1"));
    const QCommandLineOption vrmNameOption(
        QStringLiteral("vrm-name"), QStringLiteral("VRM meta name (default: FILE's VRM meta, else FILE's name)."),
        QStringLiteral("N"));
    const QCommandLineOption vrmAuthorOption(
        QStringLiteral("vrm-author"), QStringLiteral("VRM meta author (default: FILE's VRM meta, else unknown)."),
        QStringLiteral("A"));
    const QCommandLineOption vrmLicenseOption(
        QStringLiteral("vrm-license-url"),
        QStringLiteral("VRM meta licence URL (default: FILE's VRM meta, else https://vrm.dev/licenses/1.0/)."),
        QStringLiteral("U"));
    const QCommandLineOption unityOption(QStringLiteral("export-unity"),
                                         QStringLiteral("Write the mapping as a Unity HumanTemplate asset."),
                                         QStringLiteral("OUT.ht"));
    const QCommandLineOption godotOption(QStringLiteral("export-godot"),
                                         QStringLiteral("Write the mapping as a Godot 4 BoneMap resource."),
                                         QStringLiteral("OUT.tres"));
    const QCommandLineOption forceOption(
        QStringLiteral("force"),
        QStringLiteral("Write --write-vrm and --write-extras copies of a VRM whose licence forbids modification."));
    parser.addOptions({algorithmOption, profileOption, exportOption, extrasOption, jsonOption, typesOption,
                       ignoreExtrasOption, vrmOption, vrmVersionOption, vrmNameOption, vrmAuthorOption,
                       vrmLicenseOption, unityOption, godotOption, forceOption});
    if (const int code = parseArguments(parser, QStringLiteral("map"), arguments); code >= 0)
        return code;

    const QStringList positional = parser.positionalArguments();
    if (positional.size() != 1) {
        printError(QStringLiteral("map: expected exactly one FILE, got %1 (see 'rigscope-cli map --help')")
                       .arg(positional.size()));
        return ExitUsage;
    }
    const QString file = positional.front();
    const QString algorithmName = parser.value(algorithmOption);
    const std::optional<MappingAlgorithm> algorithm = parseMappingAlgorithm(algorithmName.toStdString());
    if (!algorithm) {
        printError(QStringLiteral("map: unknown algorithm '%1' (expected smart or meep)").arg(algorithmName));
        return ExitUsage;
    }
    const QString types = parser.value(typesOption);
    if (types != QLatin1String("all") && types != QLatin1String("seed")) {
        printError(QStringLiteral("map: unknown --types '%1' (expected all or seed)").arg(types));
        return ExitUsage;
    }
    const QString vrmVersion = parser.value(vrmVersionOption);
    if (vrmVersion != QLatin1String("1") && vrmVersion != QLatin1String("0")) {
        printError(QStringLiteral("map: unknown --vrm-version '%1' (expected 1 or 0)").arg(vrmVersion));
        return ExitUsage;
    }
    const QString profilePath = parser.value(profileOption);
    const QString exportPath = parser.value(exportOption);
    const QString extrasPath = parser.value(extrasOption);
    for (const QCommandLineOption* option :
         {&profileOption, &exportOption, &extrasOption, &vrmOption, &unityOption, &godotOption}) {
        const QString name = option->names().front();
        if (parser.isSet(*option) && parser.value(*option).isEmpty()) {
            printError(QStringLiteral("map: --%1 needs a file name").arg(name));
            return ExitUsage;
        }
    }
    const QStringList outputs = {exportPath, extrasPath, parser.value(vrmOption), parser.value(unityOption),
                                 parser.value(godotOption)};
    for (qsizetype a = 0; a < outputs.size(); ++a) {
        for (qsizetype b = a + 1; b < outputs.size(); ++b) {
            if (!outputs[a].isEmpty() && !outputs[b].isEmpty() &&
                sameDestination(outputs[a].toStdString(), outputs[b].toStdString())) {
                printError(QStringLiteral("map: two outputs name the same file '%1'").arg(outputs[a]));
                return ExitUsage;
            }
        }
    }

    const std::string path = file.toStdString();
    Result<GltfDocument> document = readGltfDocument(path);
    if (!document) {
        printError(namingFile(document.error(), path));
        return ExitInvalidInput;
    }
    Result<Character> character = importCharacter(*document);
    if (!character) {
        printError(namingFile(character.error(), path));
        return ExitInvalidInput;
    }
    std::optional<MappingProfile> profile;
    ProtectedInputPtr profileFile; // protected from the outputs until the run ends
    if (!profilePath.isEmpty()) {
        Result<ImportedMapping> imported = importMappingFile(profilePath.toStdString());
        if (!imported) {
            printError(namingFile(imported.error(), profilePath.toStdString()));
            return ExitInvalidInput;
        }
        profile = std::move(imported->profile);
        profileFile = imported->protection;
    }
    // Every output is checked against the inputs just read (the model, its buffers and images, the profile)
    // before anything is written: naming an input is bad usage, like in every command.
    for (const QString& output : outputs) {
        if (Result<void> allowed = checkOutputDestination(output.toStdString()); !allowed) {
            printError(allowed.error());
            return ExitUsage;
        }
    }
    // A copy of the model is a modification: a VRM licence that forbids it refuses the run before anything is
    // written.
    const bool force = parser.isSet(forceOption);
    std::optional<std::string> licenceFinding;
    if (!extrasPath.isEmpty() || parser.isSet(vrmOption)) {
        Result<std::optional<std::string>> licence = checkVrmModificationLicence(*document, force);
        if (!licence) {
            Error error = namingFile(licence.error(), path);
            error.message += " (--force writes it anyway)";
            printError(error);
            return ExitInvalidInput;
        }
        licenceFinding = *licence;
    }

    MapRun run;
    run.character = std::move(*character);
    Result<DeclaredMapping> declared = readDeclaredMapping(*document, run.character, 0);
    if (!declared) {
        printError(namingFile(declared.error(), path));
        return ExitInvalidInput;
    }
    MappingRequest request;
    request.algorithm = *algorithm;
    request.ignoreDeclaration = parser.isSet(ignoreExtrasOption);
    run.mapping = resolveMapping(run.character, *declared, request);
    run.findings = run.mapping.findings;
    if (!declared->empty() && !request.ignoreDeclaration)
        run.findings.push_back(std::string("--ignore-extras maps from scratch, without the file's ") +
                               toString(declared->by));
    run.seedOnly = types == QLatin1String("seed");
    if (run.seedOnly) {
        for (BoneAssignment& bone : run.mapping.bones) {
            if (bone.secondTier)
                bone = BoneAssignment{};
        }
    }
    if (profile) {
        run.profileReport = applyMappingProfile(*profile, run.character, run.mapping);
        for (std::string& line : run.profileReport->findings())
            run.findings.push_back(std::move(line));
    }
    if (licenceFinding)
        run.findings.push_back(*licenceFinding);

    // The mapper's "missing types" line was written before the file's own mapping, --types seed or the
    // profile changed the mapping: restated for the mapping as it now is, so it agrees with "missing:".
    run.findings = withCurrentMissingTypes(run.findings, run.mapping);

    // Extras first checked on a copy in memory: a problem with the model's content is invalid input (3),
    // only a failure to write the file is a write failure (1).
    if (!extrasPath.isEmpty()) {
        if (run.character.skins.empty()) {
            printError(QStringLiteral("%1: no skin to write a mapping onto").arg(file));
            return ExitInvalidInput;
        }
        Result<GltfDocument> copy = withMappingExtras(*document, run.mapping, force);
        if (!copy) {
            printError(namingFile(copy.error(), path));
            return ExitInvalidInput;
        }
        if (Result<void> written = writeGltfDocument(*copy, extrasPath.toStdString(), {}, &run.findings); !written) {
            printError(namingFile(written.error(), extrasPath.toStdString()));
            return ExitFailure;
        }
    }
    const MappingExportOptions exportOptions{{parser.value(vrmNameOption).toStdString(),
                                              parser.value(vrmAuthorOption).toStdString(),
                                              parser.value(vrmLicenseOption).toStdString()},
                                             {},
                                             force};
    if (parser.isSet(vrmOption)) {
        const VrmVersion version = vrmVersion == QLatin1String("1") ? VrmVersion::V1 : VrmVersion::V0;
        // Checked in memory first: unmapped required bones are invalid input (3), not a write failure (1).
        if (Result<VrmDocument> checked =
                withVrmHumanoid(*document, run.character, run.mapping, version, exportOptions.vrm, force);
            !checked) {
            printError(namingFile(checked.error(), path));
            return ExitInvalidInput;
        }
        Result<std::vector<std::string>> written =
            exportMapping(version == VrmVersion::V1 ? MappingFormat::Vrm1 : MappingFormat::Vrm0, *document,
                          run.character, run.mapping, parser.value(vrmOption).toStdString(), exportOptions);
        if (!written) {
            printError(namingFile(written.error(), parser.value(vrmOption).toStdString()));
            return ExitFailure;
        }
        for (const std::string& finding : *written)
            if (finding != licenceFinding) // said once above
                run.findings.push_back(finding);
    }
    for (const auto& [option, format] : {std::pair{&unityOption, MappingFormat::UnityHumanTemplate},
                                         std::pair{&godotOption, MappingFormat::GodotBoneMap}}) {
        if (!parser.isSet(*option))
            continue;
        if (run.character.skins.empty()) {
            printError(QStringLiteral("%1: no skin, no mapping to export").arg(file));
            return ExitInvalidInput;
        }
        Result<std::vector<std::string>> written = exportMapping(format, *document, run.character, run.mapping,
                                                                 parser.value(*option).toStdString(), exportOptions);
        if (!written) {
            printError(namingFile(written.error(), parser.value(*option).toStdString()));
            return ExitFailure;
        }
        run.findings.insert(run.findings.end(), written->begin(), written->end());
    }
    if (!exportPath.isEmpty()) {
        std::vector<int> skipped;
        const MappingProfile exported =
            makeMappingProfile(run.character, run.mapping, QFileInfo(file).fileName().toStdString(), &skipped);
        if (!skipped.empty())
            run.findings.push_back(skippedJointsFinding(run.character, run.mapping.skin, skipped));
        if (Result<void> written = exportMappingProfile(exported, exportPath.toStdString()); !written) {
            printError(namingFile(written.error(), exportPath.toStdString()));
            return ExitFailure;
        }
    }

    if (parser.isSet(jsonOption))
        printJson(toJson(run, file, profilePath));
    else
        printOut(toTable(run, file));
    return ExitOk;
}

} // namespace rigscope::cli
