// rigscope [FILE]: opens FILE, or the bundled sample character when no file is given.

#include "core/common/bundled_sample.h"
#include "ui/main_window.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QStatusBar>
#include <QSurfaceFormat>

#include <cstdio>
#include <cstring>

namespace {

void describeArguments(QCommandLineParser& parser)
{
    parser.setApplicationDescription(
        QStringLiteral("Inspect rigged glTF characters: bone mapping, live skinned bounds, keyframe reduction."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("file"),
                                 QStringLiteral("A .gltf or .glb character (default: the bundled sample)."),
                                 QStringLiteral("[FILE]"));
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

    rigscope::ui::MainWindow window;
    window.show();
    const QString file = parser.positionalArguments().isEmpty()
                             ? rigscope::findBundledSample(QApplication::applicationDirPath(),
                                                           QStringLiteral(RIGSCOPE_DATA_DIR_FROM_BIN))
                             : parser.positionalArguments().constFirst();
    if (!file.isEmpty())
        window.openFile(file); // a failure is shown in a message box naming the file; the window stays open
    else
        window.statusBar()->showMessage(QStringLiteral("No bundled sample found: open a character with File > Open."));
    return app.exec();
}
