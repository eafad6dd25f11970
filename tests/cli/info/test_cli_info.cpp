// rigscope-cli info as a program: exit codes, the JSON fields, the human summary and one-line errors.
#include "tests/core/io/io_fixtures.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

using namespace rigscope::test;

namespace {

QJsonObject parseJson(const CliRun& run)
{
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(run.out, &error);
    if (error.error != QJsonParseError::NoError)
        qWarning("not JSON: %s", run.out.constData());
    return doc.object();
}

// stderr is exactly one line "rigscope-cli: ..." that contains `file` and `problem`.
void checkErrorLine(const CliRun& run, const QString& file, const QString& problem)
{
    const QString err = QString::fromUtf8(run.err);
    QVERIFY2(err.endsWith(QLatin1Char('\n')) && err.count(QLatin1Char('\n')) == 1, qPrintable(err));
    QVERIFY2(err.startsWith(QLatin1String("rigscope-cli: ")), qPrintable(err));
    QVERIFY2(err.contains(file), qPrintable(err));
    QVERIFY2(err.contains(problem), qPrintable(err));
    QVERIFY(run.out.isEmpty());
}

} // namespace

class TestCliInfo : public QObject {
    Q_OBJECT

private:
    QTemporaryDir m_dir;

    QString fixture(const QString& name, const FixtureSpec& spec = {})
    {
        const QString path = m_dir.filePath(name);
        if (!writeFile(path, fixtureGlb(spec)))
            qFatal("cannot write %s", qPrintable(path));
        return path;
    }

private Q_SLOTS:
    void jsonDescribesTheFile()
    {
        const QString path = fixture(QStringLiteral("rig.glb"));
        const CliRun run = runCli({QStringLiteral("info"), path, QStringLiteral("--json")});
        QVERIFY(run.finished);
        QCOMPARE(run.exitCode, 0);
        QVERIFY(run.err.isEmpty());
        const QJsonObject o = parseJson(run);
        QCOMPARE(o[QStringLiteral("file")].toString(), path);

        const QJsonArray nodes = o[QStringLiteral("nodes")].toArray();
        QCOMPARE(nodes.size(), 7);
        QCOMPARE(nodes[2].toObject(), (QJsonObject{{QStringLiteral("index"), 2},
                                                   {QStringLiteral("name"), QStringLiteral("spine")},
                                                   {QStringLiteral("parent"), 1}}));
        QCOMPARE(nodes[0].toObject()[QStringLiteral("parent")].toInt(), -1);

        const QJsonArray skins = o[QStringLiteral("skins")].toArray();
        QCOMPARE(skins.size(), 1);
        QCOMPARE(skins[0].toObject()[QStringLiteral("name")].toString(), QStringLiteral("rig"));
        QCOMPARE(skins[0].toObject()[QStringLiteral("joints")].toArray(), (QJsonArray{1, 2, 3, 4, 5}));
        QCOMPARE(skins[0].toObject()[QStringLiteral("skeleton")].toInt(), 1);

        const QJsonArray meshes = o[QStringLiteral("meshes")].toArray();
        QCOMPARE(meshes.size(), 1);
        QCOMPARE(meshes[0].toObject()[QStringLiteral("name")].toString(), QStringLiteral("body"));
        const QJsonObject prim = meshes[0].toObject()[QStringLiteral("primitives")].toArray()[0].toObject();
        QCOMPARE(prim, (QJsonObject{{QStringLiteral("vertices"), 4},
                                    {QStringLiteral("triangles"), 2},
                                    {QStringLiteral("influences"), 4}}));

        const QJsonArray clips = o[QStringLiteral("clips")].toArray();
        QCOMPARE(clips.size(), 1);
        QCOMPARE(clips[0].toObject(), (QJsonObject{{QStringLiteral("name"), QStringLiteral("walk")},
                                                   {QStringLiteral("duration"), 1.0},
                                                   {QStringLiteral("channels"), 2},
                                                   {QStringLiteral("keys"), 5}}));
        QCOMPARE(o[QStringLiteral("warnings")].toArray(), QJsonArray());
    }

