// rigscope-cli batch runs as a program: JSON Lines in input order, a broken file reported in its own line
// while the rest still run, the worst exit code, --output-dir naming, usage errors, and the progress bar
// only on a terminal.
#include "tests/core/io/io_fixtures.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace rigscope::test;

namespace {

// Parses JSON Lines: every line must be one JSON object.
QList<QJsonObject> parseLines(const QByteArray& out)
{
    QList<QJsonObject> objects;
    for (const QByteArray& line : out.split('\n')) {
        if (line.isEmpty())
            continue;
        QJsonParseError error;
        const QJsonDocument document = QJsonDocument::fromJson(line, &error);
        if (error.error != QJsonParseError::NoError || !document.isObject()) {
            qWarning("not a JSON object line: %s", line.constData());
            return {};
        }
        objects.append(document.object());
    }
    return objects;
}

int lineCount(const QByteArray& text)
{
    return int(text.count('\n'));
}

} // namespace

class TestCliBatch : public QObject {
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_assets; // a.glb, broken.glb, notes.txt, sub/b.gltf
    QString m_good;   // good.glb and other/good.glb (same name in two folders)

    QString path(const QString& relative) const { return m_dir.filePath(relative); }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_assets = path(QStringLiteral("assets"));
        QVERIFY(writeFile(m_assets + QStringLiteral("/a.glb"), fixtureGlb()));
        QVERIFY(writeFile(m_assets + QStringLiteral("/broken.glb"), QByteArrayLiteral("glTF not really")));
        QVERIFY(writeFile(m_assets + QStringLiteral("/notes.txt"), QByteArrayLiteral("not a model")));
        QVERIFY(writeFile(m_assets + QStringLiteral("/sub/b.gltf"), fixtureGltf()));
        m_good = path(QStringLiteral("good"));
        QVERIFY(writeFile(m_good + QStringLiteral("/good.glb"), fixtureGlb()));
        QVERIFY(writeFile(m_good + QStringLiteral("/other/good.glb"), fixtureGlb()));
        QVERIFY(QDir().mkpath(path(QStringLiteral("empty"))));
    }

    void jsonLinesWithBrokenFileInTheMiddle_data()
    {
        QTest::addColumn<QString>("command");
        for (const char* command : {"info", "map", "bounds", "optimize"})
            QTest::newRow(command) << QString::fromLatin1(command);
    }
    void jsonLinesWithBrokenFileInTheMiddle()
    {
        QFETCH(QString, command);
        const CliRun run =
            runCli({command, QStringLiteral("--json"), QStringLiteral("--jobs"), QStringLiteral("2"), m_assets});
        QVERIFY(run.finished);
        QCOMPARE(run.exitCode, 3); // the worst of 0, 3, 0
        const QList<QJsonObject> lines = parseLines(run.out);
        QCOMPARE(lines.size(), 3); // notes.txt is not a model: not run
        QCOMPARE(lines[0][QStringLiteral("file")].toString(), m_assets + QStringLiteral("/a.glb"));
        QCOMPARE(lines[1][QStringLiteral("file")].toString(), m_assets + QStringLiteral("/broken.glb"));
        QCOMPARE(lines[2][QStringLiteral("file")].toString(), m_assets + QStringLiteral("/sub/b.gltf"));
        QVERIFY(!lines[0].contains(QStringLiteral("error")));
        QVERIFY(!lines[2].contains(QStringLiteral("error")));
        QCOMPARE(lines[1][QStringLiteral("exitCode")].toInt(), 3);
        const QString message = lines[1][QStringLiteral("error")].toString();
        QVERIFY2(message.startsWith(m_assets + QStringLiteral("/broken.glb: ")), qPrintable(message));
        QVERIFY2(!message.contains(QLatin1String("rigscope-cli:")), qPrintable(message));
        // The same failure as one line on stderr, and nothing else there (no progress bar: it is a pipe).
        QCOMPARE(lineCount(run.err), 1);
        QVERIFY2(run.err.startsWith("rigscope-cli: ") && run.err.contains("broken.glb"), run.err.constData());
        QVERIFY(!run.err.contains('\r'));
    }

    void allGoodFilesExitZeroWithoutStderr()
    {
        const CliRun run = runCli({QStringLiteral("info"), QStringLiteral("--json"), m_good});
        QVERIFY(run.finished);
        QCOMPARE(run.exitCode, 0);
        QVERIFY2(run.err.isEmpty(), run.err.constData()); // piped: no progress bar
        const QList<QJsonObject> lines = parseLines(run.out);
        QCOMPARE(lines.size(), 2);
        QCOMPARE(lines[0][QStringLiteral("file")].toString(), m_good + QStringLiteral("/good.glb"));
        QCOMPARE(lines[1][QStringLiteral("file")].toString(), m_good + QStringLiteral("/other/good.glb"));
        QCOMPARE(lines[0][QStringLiteral("nodes")].toArray().size(), 7);
    }

    void orderDoesNotDependOnJobs()
    {
        const QStringList files{m_assets, m_good, m_assets + QStringLiteral("/a.glb")};
        const CliRun serial =
            runCli(QStringList{QStringLiteral("bounds"), QStringLiteral("--jobs"), QStringLiteral("1")} + files);
        const CliRun parallel =
            runCli(QStringList{QStringLiteral("bounds"), QStringLiteral("--jobs"), QStringLiteral("4")} + files);
        QCOMPARE(serial.exitCode, 3);
        QCOMPARE(parallel.exitCode, 3);
        QVERIFY(!serial.out.isEmpty());
        QCOMPARE(parallel.out, serial.out);
        QCOMPARE(parallel.err, serial.err);
    }

    void textOutputOfEachFileInInputOrder()
    {
        const QString a = m_assets + QStringLiteral("/a.glb");
        const QString b = m_good + QStringLiteral("/good.glb");
        const CliRun run = runCli({QStringLiteral("info"), b, a});
        QCOMPARE(run.exitCode, 0);
        const QString out = QString::fromUtf8(run.out);
        QVERIFY(out.startsWith(b + QLatin1Char('\n')));
        QVERIFY(out.indexOf(QLatin1Char('\n') + a + QLatin1Char('\n')) > 0);
    }

    void oneFileRunsAsBefore()
    {
        // A single file keeps the single-run output: one indented JSON document, not a JSON line.
        const CliRun run =
            runCli({QStringLiteral("info"), QStringLiteral("--json"), m_good + QStringLiteral("/good.glb")});
        QCOMPARE(run.exitCode, 0);
        QVERIFY(lineCount(run.out) > 1);
        QVERIFY(QJsonDocument::fromJson(run.out).isObject());
    }

    void folderWithoutModelsIsAnInputError()
    {
        const CliRun run =
            runCli({QStringLiteral("info"), QStringLiteral("--json"), path(QStringLiteral("empty")), m_good});
        QCOMPARE(run.exitCode, 3);
        const QList<QJsonObject> lines = parseLines(run.out);
        QCOMPARE(lines.size(), 3);
        QCOMPARE(lines[0][QStringLiteral("file")].toString(), path(QStringLiteral("empty")));
        QVERIFY(lines[0][QStringLiteral("error")].toString().contains(QLatin1String("no .gltf or .glb file")));
    }

    void optimizeWritesUnderOutputDirWithInputNames()
    {
        const QString out = path(QStringLiteral("optimized"));
        const CliRun run = runCli({QStringLiteral("optimize"), QStringLiteral("--output-dir"), out, m_assets});
        QCOMPARE(run.exitCode, 3); // broken.glb
        QVERIFY(QFileInfo(out + QStringLiteral("/a.glb")).isFile());
        QVERIFY(QFileInfo(out + QStringLiteral("/sub/b.gltf")).isFile());
        QVERIFY(!QFileInfo::exists(out + QStringLiteral("/broken.glb")));
        // What was written is a valid character again.
        const CliRun check = runCli({QStringLiteral("info"), out});
        QCOMPARE(check.exitCode, 0);
        QCOMPARE(QDir(out).entryList(QDir::Files | QDir::NoDotAndDotDot), QStringList{QStringLiteral("a.glb")});
    }

    void optimizeWithoutOutputDirWritesNothing()
    {
        // Statistics only: no copy in the working directory nor beside the inputs.
        const QString cwd = path(QStringLiteral("cwd"));
        QVERIFY(QDir().mkpath(cwd));
        QProcess process;
        process.setWorkingDirectory(cwd);
        process.start(QStringLiteral(RIGSCOPE_CLI), {QStringLiteral("optimize"), QStringLiteral("--json"), m_good});
        QVERIFY(process.waitForFinished(60000));
        QCOMPARE(process.exitCode(), 0);
        QCOMPARE(parseLines(process.readAllStandardOutput()).size(), 2);
        QCOMPARE(QDir(cwd).entryList(QDir::AllEntries | QDir::NoDotAndDotDot), QStringList());
        QCOMPARE(QDir(m_good).entryList(QDir::AllEntries | QDir::NoDotAndDotDot),
                 (QStringList{QStringLiteral("good.glb"), QStringLiteral("other")}));
    }

    void mapOutputsTakeTheGivenExtensions()
    {
        const QString out = path(QStringLiteral("mapped"));
        const CliRun run = runCli({QStringLiteral("map"), m_good, QStringLiteral("--output-dir"), out,
                                   QStringLiteral("--export-profile"), QStringLiteral(".json"),
                                   QStringLiteral("--write-extras=.glb")});
        QCOMPARE(run.exitCode, 0);
        for (const char* name : {"good.json", "good.glb", "other/good.json", "other/good.glb"})
            QVERIFY2(QFileInfo(out + QLatin1Char('/') + QLatin1String(name)).isFile(), name);
        QFile profile(out + QStringLiteral("/other/good.json"));
        QVERIFY(profile.open(QIODevice::ReadOnly));
        QVERIFY(QJsonDocument::fromJson(profile.readAll()).isObject());
    }

    void writeFailureAndInvalidInputGiveTheWorst()
    {
        // --output-dir names a regular file: no folder can be made there, so every write fails (exit 1).
        const QString blocker = path(QStringLiteral("blocker"));
        QVERIFY(writeFile(blocker, QByteArrayLiteral("x")));
        const CliRun writeOnly = runCli({QStringLiteral("optimize"), QStringLiteral("--output-dir"), blocker, m_good});
        QCOMPARE(writeOnly.exitCode, 1);
        QCOMPARE(lineCount(writeOnly.err), 2);
        const CliRun both = runCli({QStringLiteral("optimize"), QStringLiteral("--output-dir"), blocker, m_assets});
        QCOMPARE(both.exitCode, 3);
        QCOMPARE(lineCount(both.err), 3);
    }

    void usageErrors_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QString>("problem");
        const QString a = QStringLiteral("A");
        const QString out = QStringLiteral("OUT");
        QTest::newRow("outputs without --output-dir")
            << QStringList{QStringLiteral("map"), QStringLiteral("--export-profile"), QStringLiteral("p.json"), a, a}
            << QStringLiteral("--output-dir");
        QTest::newRow("info writes nothing")
            << QStringList{QStringLiteral("info"), QStringLiteral("--output-dir"), out, a, a}
            << QStringLiteral("writes no files");
        QTest::newRow("map without an output option")
            << QStringList{QStringLiteral("map"), QStringLiteral("--output-dir"), out, a, a}
            << QStringLiteral("needs an output option");
        QTest::newRow("jobs zero") << QStringList{QStringLiteral("info"), QStringLiteral("--jobs"), QStringLiteral("0"),
                                                  a}
                                   << QStringLiteral("--jobs '0'");
        QTest::newRow("jobs not a number")
            << QStringList{QStringLiteral("info"), QStringLiteral("--jobs=many"), a} << QStringLiteral("--jobs 'many'");
        QTest::newRow("jobs without value") << QStringList{QStringLiteral("info"), a, QStringLiteral("--jobs")}
                                            << QStringLiteral("--jobs needs a value");
        QTest::newRow("unknown option") << QStringList{QStringLiteral("bounds"), QStringLiteral("--bogus"), a, a}
                                        << QStringLiteral("unknown option 'bogus'");
        QTest::newRow("extension missing") << QStringList{QStringLiteral("map"),
                                                          QStringLiteral("--output-dir"),
                                                          out,
                                                          QStringLiteral("--export-profile"),
                                                          QStringLiteral("profile"),
                                                          a}
                                           << QStringLiteral("has no extension");
        QTest::newRow("two inputs write one output")
            << QStringList{QStringLiteral("optimize"), QStringLiteral("--output-dir"), out, QStringLiteral("GOOD"),
                           QStringLiteral("OTHER")}
            << QStringLiteral("would both write");
        QTest::newRow("output over its input")
            << QStringList{QStringLiteral("optimize"), QStringLiteral("--output-dir"), QStringLiteral("GOODDIR"),
                           QStringLiteral("GOOD"), QStringLiteral("A")}
            << QStringLiteral("refusing to write: it is the input");
    }
    void usageErrors()
    {
        QFETCH(QStringList, arguments);
        QFETCH(QString, problem);
        const QString out = path(QStringLiteral("usage-out"));
        arguments.replaceInStrings(QStringLiteral("GOODDIR"), m_good);
        arguments.replaceInStrings(QStringLiteral("GOOD"), m_good + QStringLiteral("/good.glb"));
        arguments.replaceInStrings(QStringLiteral("OTHER"), m_good + QStringLiteral("/other/good.glb"));
        arguments.replaceInStrings(QRegularExpression(QStringLiteral("^A$")), m_assets + QStringLiteral("/a.glb"));
        arguments.replaceInStrings(QRegularExpression(QStringLiteral("^OUT$")), out);
        const CliRun run = runCli(arguments);
        QVERIFY(run.finished);
        QCOMPARE(run.exitCode, 2);
        QVERIFY(run.out.isEmpty());
        QCOMPARE(lineCount(run.err), 1);
        QVERIFY2(run.err.startsWith("rigscope-cli: ") && QString::fromUtf8(run.err).contains(problem),
                 run.err.constData());
        QVERIFY(!QFileInfo::exists(out)); // nothing created before the plan is known to be valid
    }

    void usageErrorOfTheCommandIsReportedOnce()
    {
        // Refused by the command itself for every file: one stderr line, but a JSON line per file.
        const CliRun run = runCli({QStringLiteral("bounds"), QStringLiteral("--json"), QStringLiteral("--samples"),
                                   QStringLiteral("3"), m_good});
        QCOMPARE(run.exitCode, 2);
        QCOMPARE(lineCount(run.err), 1);
        QVERIFY2(run.err.contains("need --clip"), run.err.constData());
        const QList<QJsonObject> lines = parseLines(run.out);
        QCOMPARE(lines.size(), 2);
        QCOMPARE(lines[1][QStringLiteral("exitCode")].toInt(), 2);
    }

    void helpListsTheBatchOptions()
    {
        const CliRun run = runCli({QStringLiteral("optimize"), QStringLiteral("--help")});
        QCOMPARE(run.exitCode, 0);
        for (const char* option : {"--jobs <N>", "--output-dir <DIR>", "--sample", "-o, --output"})
            QVERIFY2(run.out.contains(option), option);
    }

    void sampleIsFoundBesideTheBuiltExecutable()
    {
        const CliRun run = runCli({QStringLiteral("info"), QStringLiteral("--sample"), QStringLiteral("--json")});
        QCOMPARE(run.exitCode, 0);
        const QJsonObject object = QJsonDocument::fromJson(run.out).object();
        QVERIFY(object[QStringLiteral("file")].toString().endsWith(QLatin1String("/rigscope_sample.glb")));
        QVERIFY(!object[QStringLiteral("skins")].toArray().isEmpty());
    }

    void installedCliFindsItsSampleFromAnyPrefix()
    {
        // Install the CLI component, then move the whole prefix: the sample must still be found, because
        // the lookup is relative to the executable, not a path compiled in.
        const QString prefix = path(QStringLiteral("any prefix"));
        QProcess install;
        install.start(QStringLiteral(RIGSCOPE_CMAKE_COMMAND),
                      {QStringLiteral("--install"), QStringLiteral(RIGSCOPE_BINARY_DIR), QStringLiteral("--prefix"),
                       prefix, QStringLiteral("--component"), QStringLiteral("cli")});
        QVERIFY(install.waitForFinished(120000));
        QVERIFY2(install.exitCode() == 0, install.readAllStandardError().constData());
        const QString moved = path(QStringLiteral("moved prefix"));
        QVERIFY(QDir().rename(prefix, moved));
        for (const char* page : {"share/man/man1/rigscope-cli.1.gz", "share/doc/rigscope-cli/copyright"})
            QVERIFY2(QFileInfo(moved + QLatin1Char('/') + QLatin1String(page)).isFile(), page);

        QProcess cli;
        cli.start(moved + QStringLiteral("/bin/rigscope-cli"), {QStringLiteral("info"), QStringLiteral("--sample")});
        QVERIFY(cli.waitForFinished(60000));
        QCOMPARE(cli.exitCode(), 0);
        const QString firstLine = QString::fromUtf8(cli.readAllStandardOutput()).section(QLatin1Char('\n'), 0, 0);
        QCOMPARE(firstLine, moved + QStringLiteral("/share/rigscope/rigscope_sample.glb"));

        // Without the installed sample it says so in one line (exit 3), instead of finding another copy.
        QVERIFY(QFile::remove(moved + QStringLiteral("/share/rigscope/rigscope_sample.glb")));
        cli.start(moved + QStringLiteral("/bin/rigscope-cli"), {QStringLiteral("info"), QStringLiteral("--sample")});
        QVERIFY(cli.waitForFinished(60000));
        QCOMPARE(cli.exitCode(), 3);
        const QByteArray err = cli.readAllStandardError();
        QVERIFY2(err.startsWith("rigscope-cli: info: no sample character installed") && err.count('\n') == 1,
                 err.constData());
    }

    void progressBarOnlyOnATerminal()
    {
        // util-linux's script(1) gives the program a terminal; without it this case cannot be set up.
        const QString script = QStandardPaths::findExecutable(QStringLiteral("script"));
        if (script.isEmpty())
            QSKIP("script(1) not available to provide a terminal");
        QProcess process;
        const QString command =
            QStringLiteral("'%1' info --jobs 1 '%2' >/dev/null").arg(QStringLiteral(RIGSCOPE_CLI), m_good);
        process.start(script, {QStringLiteral("-qec"), command, QStringLiteral("/dev/null")});
        QVERIFY(process.waitForFinished(60000));
        const QByteArray terminal = process.readAllStandardOutput();
        QVERIFY2(terminal.contains("\r[") && terminal.contains("2/2 files"), terminal.constData());
        QVERIFY(terminal.contains("\r\033[K")); // the bar is cleared at the end
    }
};

QTEST_GUILESS_MAIN(TestCliBatch)
#include "test_cli_batch.moc"
