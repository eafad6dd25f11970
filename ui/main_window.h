#pragma once
// The application window: the viewport in the centre, the bone mapping, animation and keyframe reduction
// panels as docks, menus (File, Edit, View, Help), recent files and window layout in QSettings, and files
// dropped onto the window opened.
//
// Saving: the mapping is the only thing the user edits, so "Save" exports it as a mapping profile (.json;
// see core/profile). The unsaved-edits guard (quit, open another file) offers Save / Discard / Cancel
// whenever the mapping was edited since the file was opened or last saved. A file that fails to open is
// reported in a message box naming the file, and the current character stays open.
//
// Every question to the user goes through a UserInteraction, so tests can answer without blocking.

#include "ui/document/user_interaction.h"

#include <QMainWindow>

#include <memory>

class QDockWidget;
class QLabel;
class QMenu;

namespace rigscope::ui {

class AnimationController;
class AnimationPanel;
class BoneMappingPanel;
class BoundsPanel;
class CharacterDocument;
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
    // Opens `path` after the unsaved-edits guard. True when it is now the open file. On failure the error
    // is shown and the current character stays.
    bool openFile(const QString& path);
    // The unsaved-edits guard: true when the current mapping may be dropped (not edited, saved, or discarded).
    bool confirmDropEdits();
    // Asks for a file name and exports the mapping profile there. True when written.
    bool exportMappingProfile();
    bool importMappingProfile();
    bool writeExtras();

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void createActions();
    void createDocks();
    void rebuildRecentMenu();
    void addRecentFile(const QString& path);
    void updateTitle();
    void showAbout();
    void restoreLayout();
    void saveLayout();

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
};

} // namespace rigscope::ui
