// rigscope-cli as a program on what issue 12 found: files of the malformed corpus (tests/core/io/malformed),
// every write on a full disk and into a read-only folder (exit 1, the system's reason, the old file intact,
// nothing else left behind), and a full standard output. Exit codes and the words of the one stderr line
// are asserted.
#include "tests/core/io/small_tmpfs.h"
#include "tests/core/io/file_checks.h"
#include "tests/support/test_support.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <sys/stat.h>
#include <unistd.h>

using namespace rigscope::test;

namespace {

// Runs `program arguments` with stdout going to `stdoutFile` (empty: captured and dropped).
CliRun runProgram(const QString& program, const QStringList& arguments, const QString& stdoutFile = {})
{
    QProcess process;
    process.setProgram(program);
    process.setArguments(arguments);
    process.setStandardInputFile(QProcess::nullDevice());
    if (!stdoutFile.isEmpty())
        process.setStandardOutputFile(stdoutFile);
    process.start();
    CliRun run;
    run.finished = process.waitForFinished(120000) && process.exitStatus() == QProcess::NormalExit;
    run.exitCode = process.exitCode();
    run.out = process.readAllStandardOutput();
    run.err = process.readAllStandardError();
    return run;
}

// Fills the disk behind `folder` until nothing more fits.
void fillDisk(const QString& folder)
{
    QFile filler(QDir(folder).filePath(QStringLiteral("filler")));
    if (!filler.open(QIODevice::WriteOnly | QIODevice::Unbuffered))
        return;
    const QByteArray block(4096, 'f');
    while (filler.write(block) == block.size()) {
    }
    for (int bytes = 512; bytes > 0; bytes /= 2)
        while (filler.write(block.constData(), bytes) == bytes) {
        }
}

// The three writing commands; the output path is appended (its extension matters).
void addWriteRows()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("outName");
    const QString sample = samplePath();
    QTest::newRow("map --export-profile")
        << QStringList{QStringLiteral("map"), sample, QStringLiteral("--export-profile")} << "profile.json";
    QTest::newRow("map --write-extras") << QStringList{QStringLiteral("map"), sample, QStringLiteral("--write-extras")}
                                        << "extras.glb";
    QTest::newRow("optimize -o") << QStringList{QStringLiteral("optimize"), sample, QStringLiteral("-o")}
                                 << "optimized.gltf";
}

// "setpriv ... as nobody" when running as root and it works here; empty otherwise.
QStringList asNobody()
{
    if (::geteuid() != 0)
        return {};
    const QStringList prefix{QStringLiteral("--reuid=65534"), QStringLiteral("--regid=65534"),
                             QStringLiteral("--clear-groups"), QStringLiteral(RIGSCOPE_CLI)};
    const CliRun probe = runProgram(QStringLiteral("setpriv"), prefix + QStringList{QStringLiteral("--version")});
    return probe.finished && probe.exitCode == 0 ? prefix : QStringList{};
}

} // namespace

