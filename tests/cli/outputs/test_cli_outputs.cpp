// rigscope-cli's outputs as a program (issue 18): no output replaces an input or a file an input references
// (its buffers and images, a symbolic or hard link to one, a --profile file, another input of a batch); batch
// outputs land inside --output-dir under the documented name, collisions are reported before anything is
// written; an output path with several inputs is bad usage; an output in another folder carries its images;
// SIGINT, SIGTERM and SIGHUP during a write leave no temporary file. Every case asserts the exit code, the
// words of the one stderr line, the bytes of every file that was there before, and that no temporary file is
// left.
#include "tests/core/io/file_checks.h"
#include "tests/support/test_support.h"

#include <QDir>
#include <QDirIterator>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QHash>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

#include <csignal>
#include <cstring>
#include <unistd.h>

using namespace rigscope::test;

namespace {

const QByteArray kPng("\x89PNG\r\n\x1a\nnot really pixels", 25);

// The sample's JSON and BIN chunks.
struct GlbParts {
    QJsonObject json;
    QByteArray bin;
};

GlbParts splitGlb(const QByteArray& glb)
{
    auto u32 = [&](qsizetype at) {
        quint32 value = 0;
        std::memcpy(&value, glb.constData() + at, 4);
        return qsizetype(value);
    };
    const qsizetype jsonLength = u32(12);
    const qsizetype binLength = u32(20 + jsonLength);
    return {QJsonDocument::fromJson(glb.mid(20, jsonLength)).object(), glb.mid(28 + jsonLength, binLength)};
}

// model.gltf with its buffer in model.bin and one image tex.png, in `folder`.
void writeGltfWithResources(const QString& folder, const QString& name = QStringLiteral("model"))
{
    GlbParts parts = splitGlb(readAll(samplePath()));
    QJsonArray buffers = parts.json[QStringLiteral("buffers")].toArray();
    QJsonObject buffer = buffers[0].toObject();
    buffer[QStringLiteral("uri")] = name + QStringLiteral(".bin");
    buffers[0] = buffer;
    parts.json[QStringLiteral("buffers")] = buffers;
    parts.json[QStringLiteral("images")] = QJsonArray{QJsonObject{{QStringLiteral("uri"), QStringLiteral("tex.png")}}};
    parts.json[QStringLiteral("textures")] = QJsonArray{QJsonObject{{QStringLiteral("source"), 0}}};
    QVERIFY(writeFile(QDir(folder).filePath(name + QStringLiteral(".bin")), parts.bin));
    QVERIFY(writeFile(QDir(folder).filePath(QStringLiteral("tex.png")), kPng));
    QVERIFY(writeFile(QDir(folder).filePath(name + QStringLiteral(".gltf")), QJsonDocument(parts.json).toJson()));
}

// Every file below `folder` (hidden ones, links as links) with its bytes; a link's bytes are its target's name.
QHash<QString, QByteArray> snapshot(const QString& folder)
{
    QHash<QString, QByteArray> files;
    QDirIterator it(folder, QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot,
                    QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString path = it.next();
        const QFileInfo info(path);
        files.insert(QDir(folder).relativeFilePath(path), info.isSymLink() ? "-> " + info.symLinkTarget().toUtf8()
                                                          : info.isDir()   ? "<dir>"
                                                                           : readAll(path));
    }
    return files;
}

QStringList temporaryFilesIn(const QString& folder)
{
    QStringList found;
    QDirIterator it(folder, QDir::Files | QDir::Hidden | QDir::System, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString path = it.next();
        if (QFileInfo(path).fileName().contains(QLatin1String(".rigscope-")))
            found << path;
    }
    return found;
}

CliRun runIn(const QString& folder, const QStringList& arguments)
{
    return runCli(arguments, 120000, folder);
}

void verifyOneLine(const CliRun& run, const QString& words)
{
    const QString err = QString::fromUtf8(run.err);
    QVERIFY2(err.count(QLatin1Char('\n')) == 1, qPrintable(err));
    QVERIFY2(err.contains(words), qPrintable(err));
}

// The JSON chunk of a GLB, or the whole file for .gltf.
QJsonObject gltfJson(const QString& path)
{
    const QByteArray bytes = readAll(path);
    if (bytes.startsWith("glTF"))
        return splitGlb(bytes).json;
    return QJsonDocument::fromJson(bytes).object();
}

} // namespace

