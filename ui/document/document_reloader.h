#pragma once
// Reloading the open file: File > Reload, and automatically when the file changes on disk (an artist
// re-exports from the DCC tool). Changes are watched with QFileSystemWatcher and debounced (kDebounceMs:
// exporters write in several steps); a file replaced by an atomic rename drops out of the watcher, so it is
// added again once it exists. The reload itself goes through the window's DocumentLoader like any open.
//
// What survives a reload: prepare() remembers the hand edits (by joint name), the mapping algorithm,
// whether they were saved, the selected joint and the clip and time; finish() re-applies them to the
// freshly opened document (the edits as one undoable step, ReapplyHandEdits, still unsaved when they were)
// and says which edits were kept and which dropped (their joint is no longer in the file). A reload that
// fails leaves the document untouched (the loader never replaces it then): abandon() forgets the state.

#include "core/mapping/hand_edit_transfer.h"
#include "core/session/opened_character.h"

#include <QFuture>

#include <QFileSystemWatcher>
#include <QObject>
#include <QStringList>
#include <QTimer>

namespace rigscope::ui {

class AnimationController;
class CharacterDocument;

struct ReloadReport {
    QStringList kept;    // joint names whose hand edit was re-applied
    QStringList dropped; // joint names no longer in the file: their edits are gone
};

class DocumentReloader final : public QObject {
    Q_OBJECT
public:
    static constexpr int kDebounceMs = 300;
    static constexpr int kMissingRetries = 10; // debounce periods to wait for a file being replaced

    // `document` and `animation` must outlive the reloader. Watches the document's file from now on.
    DocumentReloader(CharacterDocument& document, AnimationController& animation, QObject* parent = nullptr);

    QStringList watchedFiles() const { return m_watcher.files(); }

    // Remembers what must survive reloading the document's file. The mapper's answer for the current file,
    // needed to tell unsaved edits apart, is computed on a worker meanwhile.
    void prepare();
    // How the reloaded file must be mapped (the algorithm, and whether the file's own mapping is ignored): pass it
    // to the loader.
    MappingRequest pendingRequest() const { return m_pending ? m_pending->request : MappingRequest{}; }
    // True while a prepared reload of `path` waits for its result.
    bool isPending(const QString& path) const;
    // The reloaded file was adopted by the document: re-applies the remembered state.
    ReloadReport finish();
    // The reload failed or was cancelled. True when one was pending.
    bool abandon();

Q_SIGNALS:
    // The watched file changed and has been quiet for kDebounceMs.
    void fileChangedOnDisk(const QString& path);

private:
    void watchDocumentFile();
    void fileChanged(const QString& path);
    void settled();

    CharacterDocument& m_document;
    AnimationController& m_animation;
    QFileSystemWatcher m_watcher;
    QTimer m_debounce;
    int m_missingChecks = 0;

    struct Pending {
        QString path;
        OpenedCharacterPtr previous;    // the character being replaced, kept alive for the worker
        BoneMapping previousMapping;    // its mapping with the edits
        QFuture<BoneMapping> automatic; // the mapper's answer for it (worker)
        MappingRequest request;
        bool saved = true;
        std::string selectedJoint;
        std::string clip; // empty: the rest pose
        float time = 0.0f;
    };
    std::optional<Pending> m_pending;
};

} // namespace rigscope::ui
