#include "ui/main_window.h"

#include "core/common/printable_text.h"
#include "core/io/gltf_document.h"
#include "core/profile/mapping_extras.h"
#include "ui/animation/animation_controller.h"
#include "ui/animation/frame_step_actions.h"
#include "ui/commands/apply_mapping_profile.h"
#include "ui/dialogs/shortcuts_dialog.h"
#include "ui/document/character_document.h"
#include "ui/document/document_loader.h"
#include "ui/document/document_reloader.h"
#include "ui/document/mapping_transfer.h"
#include "ui/document/profile_preview.h"
#include "ui/document/user_interaction.h"
#include "ui/help/user_guide.h"
#include "ui/panels/animation_panel.h"
#include "ui/panels/bone_mapping_panel.h"
#include "ui/panels/bounds_panel.h"
#include "ui/panels/optimize_panel.h"
#include "ui/viewport/frame_rate_label.h"
#include "ui/viewport/view_actions.h"
#include "ui/viewport/viewport_widget.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QToolButton>
#include <QElapsedTimer>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QUndoStack>

#include <memory>

namespace rigscope::ui {

namespace {

constexpr const char* kRecentFilesKey = "recentFiles";
constexpr const char* kGeometryKey = "window/geometry";
constexpr const char* kStateKey = "window/state";

QString oneLine(const Error& error)
{
    return printableText(QString::fromStdString(error.toString()));
}

bool isCharacterFile(const QString& path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    return suffix == QLatin1String("gltf") || suffix == QLatin1String("glb");
}

} // namespace

MainWindow::MainWindow(std::unique_ptr<UserInteraction> interaction, QWidget* parent)
    : QMainWindow(parent), m_interaction(std::move(interaction))
{
    if (!m_interaction)
        m_interaction = std::make_unique<DialogUserInteraction>(this);
    m_document = new CharacterDocument(this);
    m_transfer = std::make_unique<MappingTransfer>(*m_document, *m_interaction);
    m_animation = new AnimationController(*m_document, this);
    m_viewport = new ViewportWidget(*m_document, *m_animation, this);
    setCentralWidget(m_viewport);
    connect(m_animation, &AnimationController::poseRebuilt, m_viewport, &ViewportWidget::replaceCharacter);
    connect(m_animation, &AnimationController::poseChanged, m_viewport, &ViewportWidget::showNewFrame);

    m_statusLabel = new QLabel(this);
    statusBar()->addWidget(m_statusLabel, 1);
    m_openProgress = new QProgressBar(this);
    m_openProgress->setMaximumWidth(180);
    m_openProgress->setVisible(false);
    m_cancelOpen = new QToolButton(this);
    m_cancelOpen->setText(tr("Cancel"));
    m_cancelOpen->setToolTip(tr("Stop opening this file; the current character stays"));
    m_cancelOpen->setVisible(false);
    statusBar()->addPermanentWidget(new FrameRateLabel(*m_viewport, this));
    statusBar()->addPermanentWidget(m_openProgress);
    statusBar()->addPermanentWidget(m_cancelOpen);
    m_loader = new DocumentLoader(this);
    m_reloader = new DocumentReloader(*m_document, *m_animation, this);
    connect(m_reloader, &DocumentReloader::fileChangedOnDisk, this, &MainWindow::reload);
    connect(m_cancelOpen, &QToolButton::clicked, this, &MainWindow::cancelOpening);
    connect(m_loader, &DocumentLoader::progress, this,
            [this](const QString& path, int stage, int stages, const QString& what) {
                // The bar stays in its busy mode and the stage is written out: QProgressBar::setValue repaints
                // synchronously, which with the viewport in the window cost 75-400 ms of the GUI thread per
                // stage under software OpenGL (measured with tests/benchmarks/gui/bench_gui_stalls).
                m_statusLabel->setText(tr("Opening %1: %2 (step %3 of %4)…")
                                           .arg(printableText(QFileInfo(path).fileName()), what, QString::number(stage),
                                                QString::number(stages)));
            });
    const auto idle = [this] {
        m_openProgress->setVisible(false);
        m_cancelOpen->setVisible(false);
    };
    connect(m_loader, &DocumentLoader::opened, this,
            [this, idle](const QString& path, std::shared_ptr<OpenedFile> file) {
                idle();
                m_document->adopt(std::move(*file), path);
                showOpened(path);
                if (m_reloader->isPending(path))
                    reportReload(path);
                Q_EMIT fileOpened(path);
            });
    connect(m_loader, &DocumentLoader::failed, this, [this, idle](const QString& path, const Error& error) {
        idle();
        const bool reloading = m_reloader->abandon(); // the document was not touched: it stays as it was
        m_statusLabel->setText(
            (reloading ? tr("Could not reload %1; the open character is unchanged") : tr("Could not open %1"))
                .arg(QFileInfo(path).fileName()));
        Error named = error;
        if (named.file.empty())
            named.file = path.toStdString();
        m_interaction->showError(reloading ? tr("Could not reload character") : tr("Could not open character"),
                                 oneLine(named));
        Q_EMIT fileOpenFailed(path);
    });
    connect(m_loader, &DocumentLoader::cancelled, this, [this, idle](const QString& path) {
        if (m_loader->isBusy())
            return; // superseded by a newer file, which shows its own progress
        m_reloader->abandon();
        idle();
        m_statusLabel->setText(tr("Opening %1 cancelled").arg(QFileInfo(path).fileName()));
        Q_EMIT fileOpenFailed(path);
    });
    createDocks();
    createActions();
    connect(m_document, &CharacterDocument::characterChanged, this, &MainWindow::updateTitle);
    connect(m_document, &CharacterDocument::dirtyChanged, this, &MainWindow::updateTitle);
    setAcceptDrops(true);
    resize(1280, 800);
    restoreLayout();
    updateTitle();
}

MainWindow::~MainWindow() = default;

QString MainWindow::fileFilter()
{
    return tr("glTF characters (*.gltf *.glb);;All files (*)");
}

void MainWindow::createDocks()
{
    auto addDock = [this](QWidget* panel, const QString& title, const QString& name, Qt::DockWidgetArea area) {
        auto* dock = new QDockWidget(title, this);
        dock->setObjectName(name); // saveState/restoreState identify docks by object name
        dock->setWidget(panel);
        addDockWidget(area, dock);
        return dock;
    };
    m_mappingPanel = new BoneMappingPanel(*m_document, this);
    QDockWidget* mappingDock =
        addDock(m_mappingPanel, tr("Bone mapping"), QStringLiteral("boneMappingDock"), Qt::RightDockWidgetArea);
    m_animationPanel = new AnimationPanel(*m_document, *m_animation, this);
    QDockWidget* animationDock =
        addDock(m_animationPanel, tr("Animation"), QStringLiteral("animationDock"), Qt::BottomDockWidgetArea);
    m_boundsPanel = new BoundsPanel(*m_animation, *m_viewport, this);
    QDockWidget* boundsDock =
        addDock(m_boundsPanel, tr("Bounds"), QStringLiteral("boundsDock"), Qt::BottomDockWidgetArea);
    splitDockWidget(animationDock, boundsDock, Qt::Horizontal);
    m_optimizePanel = new OptimizePanel(*m_document, *m_interaction, this);
    m_optimizePanel->setAnimation(m_animation); // A/B playback of the reduced clips
    QDockWidget* optimizeDock =
        addDock(m_optimizePanel, tr("Keyframe reduction"), QStringLiteral("optimizeDock"), Qt::BottomDockWidgetArea);
    tabifyDockWidget(boundsDock, optimizeDock);
    boundsDock->raise();
    // The viewport keeps most of the window; restoreLayout() replaces these sizes with the user's.
    resizeDocks({mappingDock}, {420}, Qt::Horizontal);
    resizeDocks({animationDock}, {230}, Qt::Vertical);
}

void MainWindow::createActions()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* open = file->addAction(tr("&Open…"), this, [this] {
        const QString path = m_interaction->askOpenFileName(tr("Open character"), {}, fileFilter());
        if (!path.isEmpty())
            openFile(path);
    });
    open->setShortcut(QKeySequence::Open);
    m_recentMenu = file->addMenu(tr("Open &Recent"));
    m_settingsWriter.setMaxThreadCount(1);
    m_recentFiles = QSettings().value(QLatin1String(kRecentFilesKey)).toStringList();
    connect(m_recentMenu, &QMenu::aboutToShow, this, &MainWindow::rebuildRecentMenu);
    rebuildRecentMenu();
    QAction* reloadAction = file->addAction(tr("Re&load"), this, &MainWindow::reload);
    reloadAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
    reloadAction->setStatusTip(tr("Open the file again (it also reloads by itself when it changes on disk)"));
    reloadAction->setEnabled(false);
    connect(m_document, &CharacterDocument::characterChanged, reloadAction,
            [this, reloadAction] { reloadAction->setEnabled(QFileInfo::exists(m_document->filePath())); });
    file->addSeparator();
    // One pair for every mapping format (profile, VRM 1.0 / 0.x, Unity, Godot, glTF extras): the file type decides.
    QAction* importProfile = file->addAction(tr("&Import Mapping From…"), this, &MainWindow::importMappingFrom);
    QAction* exportProfile = file->addAction(tr("&Export Mapping As…"), this, &MainWindow::exportMappingAs);
    exportProfile->setShortcut(QKeySequence::Save);
    QAction* optimized =
        file->addAction(tr("Write &Optimized File…"), m_optimizePanel, &OptimizePanel::writeOptimizedFile);
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);
    // Mapping actions need a skin; writing an optimized file needs clips.
    for (QAction* action : {importProfile, exportProfile, optimized})
        action->setEnabled(false);
    connect(m_document, &CharacterDocument::characterChanged, this, [=, this] {
        const bool hasSkin = m_document->jointCount() > 0;
        for (QAction* action : {importProfile, exportProfile})
            action->setEnabled(hasSkin);
        optimized->setEnabled(!m_document->character().clips.empty());
    });
    m_mappingPanel->addActionButton(importProfile, tr("Import…"));
    m_mappingPanel->addActionButton(exportProfile, tr("Export…"));

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = m_document->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = m_document->undoStack()->createRedoAction(this, tr("&Redo"));
    // Spelled out: QKeySequence::Redo is Ctrl+Shift+Z on Linux, so adding it to Ctrl+Shift+Z made the
    // shortcut ambiguous; Ctrl+Y is what Windows-trained artists press.
    redo->setShortcuts({QKeySequence(Qt::CTRL | Qt::Key_Y), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)});
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    QAction* mirror =
        edit->addAction(tr("&Mirror Mapping Left/Right"), m_mappingPanel, &BoneMappingPanel::mirrorMapping);
    mirror->setEnabled(false);
    connect(m_document, &CharacterDocument::characterChanged, mirror,
            [this, mirror] { mirror->setEnabled(m_document->jointCount() > 0); });

    m_viewMenu = menuBar()->addMenu(tr("&View"));
    addViewportActions(*m_viewMenu, *m_viewport); // framing (F, Home), view angles, projection, overlays
    QAction* skeleton = m_viewMenu->addAction(tr("Show &Skeleton"));
    skeleton->setCheckable(true);
    skeleton->setChecked(m_viewport->isSkeletonVisible());
    connect(skeleton, &QAction::toggled, m_viewport, &ViewportWidget::setSkeletonVisible);
    QAction* bounds = m_viewMenu->addAction(tr("Show &Bounds"));
    bounds->setCheckable(true);
    bounds->setChecked(m_viewport->isBoundsVisible());
    connect(bounds, &QAction::toggled, m_viewport, &ViewportWidget::setBoundsVisible);
    connect(m_viewport, &ViewportWidget::boundsVisibleChanged, bounds, &QAction::setChecked);
    m_viewMenu->addSeparator();
    // Space toggles playback from anywhere in the window. It was the Play button's own shortcut, which
    // The action owns Space: a shortcut on the play button is dropped by QAbstractButton::setText (it
    // replaces it with the new text's mnemonic) as soon as the button reads "Pause", so Space worked once.
    QAction* play = m_viewMenu->addAction(tr("&Play / Pause"), m_animation, &AnimationController::togglePlaying);
    play->setShortcut(Qt::Key_Space);
    play->setEnabled(false);
    connect(m_animation, &AnimationController::clipChanged, play, [play](int clip) { play->setEnabled(clip >= 0); });
    addFrameStepActions(*m_viewMenu, *m_animation, *this); // , and .
    m_viewMenu->addSeparator();
    for (QDockWidget* dock : findChildren<QDockWidget*>())
        m_viewMenu->addAction(dock->toggleViewAction());

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* guide = help->addAction(tr("&User Guide"), this, [this] {
        const QString path = findUserGuide(QCoreApplication::applicationDirPath(), compiledUserGuidePath());
        if (path.isEmpty()) {
            m_interaction->showMessage(tr("User guide"),
                                       tr("The user guide (README.md, section \"User guide\") is not installed "
                                          "next to RigScope; read it in the project's repository."));
            return;
        }
        if (!m_interaction->openLocalFile(path))
            m_interaction->showMessage(tr("User guide"),
                                       tr("No application could open %1; its \"User guide\" section is the guide.")
                                           .arg(QDir::toNativeSeparators(path)));
    });
    guide->setShortcut(QKeySequence::HelpContents);
    help->addAction(tr("&Keyboard Shortcuts"), this, [this] {
        ShortcutsDialog dialog(collectShortcuts(*this), this);
        dialog.exec();
    });
    help->addSeparator();
    help->addAction(tr("&About RigScope"), this, &MainWindow::showAbout);
    help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