class TestCliOutputs : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void outputsNeverReplaceAnInputOrItsFiles_data()
    {
        QTest::addColumn<QStringList>("arguments"); // run in a folder holding model.gltf, model.bin, tex.png
        QTest::addColumn<QString>("words");
        const QString buffer = QStringLiteral("it is the buffer 'model.bin' of the input 'model.gltf'");
        const QString image = QStringLiteral("it is the image 'tex.png' of the input 'model.gltf'");
        const QString model = QStringLiteral("it is the input 'model.gltf'");
        QTest::newRow("--export-profile onto the buffer")
            << QStringList{"map", "model.gltf", "--export-profile", "model.bin"}
            << "model.bin: refusing to write: " + buffer;
        QTest::newRow("--write-extras onto the buffer")
            << QStringList{"map", "model.gltf", "--write-extras", "model.bin"} << buffer;
        QTest::newRow("--export-godot onto the buffer")
            << QStringList{"map", "model.gltf", "--export-godot", "model.bin"} << buffer;
        QTest::newRow("--write-vrm onto the buffer")
            << QStringList{"map", "model.gltf", "--write-vrm", "model.bin"} << buffer;
        QTest::newRow("--export-unity onto the texture")
            << QStringList{"map", "model.gltf", "--export-unity", "tex.png"} << "tex.png: refusing to write: " + image;
        QTest::newRow("--export-profile onto the model")
            << QStringList{"map", "model.gltf", "--export-profile", "model.gltf"} << model;
        QTest::newRow("a second output onto the buffer, the first not written")
            << QStringList{"map", "model.gltf", "--export-profile", "new.json", "--export-godot", "model.bin"}
            << buffer;
        QTest::newRow("a symbolic link to the buffer")
            << QStringList{"map", "model.gltf", "--export-profile", "link.bin"}
            << "link.bin: refusing to write: " + buffer + " (a symbolic link to it)";
        QTest::newRow("a hard link to the buffer") << QStringList{"map", "model.gltf", "--export-godot", "hard.bin"}
                                                   << "hard.bin: refusing to write: " + buffer;
        QTest::newRow("the model through a subfolder's ..")
            << QStringList{"map", "model.gltf", "--write-extras", "sub/../model.gltf"} << model;
        QTest::newRow("the --profile file")
            << QStringList{"map", "model.gltf", "--profile", "profile.json", "--export-profile", "profile.json"}
            << "profile.json: refusing to write: it is the input 'profile.json'";
        QTest::newRow("optimize -o onto a symbolic link to the model")
            << QStringList{"optimize", "model.gltf", "-o", "link.gltf"} << model + " (a symbolic link to it)";
        QTest::newRow("optimize -o onto a hard link to the model")
            << QStringList{"optimize", "model.gltf", "-o", "hard.gltf"} << model;
        QTest::newRow("optimize -o onto the model")
            << QStringList{"optimize", "model.gltf", "-o", "model.gltf"} << model + " (add --force to allow)";
        QTest::newRow("--force never allows a link to the buffer")
            << QStringList{"optimize", "model.gltf", "-o", "buffer.glb", "--force"} << buffer;
    }

    void outputsNeverReplaceAnInputOrItsFiles()
    {
        QFETCH(QStringList, arguments);
        QFETCH(QString, words);
        QTemporaryDir dir;
        writeGltfWithResources(dir.path());
        QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("sub")));
        QVERIFY(QFile::link(QStringLiteral("model.bin"), dir.filePath(QStringLiteral("link.bin"))));
        QVERIFY(QFile::link(QStringLiteral("model.gltf"), dir.filePath(QStringLiteral("link.gltf"))));
        QVERIFY(QFile::link(QStringLiteral("model.bin"), dir.filePath(QStringLiteral("buffer.glb"))));
        QCOMPARE(::link(dir.filePath(QStringLiteral("model.bin")).toLocal8Bit().constData(),
                        dir.filePath(QStringLiteral("hard.bin")).toLocal8Bit().constData()),
                 0);
        QCOMPARE(::link(dir.filePath(QStringLiteral("model.gltf")).toLocal8Bit().constData(),
                        dir.filePath(QStringLiteral("hard.gltf")).toLocal8Bit().constData()),
                 0);
        const CliRun exported = runIn(dir.path(), {"map", "model.gltf", "--export-profile", "profile.json"});
        QCOMPARE(exported.exitCode, 0);
        const QHash<QString, QByteArray> before = snapshot(dir.path());

        const CliRun run = runIn(dir.path(), arguments);
        QVERIFY(run.finished);
        QCOMPARE(run.exitCode, 2);
        verifyOneLine(run, words);
        QCOMPARE(snapshot(dir.path()), before); // every file byte-identical, nothing new, no temporary file
    }

    void forceReplacesTheModelItselfOnly()
    {
        QTemporaryDir dir;
        writeGltfWithResources(dir.path());
        const CliRun run = runIn(dir.path(), {"optimize", "model.gltf", "-o", "model.gltf", "--force"});
        QCOMPARE(run.exitCode, 0);
        QCOMPARE(readAll(dir.filePath(QStringLiteral("model.bin"))), splitGlb(readAll(samplePath())).bin);
        QCOMPARE(runIn(dir.path(), {"info", "model.gltf"}).exitCode, 0);
        QVERIFY(temporaryFilesIn(dir.path()).isEmpty());
    }

    void aDestinationSymlinkIsReplacedNotFollowed()
    {
        QTemporaryDir dir;
        QVERIFY(writeFile(dir.filePath(QStringLiteral("elsewhere.json")), "someone else's file"));
        QVERIFY(QFile::link(QStringLiteral("elsewhere.json"), dir.filePath(QStringLiteral("out.json"))));
        const CliRun run = runCli({"map", samplePath(), "--export-profile", dir.filePath(QStringLiteral("out.json"))});
        QCOMPARE(run.exitCode, 0);
        QCOMPARE(readAll(dir.filePath(QStringLiteral("elsewhere.json"))), QByteArray("someone else's file"));
        QVERIFY(!QFileInfo(dir.filePath(QStringLiteral("out.json"))).isSymLink());
        QVERIFY(readAll(dir.filePath(QStringLiteral("out.json"))).contains("rigscope-mapping-profile"));
    }

    void anOutputPathWithSeveralInputsIsBadUsage_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QString>("option");
        for (const char* option :
             {"--write-vrm", "--export-unity", "--export-godot", "--export-profile", "--write-extras"})
            QTest::newRow(option) << QStringList{"map", "a.glb", "b.glb", option, "out.x"}
                                  << QString::fromLatin1(option);
        QTest::newRow("optimize -o") << QStringList{"optimize", "a.glb", "b.glb", "-o", "out.glb"} << "-o";
    }

    void anOutputPathWithSeveralInputsIsBadUsage()
    {
        QFETCH(QStringList, arguments);
        QFETCH(QString, option);
        QTemporaryDir dir;
        QVERIFY(QFile::copy(samplePath(), dir.filePath(QStringLiteral("a.glb"))));
        QVERIFY(QFile::copy(samplePath(), dir.filePath(QStringLiteral("b.glb"))));
        const QHash<QString, QByteArray> before = snapshot(dir.path());
        const CliRun run = runIn(dir.path(), arguments);
        QCOMPARE(run.exitCode, 2);
        verifyOneLine(run, QStringLiteral("with several files, name an --output-dir DIR"));
        QCOMPARE(snapshot(dir.path()), before);
    }

    void batchOutputsLandInsideTheOutputFolder_data()
    {
        QTest::addColumn<QString>("workingFolder"); // below the temporary folder
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QStringList>("written"); // below the temporary folder
        QTest::newRow("a folder up two levels")
            << "a/b" << QStringList{"optimize", "../../work/shared", "--output-dir", "out"}
            << QStringList{"a/b/out/x.glb", "a/b/out/deep/y.glb"};
        QTest::newRow("a folder given with ./ and a trailing slash")
            << "work" << QStringList{"optimize", "./shared/", "--output-dir", "../made/here"}
            << QStringList{"made/here/x.glb", "made/here/deep/y.glb"};
        QTest::newRow("files given directly keep only their name")
            << "a/b" << QStringList{"optimize", "../../work/shared/deep/y.glb", "--output-dir", "out"}
            << QStringList{"a/b/out/y.glb"};
        QTest::newRow("an absolute folder")
            << "a/b" << QStringList{"map", "@ROOT@/work/shared", "--output-dir", "out", "--export-profile", ".json"}
            << QStringList{"a/b/out/x.json", "a/b/out/deep/y.json"};
    }

    void batchOutputsLandInsideTheOutputFolder()
    {
        QFETCH(QString, workingFolder);
        QFETCH(QStringList, arguments);
        QFETCH(QStringList, written);
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkpath(QStringLiteral("a/b")));
        QVERIFY(QDir(dir.path()).mkpath(QStringLiteral("work/shared/deep")));
        QVERIFY(QFile::copy(samplePath(), dir.filePath(QStringLiteral("work/shared/x.glb"))));
        QVERIFY(QFile::copy(samplePath(), dir.filePath(QStringLiteral("work/shared/deep/y.glb"))));
        arguments.replaceInStrings(QStringLiteral("@ROOT@"), dir.path());
        const QHash<QString, QByteArray> before = snapshot(dir.path());
        const CliRun run = runIn(dir.filePath(workingFolder), arguments);
        QVERIFY2(run.exitCode == 0, run.err.constData());
        QHash<QString, QByteArray> after = snapshot(dir.path());
        for (const QString& file : written) {
            QVERIFY2(after.contains(file), qPrintable(file + QStringLiteral(" not written: ") +
                                                      QStringList(after.keys()).join(QLatin1Char(' '))));
            after.remove(file);
        }
        for (auto it = after.begin(); it != after.end();) // the folders the outputs needed
            it = it.value() == "<dir>" && !before.contains(it.key()) ? after.erase(it) : std::next(it);
        QCOMPARE(after, before);
    }

    void batchRefusesBeforeWritingAnything_data()
    {
        QTest::addColumn<QStringList>("arguments"); // run in the temporary folder
        QTest::addColumn<QString>("words");
        QTest::newRow("an output is another input of the run")
            << QStringList{"optimize", "in", "out/x/a.glb", "--output-dir", "out"}
            << "out/x/a.glb: refusing to write: it is the input 'out/x/a.glb' (the output of in/x/a.glb)";
        QTest::newRow("the same name from two folders") << QStringList{"optimize", "in", "other", "--output-dir", "out"}
                                                        << "in/x/a.glb and other/x/a.glb would both write out/x/a.glb";
        QTest::newRow("a file given twice")
            << QStringList{"map", "in/x/a.glb", "in/x/a.glb", "--output-dir", "out", "--export-profile", ".json"}
            << "in/x/a.glb and in/x/a.glb would both write out/a.json";
        QTest::newRow("two files given directly with one name")
            << QStringList{"optimize", "in/x/a.glb", "other/x/a.glb", "--output-dir", "out"}
            << "in/x/a.glb and other/x/a.glb would both write out/a.glb";
        QTest::newRow("an output is the buffer of another input")
            << QStringList{"map", "in/x/a.glb", "res/model.gltf", "--output-dir", "res", "--export-profile", ".bin"}
            << "res/a.bin: refusing to write: it is the buffer 'a.bin' of the input 'res/model.gltf' (the output of "
               "in/x/a.glb)";
        QTest::newRow("an output is the texture of another input")
            << QStringList{"map", "res/model.gltf", "tex/tex.glb", "--output-dir", "res", "--export-unity", ".png"}
            << "res/tex.png: refusing to write: it is the image 'tex.png' of the input 'res/model.gltf'";
    }

    void batchRefusesBeforeWritingAnything()
    {
        QFETCH(QStringList, arguments);
        QFETCH(QString, words);
        QTemporaryDir dir;
        for (const char* folder : {"in/x", "other/x", "out/x", "res", "tex"})
            QVERIFY(QDir(dir.path()).mkpath(QString::fromLatin1(folder)));
        for (const char* file : {"in/x/a.glb", "other/x/a.glb", "out/x/a.glb", "tex/tex.glb"})
            QVERIFY(QFile::copy(samplePath(), dir.filePath(QString::fromLatin1(file))));
        writeGltfWithResources(dir.filePath(QStringLiteral("res")), QStringLiteral("a"));
        QVERIFY(
            QFile::rename(dir.filePath(QStringLiteral("res/a.gltf")), dir.filePath(QStringLiteral("res/model.gltf"))));
        const QHash<QString, QByteArray> before = snapshot(dir.path());
        const CliRun run = runIn(dir.path(), arguments);
        QVERIFY(run.finished);
        QCOMPARE(run.exitCode, 2);
        verifyOneLine(run, words);
        QCOMPARE(snapshot(dir.path()), before);
    }

    void anOutputInAnotherFolderCarriesItsImages_data()
    {
        QTest::addColumn<QStringList>("arguments"); // run in the temporary folder; the model is rel/model.gltf
        QTest::addColumn<QString>("output");
        QTest::newRow("optimize to .gltf")
            << QStringList{"optimize", "rel/model.gltf", "-o", "elsewhere/x.gltf"} << "elsewhere/x.gltf";
        QTest::newRow("optimize to .glb")
            << QStringList{"optimize", "rel/model.gltf", "-o", "elsewhere/x.glb"} << "elsewhere/x.glb";
        QTest::newRow("map --write-extras")
            << QStringList{"map", "rel/model.gltf", "--write-extras", "elsewhere/x.glb"} << "elsewhere/x.glb";
        QTest::newRow("map --write-vrm") << QStringList{"map", "rel/model.gltf", "--write-vrm", "elsewhere/x.vrm"}
                                         << "elsewhere/x.vrm";
        QTest::newRow("batch --output-dir")
            << QStringList{"optimize", "rel", "--output-dir", "elsewhere", "--json"} << "elsewhere/model.gltf";
    }

    void anOutputInAnotherFolderCarriesItsImages()
    {
        QFETCH(QStringList, arguments);
        QFETCH(QString, output);
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkpath(QStringLiteral("rel")));
        QVERIFY(QDir(dir.path()).mkpath(QStringLiteral("elsewhere")));
        writeGltfWithResources(dir.filePath(QStringLiteral("rel")));
        const CliRun run = runIn(dir.path(), arguments);
        QVERIFY2(run.exitCode == 0, run.err.constData());
        QVERIFY2(run.out.contains("embedded 1 image referenced by relative URI, as the output is in another folder "
                                  "than the input: 'tex.png'"),
                 run.out.constData());

        // Nothing refers to a file beside the output: buffers and images are in it.
        const QJsonObject json = gltfJson(dir.filePath(output));
        for (const char* array : {"buffers", "images"}) {
            for (const QJsonValue& item : json[QLatin1String(array)].toArray()) {
                const QString uri = item.toObject()[QStringLiteral("uri")].toString();
                QVERIFY2(uri.isEmpty() || uri.startsWith(QLatin1String("data:")), qPrintable(uri));
            }
        }
        const QJsonObject image = json[QStringLiteral("images")].toArray()[0].toObject();
        QVERIFY(image.contains(QStringLiteral("bufferView")) ||
                image[QStringLiteral("uri")].toString().startsWith(QLatin1String("data:image/png;base64,")));
        if (image.contains(QStringLiteral("bufferView")))
            QCOMPARE(image[QStringLiteral("mimeType")].toString(), QStringLiteral("image/png"));
        const CliRun reopened = runIn(dir.path(), {"info", "--json", output});
        QVERIFY2(reopened.exitCode == 0, reopened.err.constData());
        QVERIFY2(!reopened.out.contains("not found"), reopened.out.constData());
    }

    void anOutputBesideItsInputKeepsTheImageReference()
    {
        QTemporaryDir dir;
        writeGltfWithResources(dir.path());
        const CliRun run = runIn(dir.path(), {"optimize", "model.gltf", "-o", "copy.gltf"});
        QCOMPARE(run.exitCode, 0);
        QVERIFY(!run.out.contains("embedded"));
        QCOMPARE(gltfJson(dir.filePath(QStringLiteral("copy.gltf")))[QStringLiteral("images")]
                     .toArray()[0]
                     .toObject()[QStringLiteral("uri")]
                     .toString(),
                 QStringLiteral("tex.png"));
    }

    void aSignalDuringAWriteLeavesNoTemporaryFile_data()
    {
        QTest::addColumn<QStringList>("arguments"); // run in the folder of big.glb; writes out.glb
        QTest::addColumn<int>("signal");
        QTest::addColumn<bool>("oldOutput"); // out.glb exists before
        const QStringList optimize{"optimize", "big.glb", "-o", "out.glb"};
        const QStringList extras{"map", "big.glb", "--write-extras", "out.glb"};
        for (const auto& [name, signal] : {std::pair{"SIGINT", SIGINT}, {"SIGTERM", SIGTERM}, {"SIGHUP", SIGHUP}}) {
            QTest::addRow("optimize -o, %s", name) << optimize << signal << false;
            QTest::addRow("map --write-extras over an old file, %s", name) << extras << signal << true;
        }
        QTest::newRow("optimize -o over an old file, SIGTERM") << optimize << SIGTERM << true;
    }

    void aSignalDuringAWriteLeavesNoTemporaryFile()
    {
        QFETCH(QStringList, arguments);
        QFETCH(int, signal);
        QFETCH(bool, oldOutput);
        QTemporaryDir dir;
        // The sample with a large image in its BIN chunk: a write long enough to be caught in flight.
        GlbParts parts = splitGlb(readAll(samplePath()));
        const qsizetype offset = parts.bin.size();
        parts.bin.append(QByteArray(160 << 20, 'p').prepend(kPng));
        QJsonArray views = parts.json[QStringLiteral("bufferViews")].toArray();
        views.append(QJsonObject{{QStringLiteral("buffer"), 0},
                                 {QStringLiteral("byteOffset"), offset},
                                 {QStringLiteral("byteLength"), parts.bin.size() - offset}});
        parts.json[QStringLiteral("images")] =
            QJsonArray{QJsonObject{{QStringLiteral("bufferView"), views.size() - 1},
                                   {QStringLiteral("mimeType"), QStringLiteral("image/png")}}};
        parts.json[QStringLiteral("bufferViews")] = views;
        QJsonArray buffers = parts.json[QStringLiteral("buffers")].toArray();
        QJsonObject buffer = buffers[0].toObject();
        buffer[QStringLiteral("byteLength")] = parts.bin.size();
        buffers[0] = buffer;
        parts.json[QStringLiteral("buffers")] = buffers;
        QVERIFY(writeFile(dir.filePath(QStringLiteral("big.glb")),
                          makeGlb(QJsonDocument(parts.json).toJson(QJsonDocument::Compact), parts.bin)));
        if (oldOutput)
            QVERIFY(writeFile(dir.filePath(QStringLiteral("out.glb")), "the old output"));
        const QHash<QString, QByteArray> before = snapshot(dir.path());

        QProcess process;
        process.setWorkingDirectory(dir.path());
        process.start(QStringLiteral(RIGSCOPE_CLI), arguments);
        QVERIFY(process.waitForStarted());
        QElapsedTimer clock;
        clock.start();
        bool seen = false;
        while (!seen && process.state() == QProcess::Running && clock.elapsed() < 60000) {
            seen = !temporaryFilesIn(dir.path()).isEmpty();
            if (!seen)
                QThread::usleep(200);
        }
        QVERIFY2(seen, "the temporary file never appeared");
        QVERIFY(temporaryFilesIn(dir.path())
                    .front()
                    .endsWith(QLatin1String("/.out.glb.rigscope-") + temporaryFilesIn(dir.path()).front().right(6)));
        QCOMPARE(::kill(pid_t(process.processId()), signal), 0);
        QVERIFY(process.waitForFinished(60000));
        QCOMPARE(process.exitStatus(), QProcess::NormalExit);
        QCOMPARE(process.exitCode(), 1);
        QVERIFY(temporaryFilesIn(dir.path()).isEmpty());
        QCOMPARE(snapshot(dir.path()), before); // out.glb absent, or the old bytes
    }

    void aClosedPipeEndsTheRunQuietly()
    {
        // `rigscope-cli info --json DIR | head -c 1`: the reader goes away; the writer ends with 1, no message.
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("many")));
        for (int i = 0; i < 100; ++i)
            QVERIFY(QFile::copy(samplePath(), dir.filePath(QStringLiteral("many/c%1.glb").arg(i))));
        QProcess shell;
        shell.start(QStringLiteral("bash"), {QStringLiteral("-c"),
                                             QStringLiteral("\"$0\" info --json --jobs 1 \"$1\" 2>\"$2\" | head -c 1 "
                                                            ">/dev/null; echo \"${PIPESTATUS[0]}\""),
                                             QStringLiteral(RIGSCOPE_CLI), dir.filePath(QStringLiteral("many")),
                                             dir.filePath(QStringLiteral("err"))});
        QVERIFY(shell.waitForFinished(120000));
        QCOMPARE(shell.readAllStandardOutput().trimmed(), QByteArray("1"));
        QCOMPARE(readAll(dir.filePath(QStringLiteral("err"))), QByteArray());
    }
};

QTEST_GUILESS_MAIN(TestCliOutputs)
#include "test_cli_outputs.moc"