class TestCliRobustness : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void malformedFilesAreRefusedWithTheReason_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QString>("words");
        QTest::newRow("shared accessor without bufferView")
            << "shared_virtual_accessor.gltf"
            << "accessors[1]: accessors without a bufferView, counted at every use";
        QTest::newRow("URI with a NUL") << "uri_with_nul.gltf"
                                        << "buffers[0].uri: uri 'pay\\x00load.bin' decodes to a control byte";
        QTest::newRow("bad base64") << "bad_base64.gltf"
                                    << "buffers[0]: data URI has a character that is not base64";
        QTest::newRow("tinygltf refusal named") << "accessor_without_component_type.gltf"
                                                << "accessors[0]: ";
        QTest::newRow("not JSON") << "invalid_json.gltf"
                                  << "JSON: not valid JSON at line 3, column 14";
        QTest::newRow("external buffer absent") << "external_buffer.gltf"
                                                << "buffers[0]: uri 'payload.bin' does not exist";
        QTest::newRow("view past the BIN chunk") << "glb_view_past_bin.glb"
                                                 << "bufferViews[1]: range";
        QTest::newRow("translation beyond float") << "translation_beyond_float.gltf"
                                                  << "nodes[0].translation[0]: value 1e+39";
        QTest::newRow("number beyond a double") << "number_beyond_double.gltf"
                                                << "nodes[0].translation[1]: number 1e400 out of range";
        QTest::newRow("VRM node wrapping at 2^32")
            << "vrm1_node_wraps_to_valid.gltf"
            << "extensions.VRMC_vrm.humanoid.humanBones.hips.node: node 4294967296 is not in the file";
    }

    void malformedFilesAreRefusedWithTheReason()
    {
        QFETCH(QString, name);
        QFETCH(QString, words);
        for (const QString& command : {QStringLiteral("info"), QStringLiteral("optimize")}) {
            const CliRun run = runCli({command, corpusFile(name)});
            QVERIFY(run.finished);
            QCOMPARE(run.exitCode, 3);
            const QString err = QString::fromUtf8(run.err);
            QCOMPARE(err.count(QLatin1Char('\n')), 1);
            QVERIFY2(err.startsWith(QStringLiteral("rigscope-cli: ") + corpusFile(name) + QStringLiteral(": ")),
                     qPrintable(err));
            QVERIFY2(err.contains(words), qPrintable(err));
            QVERIFY2(err.size() < 400, qPrintable(err.left(400)));
            QVERIFY(run.out.isEmpty());
        }
    }

    void glbBufferShorterThanBinOpensWithAWarning()
    {
        const CliRun run =
            runCli({QStringLiteral("info"), corpusFile(QStringLiteral("glb_buffer_shorter_than_bin.glb"))});
        QVERIFY(run.finished);
        QCOMPARE(run.exitCode, 0);
        QVERIFY2(run.out.contains("BUFFER_VIEW_TOO_LONG"), run.out.constData());
    }

    void sceneWithoutPropertiesSurvivesARoundTrip()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("out.gltf"));
        const CliRun written =
            runCli({QStringLiteral("optimize"), corpusFile(QStringLiteral("scene_without_properties.gltf")),
                    QStringLiteral("-o"), out});
        QCOMPARE(written.exitCode, 0);
        QVERIFY(!readAll(out).contains("null"));
        const CliRun again = runCli({QStringLiteral("info"), out});
        QVERIFY2(again.exitCode == 0, again.err.constData());
    }

    void aFullStandardOutputIsAnError_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::newRow("info") << QStringList{QStringLiteral("info"), samplePath()};
        QTest::newRow("info --json") << QStringList{QStringLiteral("info"), samplePath(), QStringLiteral("--json")};
        QTest::newRow("--help") << QStringList{QStringLiteral("--help")};
    }

    void aFullStandardOutputIsAnError()
    {
        QFETCH(QStringList, arguments);
        if (!QFile::exists(QStringLiteral("/dev/full")))
            QSKIP("no /dev/full here");
        const CliRun run = runProgram(QStringLiteral(RIGSCOPE_CLI), arguments, QStringLiteral("/dev/full"));
        QVERIFY(run.finished);
        QCOMPARE(run.exitCode, 1);
        QCOMPARE(QString::fromUtf8(run.err),
                 QStringLiteral("rigscope-cli: cannot write to standard output: No space left on device\n"));
    }

    void everyWriteOnAFullDiskFailsAndKeepsTheOldFile_data() { addWriteRows(); }

    void everyWriteOnAFullDiskFailsAndKeepsTheOldFile()
    {
        QFETCH(QStringList, arguments);
        QFETCH(QString, outName);
        SmallTmpfs disk(QStringLiteral("256k"));
        if (!disk.mounted())
            QSKIP("cannot mount a tmpfs here (needs root or CAP_SYS_ADMIN)");
        const QString out = disk.filePath(outName);
        QVERIFY(writeFile(out, "a good file the user keeps"));
        fillDisk(disk.path());
        const QStringList before = entries(disk.path());
        const CliRun run = runCli(arguments + QStringList{out});
        QVERIFY(run.finished);
        QCOMPARE(run.exitCode, 1);
        const QString err = QString::fromUtf8(run.err);
        QCOMPARE(err, QStringLiteral("rigscope-cli: %1: cannot write: No space left on device\n").arg(out));
        QCOMPARE(readAll(out), QByteArray("a good file the user keeps"));
        QCOMPARE(entries(disk.path()), before);
    }

    void everyWriteIntoAReadOnlyFolderFails_data() { addWriteRows(); }

    void everyWriteIntoAReadOnlyFolderFails()
    {
        QFETCH(QStringList, arguments);
        QFETCH(QString, outName);
        const QStringList nobody = asNobody();
        if (::geteuid() == 0 && nobody.isEmpty())
            QSKIP("running as root and cannot run the CLI as 'nobody' (setpriv): permissions would not apply");
        QTemporaryDir dir;
        // Readable by 'nobody': the input and the folder that holds the output.
        QCOMPARE(::chmod(dir.path().toLocal8Bit().constData(), 0755), 0);
        const QString input = dir.filePath(QStringLiteral("input.glb"));
        QVERIFY(QFile::copy(samplePath(), input));
        QCOMPARE(::chmod(input.toLocal8Bit().constData(), 0644), 0);
        QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("readonly")));
        const QString folder = dir.filePath(QStringLiteral("readonly"));
        const QString out = QDir(folder).filePath(outName);
        QVERIFY(writeFile(out, "a good file the user keeps"));
        QCOMPARE(::chmod(folder.toLocal8Bit().constData(), 0555), 0);
        QStringList withInput = arguments;
        withInput[1] = input;
        const CliRun run = nobody.isEmpty()
                               ? runCli(withInput + QStringList{out})
                               : runProgram(QStringLiteral("setpriv"), nobody + withInput + QStringList{out});
        ::chmod(folder.toLocal8Bit().constData(), 0755);
        QVERIFY(run.finished);
        QCOMPARE(run.exitCode, 1);
        QCOMPARE(QString::fromUtf8(run.err),
                 QStringLiteral("rigscope-cli: %1: cannot write: Permission denied\n").arg(out));
        QCOMPARE(readAll(out), QByteArray("a good file the user keeps"));
        QCOMPARE(entries(folder), QStringList{outName});
    }
};

QTEST_GUILESS_MAIN(TestCliRobustness)
#include "test_cli_robustness.moc"
