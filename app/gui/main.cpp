// rigscope [FILE]: opens FILE, or the bundled sample character when no file is given.

#include "ui/main_window.h"
#include "ui/sample_character.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>

int main(int argc, char* argv[])
{
    // Every QOpenGLWidget gets a 3.3 core context (set before the application creates any).
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setSamples(4);
    QSurfaceFormat::setDefaultFormat(format);

    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("RigScope"));
    QApplication::setOrganizationName(QStringLiteral("RigScope"));
    QApplication::setApplicationVersion(QStringLiteral(RIGSCOPE_VERSION));

    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Inspect rigged glTF characters: bone mapping, live skinned bounds, keyframe reduction."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("file"),
                                 QStringLiteral("A .gltf or .glb character (default: the bundled sample)."),
                                 QStringLiteral("[FILE]"));
    parser.process(app);
    if (parser.positionalArguments().size() > 1) {
        fputs("rigscope: expected at most one FILE\n", stderr);
        return 2;
    }

    rigscope::ui::MainWindow window;
    window.show();
    const QString file = parser.positionalArguments().isEmpty()
                             ? rigscope::ui::findSampleCharacter(QApplication::applicationDirPath(),
                                                                 QStringLiteral(RIGSCOPE_SAMPLE_CHARACTER))
                             : parser.positionalArguments().constFirst();
    if (!file.isEmpty())
        window.openFile(file); // a failure is shown in a message box; the window stays open
    return app.exec();
}