bool MainWindow::openFile(const QString& path)
{
    if (!confirmDropEdits())
        return false;
    m_reloader->abandon(); // another file: nothing of the current one carries over
    startOpening(path);
    return true;
}

bool MainWindow::reload()
{
    const QString path = m_document->filePath();
    if (!m_document->hasCharacter() || !QFileInfo::exists(path))
        return false;
    // No unsaved-edits question: the edits are carried over, and the ones that cannot be are named after.
    m_reloader->prepare();
    startOpening(path, m_reloader->pendingRequest());
    return true;
}

void MainWindow::reportReload(const QString& path)
{
    const ReloadReport report = m_reloader->finish();
    const QString name = printableText(QFileInfo(path).fileName());
    if (report.dropped.isEmpty()) {
        m_statusLabel->setText(
            report.kept.isEmpty()
                ? tr("Reloaded %1").arg(name)
                : tr("Reloaded %1; %n mapping edit(s) kept", nullptr, int(report.kept.size())).arg(name));
        return;
    }
    m_statusLabel->setText(tr("Reloaded %1; %2 mapping edits kept, %3 dropped (their bones are gone)")
                               .arg(name, QString::number(report.kept.size()), QString::number(report.dropped.size())));
    m_interaction->showMessage(
        tr("Reloaded %1").arg(name),
        tr("%1 was reloaded. These mapping edits were dropped because "
           "their bones are no longer in the file: %2.%3")
            .arg(name, report.dropped.join(QStringLiteral(", ")),
                 report.kept.isEmpty() ? QString() : tr(" Kept: %1.").arg(report.kept.join(QStringLiteral(", ")))));
}

