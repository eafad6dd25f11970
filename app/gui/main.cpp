// rigscope [FILE] [--clip NAME|INDEX] [--time T] [--screenshot OUT.png]: opens FILE (or the bundled sample
// character), poses the clip at the time, and with --screenshot writes the whole window to OUT.png once
// everything is drawn and exits: 0 written, 1 the picture could not be written, 2 bad usage (also an
// unknown clip or a time past its end), 3 the file could not be opened. Each error is one line on stderr.

#include "core/common/bundled_sample.h"
#include "core/output/temporary_files.h"
#include "core/rig/clip_lookup.h"
#include "ui/animation/animation_controller.h"
#include "ui/document/character_document.h"
#include "ui/document/profile_preview.h"
#include "ui/document/user_interaction.h"
#include "ui/main_window.h"
#include "ui/window_screenshot.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QStatusBar>
#include <QSurfaceFormat>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>

namespace {

// Screenshot runs answer no questions: errors go to stderr as one line, edits are never pending.
class ConsoleUserInteraction final : public rigscope::ui::UserInteraction {
public:
    rigscope::ui::UnsavedEditsChoice askUnsavedEdits(const QString&) override
    {
        return rigscope::ui::UnsavedEditsChoice::Discard;
    }
    void showError(const QString&, const QString& message) override
    {
        std::fprintf(stderr, "rigscope: %s\n", qPrintable(message));
    }
    QString askOpenFileName(const QString&, const QString&, const QString&) override { return {}; }
    QString askSaveFileName(const QString&, const QString&, const QString&) override { return {}; }
    bool confirmProfileApply(const rigscope::ui::ProfilePreview&) override { return false; }
    void showMessage(const QString&, const QString& message) override
    {
        std::fprintf(stderr, "rigscope: %s\n", qPrintable(message));
    }
    bool openLocalFile(const QString&) override { return false; }
};

struct PoseRequest {
    QString clip;               // empty: the rest pose
    std::optional<double> time; // seconds
};

// Applies --clip/--time to the opened character; false (after one line on stderr) when they do not fit it.
bool applyPose(rigscope::ui::MainWindow& window, const QString& file, const PoseRequest& pose)
{
    if (pose.clip.isEmpty())
        return true;
    const rigscope::Character& character = window.document().character();
    const int clip = rigscope::findClip(character, pose.clip.toStdString());
    if (clip < 0) {
        std::fprintf(stderr, "rigscope: %s: no clip '%s' (%s)\n", qPrintable(file), qPrintable(pose.clip),
                     rigscope::describeClips(character).c_str());
        return false;
    }
    window.animation().setClip(clip);
    if (pose.time) {
        const double duration = double(character.clips[std::size_t(clip)].duration());
        if (*pose.time > duration) {
            std::fprintf(stderr, "rigscope: %s: --time %g is past the end of clip '%s' (duration %g s)\n",
                         qPrintable(file), *pose.time, character.clips[std::size_t(clip)].name.c_str(), duration);
            return false;
        }
        window.animation().setTime(float(*pose.time));
    }
    return true;
}

void describeArguments(QCommandLineParser& parser)
{
    parser.setApplicationDescription(
        QStringLiteral("Inspect rigged glTF characters: bone mapping, live skinned bounds, keyframe reduction."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("file"),
                                 QStringLiteral("A .gltf or .glb character (default: the bundled sample)."),
                                 QStringLiteral("[FILE]"));
    parser.addOption(
        {QStringLiteral("clip"), QStringLiteral("Pose this clip (name, or index)."), QStringLiteral("NAME|INDEX")});
    parser.addOption(
        {QStringLiteral("time"), QStringLiteral("At T seconds into the clip (needs --clip)."), QStringLiteral("T")});
    parser.addOption({QStringLiteral("screenshot"),
                      QStringLiteral("Write the whole window to OUT.png once everything is drawn, then exit."),
                      QStringLiteral("OUT.png")});
}

// --help and --version must work without a display, so they are answered before QApplication exists.
bool asksForInformationOnly(int argc, char* argv[])
{
    for (int i = 1; i < argc; ++i)
        for (const char* option : {"-h", "--help", "-?", "--help-all", "-v", "--version"})
            if (std::strcmp(argv[i], option) == 0)
                return true;
    return false;
}

} // namespace

int main(int argc, char* argv[])
{
    // A stopped export leaves no temporary file; a closed pipe keeps its default meaning for the GUI.
    rigscope::installInterruptCleanup(rigscope::PipeSignal::Default);
    QCoreApplication::setApplicationName(QStringLiteral("RigScope"));
    QCoreApplication::setOrganizationName(QStringLiteral("RigScope"));
    QCoreApplication::setApplicationVersion(QStringLiteral(RIGSCOPE_VERSION));
    if (asksForInformationOnly(argc, argv)) {
        QCoreApplication core(argc, argv);
        QCommandLineParser parser;
        describeArguments(parser);
        parser.process(core); // prints and exits
        return 0;
    }

    // Every QOpenGLWidget gets a 3.3 core context (set before the application creates any).
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setSamples(4);
    QSurfaceFormat::setDefaultFormat(format);

    QApplication app(argc, argv);
    QCommandLineParser parser;
    describeArguments(parser);
    if (!parser.parse(QApplication::arguments())) {
        std::fprintf(stderr, "rigscope: %s\n", qPrintable(parser.errorText()));
        return 2;
    }
    if (parser.positionalArguments().size() > 1) {
        std::fputs("rigscope: expected at most one FILE\n", stderr);
        return 2;
    }
    PoseRequest pose;
    pose.clip = parser.value(QStringLiteral("clip"));
    if (parser.isSet(QStringLiteral("clip")) && pose.clip.isEmpty()) {
        std::fputs("rigscope: --clip needs a name or an index\n", stderr);
        return 2;
    }
    if (parser.isSet(QStringLiteral("time"))) {
        bool ok = false;
        const double t = parser.value(QStringLiteral("time")).toDouble(&ok);
        if (!ok || !std::isfinite(t) || t < 0.0) {
            std::fprintf(stderr, "rigscope: --time '%s' is not a time in seconds >= 0\n",
                         qPrintable(parser.value(QStringLiteral("time"))));
            return 2;
        }
        if (pose.clip.isEmpty()) {
            std::fputs("rigscope: --time needs --clip\n", stderr);
            return 2;
        }
        pose.time = t;
    }
    const QString screenshot = parser.value(QStringLiteral("screenshot"));
    if (parser.isSet(QStringLiteral("screenshot")) && screenshot.isEmpty()) {
        std::fputs("rigscope: --screenshot needs a file name\n", stderr);
        return 2;
    }

    const QString file = parser.positionalArguments().isEmpty()
                             ? rigscope::findBundledSample(QApplication::applicationDirPath(),
                                                           QStringLiteral(RIGSCOPE_DATA_DIR_FROM_BIN))
                             : parser.positionalArguments().constFirst();
    if (!screenshot.isEmpty()) {
        rigscope::ui::MainWindow window(std::make_unique<ConsoleUserInteraction>());
        window.resize(1440, 900);
        window.show();
        if (file.isEmpty()) {
            std::fputs("rigscope: no FILE given and no bundled sample found\n", stderr);
            return 3;
        }
        if (!window.openFileAndWait(file))
            return 3; // the loader's error was printed as one line
        if (!applyPose(window, file, pose))
            return 2;
        const rigscope::Result<void> written = rigscope::ui::saveWindowScreenshot(window, screenshot);
        if (!written.ok()) {
            std::fprintf(stderr, "rigscope: %s\n", written.error().toString().c_str());
            return 1;
        }
        return 0;
    }

    rigscope::ui::MainWindow window;
    window.show();
    if (!file.isEmpty()) {
        // The pose is applied once the file has opened (off the GUI thread); a failure is shown in a
        // message box naming the file and the window stays open.
        QObject::connect(
            &window, &rigscope::ui::MainWindow::fileOpened, &window,
            [&window, pose](const QString& path) { applyPose(window, path, pose); }, Qt::SingleShotConnection);
        window.openFile(file);
    } else {
        window.statusBar()->showMessage(QStringLiteral("No bundled sample found: open a character with File > Open."));
    }
    return app.exec();
}