    void warningsAndEightInfluences()
    {
        FixtureSpec spec;
        spec.eightInfluences = true;
        spec.secondMesh = true;
        const CliRun run =
            runCli({QStringLiteral("info"), QStringLiteral("--json"), fixture(QStringLiteral("eight.glb"), spec)});
        QCOMPARE(run.exitCode, 0);
        const QJsonObject o = parseJson(run);
        QCOMPARE(o[QStringLiteral("skins")].toArray().size(), 2);
        QCOMPARE(o[QStringLiteral("meshes")].toArray().size(), 2);
        QCOMPARE(o[QStringLiteral("meshes")].toArray()[1].toObject()[QStringLiteral("primitives")].toArray().size(), 2);
        QCOMPARE(o[QStringLiteral("meshes")]
                     .toArray()[0]
                     .toObject()[QStringLiteral("primitives")]
                     .toArray()[0]
                     .toObject()[QStringLiteral("influences")]
                     .toInt(),
                 8);
        const QJsonArray warnings = o[QStringLiteral("warnings")].toArray();
        QCOMPARE(warnings.size(), 1);
        QVERIFY(warnings[0].toString().contains(QLatin1String("more than 4 influences")));
    }

    void humanSummary()
    {
        FixtureSpec spec;
        spec.eightInfluences = true;
        const CliRun run = runCli({QStringLiteral("info"), fixture(QStringLiteral("summary.glb"), spec)});
        QCOMPARE(run.exitCode, 0);
        const QString out = QString::fromUtf8(run.out);
        QVERIFY2(out.contains(QLatin1String("nodes:  7")), qPrintable(out));
        QVERIFY(out.contains(QLatin1String("rig: 5 joints, skeleton 'hips'")));
        QVERIFY(out.contains(QLatin1String("body: 1 primitive(s), 4 vertices, 2 triangles, 8 influences per vertex")));
        QVERIFY(out.contains(QLatin1String("walk: 1.000 s, 2 channels, 5 keys")));
        QVERIFY(out.contains(QLatin1String("kept the 4 largest")));
    }

    void help()
    {
        const CliRun run = runCli({QStringLiteral("info"), QStringLiteral("--help")});
        QCOMPARE(run.exitCode, 0);
        QVERIFY(run.out.startsWith("Usage: rigscope-cli info"));
        QVERIFY(run.out.contains("--json"));
    }