void MainWindow::startOpening(const QString& path, const MappingRequest& request)
{
    m_statusLabel->setText(tr("Opening %1…").arg(QFileInfo(path).fileName()));
    m_openProgress->setRange(0, 0); // busy until the file is open (the status text names the stage)
    m_openProgress->setVisible(true);
    m_cancelOpen->setVisible(true);
    m_loader->open(path, request);
}

bool MainWindow::openFileAndWait(const QString& path, int timeoutMs)
{
    bool done = false, ok = false;
    const QMetaObject::Connection opened = connect(this, &MainWindow::fileOpened, this, [&](const QString& p) {
        if (p == path)
            done = ok = true;
    });
    const QMetaObject::Connection failed = connect(this, &MainWindow::fileOpenFailed, this, [&](const QString& p) {
        if (p == path)
            done = true;
    });
    if (openFile(path)) {
        QElapsedTimer clock;
        clock.start();
        while (!done && clock.elapsed() < timeoutMs)
            QCoreApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents, 20);
    }
    disconnect(opened);
    disconnect(failed);
    return ok;
}

void MainWindow::cancelOpening()
{
    m_loader->cancel();
}

void MainWindow::showOpened(const QString& path)
{
    addRecentFile(QFileInfo(path).absoluteFilePath());
    const Character& character = m_document->character();
    std::size_t vertices = 0;
    for (const Mesh& mesh : character.meshes)
        for (const Primitive& primitive : mesh.primitives)
            vertices += primitive.vertexCount();
    m_statusLabel->setText(tr("%1: %2 nodes, %3 skins, %4 vertices, %5 clips")
                               .arg(printableText(QFileInfo(path).fileName()), QString::number(character.nodes.size()),
                                    QString::number(character.skins.size()), QString::number(vertices),
                                    QString::number(character.clips.size())));
}

