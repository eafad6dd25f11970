#include "ui/document/document_reloader.h"

#include "core/common/printable_text.h"
#include "ui/animation/animation_controller.h"
#include "ui/commands/reapply_hand_edits.h"
#include "ui/document/character_document.h"

#include <QFileInfo>
#include <QtConcurrent/QtConcurrentRun>

#include <memory>

namespace rigscope::ui {

DocumentReloader::DocumentReloader(CharacterDocument& document, AnimationController& animation, QObject* parent)
    : QObject(parent), m_document(document), m_animation(animation)
{
    m_debounce.setSingleShot(true);
    m_debounce.setInterval(kDebounceMs);
    connect(&m_debounce, &QTimer::timeout, this, &DocumentReloader::settled);
    connect(&m_watcher, &QFileSystemWatcher::fileChanged, this, &DocumentReloader::fileChanged);
    connect(&m_document, &CharacterDocument::characterChanged, this, &DocumentReloader::watchDocumentFile);
    watchDocumentFile();
}

void DocumentReloader::watchDocumentFile()
{
    m_debounce.stop();
    if (!m_watcher.files().isEmpty())
        m_watcher.removePaths(m_watcher.files());
    const QString path = m_document.filePath();
    // Characters built in memory (tests, generated rigs) have a name but no file.
    if (m_document.hasCharacter() && !path.isEmpty() && QFileInfo::exists(path))
        m_watcher.addPath(path);
}

void DocumentReloader::fileChanged(const QString&)
{
    m_missingChecks = 0;
    m_debounce.start(); // restarts: the file must be quiet for a whole period
}

void DocumentReloader::settled()
{
    const QString path = m_document.filePath();
    if (!QFileInfo::exists(path)) {
        // Between the old file's removal and the new one's rename, or deleted: look again a few times.
        if (++m_missingChecks <= kMissingRetries)
            m_debounce.start();
        return;
    }
    if (!m_watcher.files().contains(path))
        m_watcher.addPath(path); // replaced by a rename: the watcher lost the old file
    Q_EMIT fileChangedOnDisk(path);
}

void DocumentReloader::prepare()
{
    Pending pending;
    pending.path = m_document.filePath();
    // Unsaved edits that are not marked as by hand (a profile's entries) differ from the mapper's answer,
    // which a worker computes while the file loads (the loader's own work takes longer).
    pending.previous = m_document.opened();
    pending.previousMapping = m_document.mapping();
    if (pending.previous)
        pending.automatic = QtConcurrent::run([previous = pending.previous, mapping = pending.previousMapping] {
            return previous->resolveMapping(MappingRequest::of(mapping));
        });
    pending.request = MappingRequest::of(m_document.mapping());
    pending.saved = !m_document.isDirty();
    pending.selectedJoint = m_document.jointName(m_document.selectedJoint()).toStdString();
    if (const Clip* clip = m_animation.currentClip()) {
        pending.clip = clip->name;
        pending.time = m_animation.time();
    }
    m_pending = std::move(pending);
}

bool DocumentReloader::isPending(const QString& path) const
{
    return m_pending && m_pending->path == path;
}

bool DocumentReloader::abandon()
{
    const bool was = m_pending.has_value();
    m_pending.reset();
    return was;
}

ReloadReport DocumentReloader::finish()
{
    ReloadReport report;
    if (!m_pending)
        return report;
    Pending pending = std::move(*m_pending);
    m_pending.reset();
    // The loader mapped the new file with pending.request (MainWindow passes pendingRequest()).
    std::vector<HandEdit> edits;
    if (pending.previous) {
        const BoneMapping automatic = pending.automatic.result(); // done long before the file was loaded
        edits = collectHandEdits(pending.previous->character, pending.previousMapping, &automatic);
    }
    if (!edits.empty()) {
        auto command = std::make_unique<ReapplyHandEdits>(m_document, edits);
        for (const std::string& name : command->transfer().kept)
            report.kept << printableText(QString::fromStdString(name));
        for (const std::string& name : command->transfer().dropped)
            report.dropped << printableText(QString::fromStdString(name));
        if (!command->transfer().kept.empty()) {
            m_document.undoStack()->push(command.release());
            if (pending.saved)
                m_document.markSaved(); // they were saved before: the reload changed nothing to save
        }
    }
    for (int joint = 0; joint < m_document.jointCount() && !pending.selectedJoint.empty(); ++joint)
        if (m_document.jointName(joint).toStdString() == pending.selectedJoint) {
            m_document.setSelectedJoint(joint);
            break;
        }
    const std::vector<Clip>& clips = m_document.character().clips;
    for (std::size_t c = 0; c < clips.size() && !pending.clip.empty(); ++c)
        if (clips[c].name == pending.clip) {
            m_animation.setClip(int(c));
            m_animation.setTime(pending.time);
            break;
        }
    return report;
}

} // namespace rigscope::ui