    void badUsage_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QString>("problem");
        QTest::newRow("no file") << QStringList{QStringLiteral("info")} << "missing FILE";
        QTest::newRow("unknown option") << QStringList{QStringLiteral("info"), QStringLiteral("--bogus"),
                                                       QStringLiteral("a.glb")}
                                        << "bogus";
    }

    void badUsage()
    {
        QFETCH(QStringList, arguments);
        QFETCH(QString, problem);
        const CliRun run = runCli(arguments);
        QVERIFY(run.finished);
        QCOMPARE(run.exitCode, 2);
        checkErrorLine(run, QStringLiteral("info"), problem);
    }

    void invalidInput_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<QString>("problem");
        QTest::newRow("empty file") << "empty.glb" << QByteArray() << "file is empty";
        QTest::newRow("not glTF") << "notes.gltf" << QByteArray("just text") << "not a glTF file";
        QByteArray overlong = fixtureGlb();
        const std::uint32_t jsonLength = *reinterpret_cast<const std::uint32_t*>(overlong.constData() + 12);
        const std::uint32_t binLength = std::uint32_t(overlong.size()) - 20 - jsonLength;
        std::memcpy(overlong.data() + 20 + jsonLength, &binLength, 4);
        QTest::newRow("over-long BIN chunk") << "overlong.glb" << overlong << "GLB chunk 1";
        QTest::newRow("deep JSON") << "deep.gltf"
                                   << (QByteArray("{\"asset\":{\"version\":\"2.0\"},\"extras\":") +
                                       QByteArray(20000, '['))
                                   << "nesting deeper";
        QTest::newRow("garbage joint index")
            << "joints.glb"
            << makeGlb(editJson(glbJson(fixtureGlb()),
                                [](QJsonObject& root) {
                                    setJsonPath(root, QStringLiteral("skins/0/joints"), QJsonArray{1});
                                }),
                       glbBin(fixtureGlb()))
            << "skins[0]: inverseBindMatrices accessors[0] has 5 matrices for 1 joints";
    }

    void invalidInput()
    {
        QFETCH(QString, name);
        QFETCH(QByteArray, bytes);
        QFETCH(QString, problem);
        const QString path = m_dir.filePath(name);
        QVERIFY(writeFile(path, bytes));
        for (const QStringList& args : {QStringList{QStringLiteral("info"), path},
                                        QStringList{QStringLiteral("info"), QStringLiteral("--json"), path}}) {
            const CliRun run = runCli(args);
            QVERIFY(run.finished);
            QCOMPARE(run.exitCode, 3);
            checkErrorLine(run, path, problem);
        }
    }

    void missingFile()
    {
        const QString missing = m_dir.filePath(QStringLiteral("absent.glb"));
        CliRun run = runCli({QStringLiteral("info"), missing});
        QCOMPARE(run.exitCode, 3);
        checkErrorLine(run, missing, QStringLiteral("no such file"));
        // A folder is a batch of the characters in it (tests/cli/batch).
    }

    void realCharacters_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("skins");
        QTest::addColumn<int>("joints");
        QTest::addColumn<QStringList>("clips");
        QTest::newRow("Soldier") << "Soldier.glb" << 1 << 49
                                 << QStringList{QStringLiteral("Idle"), QStringLiteral("Run"), QStringLiteral("TPose"),
                                                QStringLiteral("Walk")};
        QTest::newRow("Xbot") << "Xbot.glb" << 1 << 65 << QStringList{QStringLiteral("Armature|mixamo.com|Layer0")};
        QTest::newRow("RobotExpressive") << "RobotExpressive.glb" << 2 << 43
                                         << QStringList{QStringLiteral("Dance"),    QStringLiteral("Death"),
                                                        QStringLiteral("Idle"),     QStringLiteral("Jump"),
                                                        QStringLiteral("No"),       QStringLiteral("Punch"),
                                                        QStringLiteral("Running"),  QStringLiteral("Sitting"),
                                                        QStringLiteral("Standing"), QStringLiteral("ThumbsUp"),
                                                        QStringLiteral("Walking"),  QStringLiteral("WalkJump"),
                                                        QStringLiteral("Wave"),     QStringLiteral("Yes")};
        QTest::newRow("Fox") << "Fox.glb" << 1 << 23 << QStringList{QStringLiteral("Armature|Take 001|BaseLayer")};
    }

    void realCharacters()
    {
        QFETCH(QString, file);
        QFETCH(int, skins);
        QFETCH(int, joints);
        QFETCH(QStringList, clips);
        const QString path = assetPath(file);
        if (path.isEmpty())
            QSKIP("real characters not available (../shared/assets absent)");
        const CliRun run = runCli({QStringLiteral("info"), QStringLiteral("--json"), path});
        QCOMPARE(run.exitCode, 0);
        const QJsonObject o = parseJson(run);
        const QJsonArray skinArray = o[QStringLiteral("skins")].toArray();
        QCOMPARE(skinArray.size(), skins);
        for (const QJsonValue& skin : skinArray)
            QCOMPARE(skin.toObject()[QStringLiteral("joints")].toArray().size(), joints);
        QStringList names;
        for (const QJsonValue& clip : o[QStringLiteral("clips")].toArray())
            names << clip.toObject()[QStringLiteral("name")].toString();
        QCOMPARE(names, clips);
    }

    void bundledSample()
    {
        if (!QFileInfo::exists(samplePath()))
            QSKIP("the bundled sample is not generated yet");
        const CliRun run = runCli({QStringLiteral("info"), QStringLiteral("--json"), samplePath()});
        QCOMPARE(run.exitCode, 0);
        const QJsonObject o = parseJson(run);
        QVERIFY(!o[QStringLiteral("skins")].toArray().isEmpty());
        QVERIFY(o[QStringLiteral("clips")].toArray().size() >= 2);
    }
};

QTEST_GUILESS_MAIN(TestCliInfo)
#include "test_cli_info.moc"