bool MainWindow::confirmDropEdits()
{
    if (!m_document->hasCharacter() || !m_document->isDirty())
        return true;
    switch (m_interaction->askUnsavedEdits(m_document->filePath())) {
    case UnsavedEditsChoice::Save: return exportMappingProfile();
    case UnsavedEditsChoice::Discard: return true;
    case UnsavedEditsChoice::Cancel: return false;
    }
    return false;
}

bool MainWindow::exportMappingProfile()
{
    const TransferOutcome outcome = m_transfer->exportAs(MappingFormat::Profile);
    if (!outcome.status.isEmpty())
        m_statusLabel->setText(outcome.status);
    return outcome.done;
}

bool MainWindow::importMappingProfile()
{
    return importMappingFrom();
}

bool MainWindow::exportMappingAs()
{
    const TransferOutcome outcome = m_transfer->exportAs();
    if (!outcome.status.isEmpty())
        m_statusLabel->setText(outcome.status);
    return outcome.done;
}

bool MainWindow::importMappingFrom()
{
    const TransferOutcome outcome = m_transfer->importFrom();
    if (!outcome.status.isEmpty())
        m_statusLabel->setText(outcome.status);
    return outcome.done;
}

bool MainWindow::writeExtras()
{
    if (m_document->jointCount() == 0)
        return false;
    const QFileInfo source(m_document->filePath());
    const QString suggestion =
        source.dir().filePath(source.completeBaseName() + QStringLiteral(".mapped.") + source.suffix().toLower());
    const QString path = m_interaction->askSaveFileName(tr("Write mapping as glTF extras"), suggestion, fileFilter());
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).absoluteFilePath() == source.absoluteFilePath()) {
        m_interaction->showError(
            tr("Could not write extras"),
            tr("%1: refusing to overwrite the open file; choose another name").arg(printableText(path)));
        return false;
    }
    // The file's own document, as opened: everything the extras do not change is written back as it was.
    const OpenedCharacterPtr opened = m_document->opened();
    if (!opened || !opened->hasFile()) {
        m_interaction->showError(
            tr("Could not write extras"),
            tr("%1: this character was not opened from a glTF file").arg(printableText(m_document->filePath())));
        return false;
    }
    const Result<void> written = writeMappingExtras(opened->file, m_document->mapping(), path.toStdString());
    if (!written.ok()) {
        m_interaction->showError(tr("Could not write extras"), oneLine(written.error()));
        return false;
    }
    m_document->markSaved();
    m_statusLabel->setText(tr("Mapping written as extras to %1").arg(QFileInfo(path).fileName()));
    return true;
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (!confirmDropEdits()) {
        event->ignore();
        return;
    }
    m_animation->pause();
    saveLayout();
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.size() == 1 && urls.first().isLocalFile() && isCharacterFile(urls.first().toLocalFile()))
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.size() != 1 || !urls.first().isLocalFile())
        return;
    event->acceptProposedAction();
    // Opening may ask about unsaved edits: leave the drag-and-drop machinery first.
    const QString path = urls.first().toLocalFile();
    QMetaObject::invokeMethod(
        this, [this, path] { openFile(path); }, Qt::QueuedConnection);
}

