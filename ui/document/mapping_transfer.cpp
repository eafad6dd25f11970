#include "ui/document/mapping_transfer.h"

#include "core/common/printable_text.h"
#include "ui/commands/apply_mapping_profile.h"
#include "ui/document/character_document.h"
#include "ui/document/profile_preview.h"
#include "ui/document/user_interaction.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QStringList>
#include <QUndoStack>

#include <array>
#include <memory>

namespace rigscope::ui {

namespace {

constexpr std::array<MappingFormat, kMappingFormatCount> kFormats = {
    MappingFormat::Profile,      MappingFormat::Vrm1,      MappingFormat::Vrm0, MappingFormat::UnityHumanTemplate,
    MappingFormat::GodotBoneMap, MappingFormat::GltfExtras};

QString tr(const char* text)
{
    return QCoreApplication::translate("rigscope::ui::MappingTransfer", text);
}

QString oneLine(const Error& error)
{
    return printableText(QString::fromStdString(error.toString()));
}

bool writesModelCopy(MappingFormat format)
{
    return format == MappingFormat::Vrm1 || format == MappingFormat::Vrm0 || format == MappingFormat::GltfExtras;
}

} // namespace

MappingTransfer::MappingTransfer(CharacterDocument& document, UserInteraction& interaction)
    : m_document(document), m_interaction(interaction)
{
}

QString MappingTransfer::filterOf(MappingFormat format)
{
    switch (format) {
    case MappingFormat::Profile: return tr("RigScope profile (*.json)");
    case MappingFormat::Vrm1: return tr("VRM 1.0 copy of the model (*.vrm)");
    case MappingFormat::Vrm0: return tr("VRM 0.x copy of the model (*.vrm)");
    case MappingFormat::UnityHumanTemplate: return tr("Unity HumanTemplate (*.ht)");
    case MappingFormat::GodotBoneMap: return tr("Godot BoneMap (*.tres)");
    case MappingFormat::GltfExtras: return tr("glTF copy with boneType extras (*.glb *.gltf)");
    }
    return {};
}

QString MappingTransfer::exportFilter()
{
    QStringList filters;
    for (MappingFormat format : kFormats)
        filters << filterOf(format);
    return filters.join(QStringLiteral(";;"));
}

std::optional<MappingFormat> MappingTransfer::formatOf(const QString& selectedFilter, const QString& path)
{
    for (MappingFormat format : kFormats) {
        if (!selectedFilter.isEmpty() && selectedFilter == filterOf(format))
            return format;
    }
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("json"))
        return MappingFormat::Profile;
    if (suffix == QLatin1String("vrm"))
        return MappingFormat::Vrm1;
    if (suffix == QLatin1String("ht"))
        return MappingFormat::UnityHumanTemplate;
    if (suffix == QLatin1String("tres"))
        return MappingFormat::GodotBoneMap;
    if (suffix == QLatin1String("glb") || suffix == QLatin1String("gltf"))
        return MappingFormat::GltfExtras;
    return std::nullopt;
}

QString MappingTransfer::suffixOf(MappingFormat format, const QString& modelSuffix)
{
    switch (format) {
    case MappingFormat::Profile: return QStringLiteral(".mapping.json");
    case MappingFormat::Vrm1:
    case MappingFormat::Vrm0: return QStringLiteral(".vrm");
    case MappingFormat::UnityHumanTemplate: return QStringLiteral(".ht");
    case MappingFormat::GodotBoneMap: return QStringLiteral(".tres");
    case MappingFormat::GltfExtras:
        return QStringLiteral(".mapped.") + (modelSuffix.isEmpty() ? QStringLiteral("glb") : modelSuffix.toLower());
    }
    return {};
}

TransferOutcome MappingTransfer::exportAs()
{
    if (m_document.jointCount() == 0)
        return {};
    const QFileInfo source(m_document.filePath());
    const QString suggestion =
        source.dir().filePath(source.completeBaseName() + suffixOf(MappingFormat::Profile, source.suffix()));
    QString selected = filterOf(MappingFormat::Profile);
    const QString path =
        m_interaction.askSaveFileNameAndType(tr("Export mapping as"), suggestion, exportFilter(), &selected);
    if (path.isEmpty())
        return {};
    const std::optional<MappingFormat> format = formatOf(selected, path);
    if (!format) {
        m_interaction.showError(tr("Could not export the mapping"),
                                tr("%1: unknown file type; choose one of the listed types").arg(printableText(path)));
        return {};
    }
    return write(*format, path);
}

