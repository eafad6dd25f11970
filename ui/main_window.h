#pragma once
// The application window: the viewport in the centre, the bone mapping, animation and keyframe reduction
// panels as docks, menus (File, Edit, View, Help), recent files and window layout in QSettings, and files
// dropped onto the window opened.
//
// Opening runs off the GUI thread (DocumentLoader): the status bar shows its progress with a Cancel
// button, opening another file cancels the first, and the document changes only when a file has opened
// whole.
//
// Saving: the mapping is the only thing the user edits, so Save (Ctrl+S) is File > Export Mapping As… (every
// mapping format, a RigScope profile .json preselected; see ui/document/mapping_transfer.h). The unsaved-edits guard
// (quit, open another file) offers Save / Discard / Cancel whenever the mapping was edited since the file was opened or
// last saved. A file that fails to open is reported in a message box naming the file, and the current character stays
// open.
//
// Every question to the user goes through a UserInteraction, so tests can answer without blocking.

#include "core/mapping/bone_mapping.h"
#include "core/session/resolve_mapping.h"
#include "ui/document/user_interaction.h"

#include <QMainWindow>
#include <QStringList>
#include <QThreadPool>

#include <memory>

class QDockWidget;
class QLabel;
class QMenu;
class QProgressBar;
class QToolButton;

namespace rigscope::ui {

class AnimationController;
class AnimationPanel;
class BoneMappingPanel;
class BoundsPanel;
class CharacterDocument;
class DocumentLoader;
class MappingTransfer;
class DocumentReloader;
class OptimizePanel;
class ViewportWidget;

class MainWindow final : public QMainWindow {
    Q_OBJECT
public:
    // Without `interaction` the window asks through message boxes and file dialogs.
    explicit MainWindow(std::unique_ptr<UserInteraction> interaction = nullptr, QWidget* parent = nullptr);
    ~MainWindow() override;

    CharacterDocument& document() { return *m_document; }
    AnimationController& animation() { return *m_animation; }
    ViewportWidget* viewport() const { return m_viewport; }
    BoneMappingPanel* boneMappingPanel() const { return m_mappingPanel; }
    AnimationPanel* animationPanel() const { return m_animationPanel; }
    BoundsPanel* boundsPanel() const { return m_boundsPanel; }
    OptimizePanel* optimizePanel() const { return m_optimizePanel; }

    static constexpr int kMaxRecentFiles = 10;
    static QString fileFilter();

public Q_SLOTS:
    // Starts opening `path` after the unsaved-edits guard (false when the user kept the current one). The
    // outcome arrives later: fileOpened(), or the error in a message box with the current character kept.
    bool openFile(const QString& path);
    // openFile() and wait (processing events) until it finished: true when `path` is now the open file.
    // For tests and the command line's screenshot mode; the GUI never waits.
    bool openFileAndWait(const QString& path, int timeoutMs = 120000);
    // Cancels the file being opened, if any.
    void cancelOpening();
    // Opens the current file again (File > Reload, and when it changes on disk), keeping the mapping edits
    // whose bones still exist (by joint name) and saying which were dropped; a file that no longer opens is
    // reported and the character stays as it was. False when there is no file to reload.
    bool reload();
    // The unsaved-edits guard: true when the current mapping may be dropped (not edited, saved, or discarded).
    bool confirmDropEdits();
    // Asks for a file name and exports the mapping profile there. True when written.
    bool exportMappingProfile();
    // Import Mapping From… (any format; see importMappingFrom).
    bool importMappingProfile();
    bool writeExtras();
    // File > Export Mapping As…: a file and its type among the six formats (ui/document/mapping_transfer.h).
    bool exportMappingAs();
    // File > Import Mapping From…: any format, previewed, applied as one undo step. True when applied.
    bool importMappingFrom();

Q_SIGNALS:
    void fileOpened(const QString& path);
    void fileOpenFailed(const QString& path);

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void createActions();
    void createDocks();
    void rebuildRecentMenu();
    void addRecentFile(const QString& path);
    void writeRecentFiles(const QStringList& files);
    void updateTitle();
    void showAbout();
    void restoreLayout();
    void saveLayout();
    void showOpened(const QString& path);
    void startOpening(const QString& path, const MappingRequest& request = {});
    void reportReload(const QString& path);

    std::unique_ptr<UserInteraction> m_interaction;
    CharacterDocument* m_document;
    AnimationController* m_animation;
    ViewportWidget* m_viewport;
    BoneMappingPanel* m_mappingPanel = nullptr;
    AnimationPanel* m_animationPanel = nullptr;
    BoundsPanel* m_boundsPanel = nullptr;
    OptimizePanel* m_optimizePanel = nullptr;
    QMenu* m_recentMenu = nullptr;
    QMenu* m_viewMenu = nullptr;
    QLabel* m_statusLabel = nullptr;
    DocumentLoader* m_loader = nullptr;
    std::unique_ptr<MappingTransfer> m_transfer;
    DocumentReloader* m_reloader = nullptr;
    QProgressBar* m_openProgress = nullptr;
    QToolButton* m_cancelOpen = nullptr;
    QStringList m_recentFiles;    // the Open Recent list; QSettings holds its saved copy
    QThreadPool m_settingsWriter; // saves it in order, off the GUI thread (a QSettings sync is an fsync)
};

} // namespace rigscope::ui