void MainWindow::rebuildRecentMenu()
{
    m_recentMenu->clear();
    for (const QString& path : m_recentFiles) {
        QAction* action = m_recentMenu->addAction(QFileInfo(path).fileName(), this, [this, path] { openFile(path); });
        action->setToolTip(path);
        action->setStatusTip(path);
    }
    m_recentMenu->addSeparator();
    QAction* clear = m_recentMenu->addAction(tr("Clear List"), this, [this] {
        m_recentFiles.clear();
        writeRecentFiles(m_recentFiles);
    });
    clear->setEnabled(!m_recentFiles.isEmpty());
}

void MainWindow::addRecentFile(const QString& path)
{
    m_recentFiles.removeAll(path);
    m_recentFiles.prepend(path);
    while (m_recentFiles.size() > kMaxRecentFiles)
        m_recentFiles.removeLast();
    writeRecentFiles(m_recentFiles);
}

void MainWindow::writeRecentFiles(const QStringList& files)
{
    // A QSettings object writes its file (and fsyncs it) when destroyed: 13-150 ms on a busy disk, measured
    // on the GUI thread at every open. One writer thread keeps the writes in order; the pool's destructor
    // waits for the last one, so nothing is lost at exit.
    m_settingsWriter.start([files] {
        QSettings settings;
        if (files.isEmpty())
            settings.remove(QLatin1String(kRecentFilesKey));
        else
            settings.setValue(QLatin1String(kRecentFilesKey), files);
    });
}

void MainWindow::updateTitle()
{
    const QString name =
        m_document->hasCharacter() ? printableText(QFileInfo(m_document->filePath()).fileName()) : tr("no character");
    setWindowTitle(QStringLiteral("%1[*] — RigScope").arg(name));
    setWindowModified(m_document->isDirty());
}

void MainWindow::showAbout()
{
    QMessageBox::about(this, tr("About RigScope"),
                       tr("<b>RigScope %1</b><p>Inspect rigged glTF 2.0 characters: bone mapping onto the humanoid "
                          "taxonomy, live skinned bounds and animation LOD, keyframe reduction.</p>")
                           .arg(QStringLiteral(RIGSCOPE_VERSION)));
}

void MainWindow::restoreLayout()
{
    const QSettings settings;
    restoreGeometry(settings.value(QLatin1String(kGeometryKey)).toByteArray());
    restoreState(settings.value(QLatin1String(kStateKey)).toByteArray());
}

void MainWindow::saveLayout()
{
    QSettings settings;
    settings.setValue(QLatin1String(kGeometryKey), saveGeometry());
    settings.setValue(QLatin1String(kStateKey), saveState());
}

} // namespace rigscope::ui