TransferOutcome MappingTransfer::exportAs(MappingFormat format)
{
    if (m_document.jointCount() == 0)
        return {};
    const QFileInfo source(m_document.filePath());
    const QString suggestion = source.dir().filePath(source.completeBaseName() + suffixOf(format, source.suffix()));
    QString selected = filterOf(format);
    const QString path =
        m_interaction.askSaveFileNameAndType(tr("Export mapping as"), suggestion, filterOf(format), &selected);
    if (path.isEmpty())
        return {};
    return write(format, path);
}

TransferOutcome MappingTransfer::write(MappingFormat format, const QString& path)
{
    const QString title = tr("Could not export the mapping");
    const OpenedCharacterPtr& opened = m_document.opened();
    if (writesModelCopy(format)) {
        // A copy of the model: everything the mapping does not change is written back as the file had it.
        if (!opened || !opened->hasFile()) {
            m_interaction.showError(
                title, tr("%1: this character was not opened from a glTF file; %2 needs its file")
                           .arg(printableText(m_document.filePath()), QString::fromLatin1(toString(format))));
            return {};
        }
        // The open file, its buffers and images are refused by the writer itself (core/output/input_protection.h).
        // Asked before the meta: a VRM whose licence forbids modification is refused whatever the meta says.
        if (const Result<std::optional<std::string>> licence = checkVrmModificationLicence(opened->file, false);
            !licence.ok()) {
            m_interaction.showError(title, oneLine(licence.error()));
            return {};
        }
    }
    MappingExportOptions options;
    if (format == MappingFormat::Vrm1 || format == MappingFormat::Vrm0) {
        const std::optional<VrmMeta> meta = m_interaction.askVrmMeta(VrmMeta{});
        if (!meta)
            return {};
        options.vrm = *meta;
    }
    // Profiles and engine formats only need the model's name when the character came from memory.
    GltfDocument nameOnly;
    nameOnly.path = m_document.filePath().toStdString();
    const GltfDocument& document = opened && opened->hasFile() ? opened->file : nameOnly;
    const Result<std::vector<std::string>> written =
        exportMapping(format, document, m_document.character(), m_document.mapping(), path.toStdString(), options);
    if (!written.ok()) {
        m_interaction.showError(title, oneLine(written.error()));
        return {};
    }
    m_document.markSaved();
    TransferOutcome outcome{true,
                            tr("Mapping written as %1 to %2")
                                .arg(QString::fromLatin1(toString(format)), printableText(QFileInfo(path).fileName()))};
    if (!written->empty())
        outcome.status += tr(" (notes: %1)").arg(printableText(QString::fromStdString(written->front()))) +
                          (written->size() > 1 ? tr(" and %1 more").arg(written->size() - 1) : QString());
    return outcome;
}

TransferOutcome MappingTransfer::importFrom()
{
    if (m_document.jointCount() == 0)
        return {};
    const QString path =
        m_interaction.askOpenFileName(tr("Import mapping from"), QFileInfo(m_document.filePath()).absolutePath(),
                                      tr("Mappings (*.json *.vrm *.glb *.gltf *.ht *.tres);;All files (*)"));
    if (path.isEmpty())
        return {};
    const Result<ImportedMapping> imported = importMappingFile(path.toStdString());
    if (!imported.ok()) {
        m_interaction.showError(tr("Could not import the mapping"), oneLine(imported.error()));
        return {};
    }
    // The command computes the result without applying it: the artist sees it first, and Apply pushes it as one
    // undoable step; Cancel drops it and the mapping stays as it was.
    const QString name = printableText(QFileInfo(path).fileName());
    auto command = std::make_unique<ApplyMappingProfile>(m_document, imported->profile, name);
    const ProfileApplyReport report = command->report();
    if (!m_interaction.confirmProfileApply(describeProfileApply(report, imported->profile, m_document, name)))
        return {false, tr("Mapping %1 not applied").arg(name)};
    m_document.undoStack()->push(command.release());
    return {true,
            tr("%1 (%2): %3 bones applied, %4 unmatched, %5 conflicts (see Findings)")
                .arg(name, QString::fromLatin1(toString(imported->format)), QString::number(report.applied.size()),
                     QString::number(report.unmatched.size()), QString::number(report.conflicts.size()))};
}

} // namespace rigscope::ui
