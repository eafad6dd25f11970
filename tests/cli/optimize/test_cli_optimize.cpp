// rigscope-cli optimize as a program: exit codes, one-line errors, the JSON report and the written file.
#include "core/io/character_import.h"
#include "core/io/gltf_document.h"
#include "tests/core/io/file_checks.h"
#include "tests/core/optimize/optimize_fixtures.h"
#include "tests/support/test_support.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <tiny_gltf.h>

#include <cmath>

using namespace rigscope;

namespace {

// Two clips, "Second" listed first, on two nodes; constant runs so every mode removes something.
bool writeFixture(const QString& path)
{
    test::FixtureBuilder b;
    tinygltf::Model& m = b.model();
    const int root = b.addNode("root");
    const int arm = b.addNode("arm", root, {0, 1, 0});
    m.scenes.resize(1);
    m.scenes[0].nodes = {root};
    m.defaultScene = 0;
    for (const char* name : {"Second", "First"}) {
        std::vector<float> times;
        std::vector<float> translation;
        std::vector<float> rotation;
        for (int k = 0; k < 40; ++k) {
            const float t = float(k) / 20.0f;
            times.push_back(t);
            translation.insert(translation.end(), {0.0f, k < 20 ? 1.0f : 1.0f + 0.002f * float(k - 20), 0.0f});
            const float a = 0.4f * std::sin(2.0f * t);
            rotation.insert(rotation.end(), {0.0f, std::sin(a / 2), 0.0f, std::cos(a / 2)});
        }
        tinygltf::Animation animation;
        animation.name = name;
        const int input = b.addFloats(times, TINYGLTF_TYPE_SCALAR);
        const std::pair<const char*, const std::vector<float>*> tracks[] = {{"translation", &translation},
                                                                            {"rotation", &rotation}};
        for (const auto& [pathName, values] : tracks) {
            tinygltf::AnimationSampler sampler;
            sampler.input = input;
            sampler.output = b.addFloats(*values, values == &rotation ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3);
            animation.samplers.push_back(sampler);
            tinygltf::AnimationChannel channel;
            channel.sampler = int(animation.samplers.size()) - 1;
            channel.target_node = std::string(pathName) == "rotation" ? arm : root;
            channel.target_path = pathName;
            animation.channels.push_back(channel);
        }
        m.animations.push_back(animation);
    }
    return b.writeGlb(path);
}

QJsonObject parseJson(const QByteArray& out)
{
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(out, &error);
    if (error.error != QJsonParseError::NoError)
        qWarning("not JSON: %s", out.constData());
    return doc.object();
}

void verifyOneErrorLine(const test::CliRun& run)
{
    const QByteArray err = run.err.trimmed();
    QVERIFY2(err.startsWith("rigscope-cli: "), err.constData());
    QVERIFY2(!err.contains('\n'), err.constData());
}

const char* const kTrackFields[] = {"node",
                                    "path",
                                    "interpolation",
                                    "keysBefore",
                                    "keysAfter",
                                    "fileKeysAfter",
                                    "removedSameTime",
                                    "removedConstant",
                                    "removedByTolerance",
                                    "bytesBefore",
                                    "bytesAfter",
                                    "maxError"};
const char* const kCountFields[] = {"keysBefore",      "keysAfter",          "fileKeysAfter", "removedSameTime",
                                    "removedConstant", "removedByTolerance", "bytesBefore",   "bytesAfter"};

} // namespace

class TestCliOptimize : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void badUsage_data();
    void badUsage();
    void unreadableInput_data();
    void unreadableInput();
    void unwritableOutput();
    void refusesToOverwriteInput();
    void jsonReport_data();
    void jsonReport();
    void lossyWritesFile();
    void keepsClipWithUntargetedChannel();
    void humanTable();
    void help();

private:
    QTemporaryDir m_dir;
    QString m_fixture;
};

void TestCliOptimize::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_fixture = m_dir.filePath(QStringLiteral("two_clips.glb"));
    QVERIFY(writeFixture(m_fixture));
}

void TestCliOptimize::badUsage_data()
{
    QTest::addColumn<QStringList>("arguments");
    const QString f = QStringLiteral("FIXTURE");
    QTest::newRow("no file") << QStringList{};
    QTest::newRow("unknown option") << QStringList{f, QStringLiteral("--bogus")};
    QTest::newRow("unknown mode") << QStringList{f, QStringLiteral("--mode"), QStringLiteral("fast")};
    QTest::newRow("tolerance with lossless") << QStringList{f, QStringLiteral("--tolerance"), QStringLiteral("0.1")};
    QTest::newRow("rotation tolerance with meep")
        << QStringList{f, QStringLiteral("--mode"), QStringLiteral("meep"), QStringLiteral("--tolerance-rotation"),
                       QStringLiteral("1")};
    QTest::newRow("error distance with lossless")
        << QStringList{f, QStringLiteral("--mode"), QStringLiteral("lossless"), QStringLiteral("--error-distance"),
                       QStringLiteral("1")};
    for (const char* bad : {"-1", "nan", "inf", "abc", ""})
        QTest::newRow(qPrintable(QStringLiteral("tolerance '%1'").arg(QLatin1String(bad))))
            << QStringList{f, QStringLiteral("--mode"), QStringLiteral("lossy"), QStringLiteral("--tolerance"),
                           QString::fromLatin1(bad)};
    QTest::newRow("negative rotation") << QStringList{f, QStringLiteral("--mode"), QStringLiteral("lossy"),
                                                      QStringLiteral("--tolerance-rotation"), QStringLiteral("-2")};
    QTest::newRow("rotation over 180") << QStringList{f, QStringLiteral("--mode"), QStringLiteral("lossy"),
                                                      QStringLiteral("--tolerance-rotation"), QStringLiteral("200")};
    QTest::newRow("zero error distance") << QStringList{f, QStringLiteral("--mode"), QStringLiteral("lossy"),
                                                        QStringLiteral("--error-distance"), QStringLiteral("0")};
    QTest::newRow("NaN error distance") << QStringList{f, QStringLiteral("--mode"), QStringLiteral("lossy"),
                                                       QStringLiteral("--error-distance"), QStringLiteral("nan")};
    QTest::newRow("output suffix") << QStringList{f, QStringLiteral("-o"), QStringLiteral("OUTDIR/out.txt")};
}

void TestCliOptimize::badUsage()
{
    QFETCH(QStringList, arguments);
    arguments.replaceInStrings(QStringLiteral("FIXTURE"), m_fixture);
    arguments.replaceInStrings(QStringLiteral("OUTDIR"), m_dir.path());
    arguments.prepend(QStringLiteral("optimize"));
    const test::CliRun run = test::runCli(arguments);
    QVERIFY(run.finished);
    QCOMPARE(run.exitCode, 2);
    verifyOneErrorLine(run);
    QVERIFY(run.out.isEmpty());
}

void TestCliOptimize::unreadableInput_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<QByteArray>("content");
    QTest::newRow("missing") << QStringLiteral("missing.glb") << QByteArray();
    QTest::newRow("garbage") << QStringLiteral("garbage.glb") << QByteArray("this is not a glb file at all");
    QTest::newRow("bad json") << QStringLiteral("bad.gltf") << QByteArray("{\"asset\": {\"version\": ");
}

void TestCliOptimize::unreadableInput()
{
    QFETCH(QString, name);
    QFETCH(QByteArray, content);
    const QString path = m_dir.filePath(name);
    if (!content.isEmpty())
        QVERIFY(test::writeFile(path, content));
    const test::CliRun run = test::runCli({QStringLiteral("optimize"), path, QStringLiteral("--json")});
    QCOMPARE(run.exitCode, 3);
    verifyOneErrorLine(run);
    QVERIFY2(run.err.contains(name.toUtf8()), run.err.constData());
}

void TestCliOptimize::unwritableOutput()
{
    // The output's folder is a regular file: the write fails after the input was read.
    const QString blocker = m_dir.filePath(QStringLiteral("blocker"));
    QVERIFY(test::writeFile(blocker, "x"));
    const QString out = blocker + QStringLiteral("/out.glb");
    const test::CliRun run = test::runCli({QStringLiteral("optimize"), m_fixture, QStringLiteral("-o"), out});
    QCOMPARE(run.exitCode, 1);
    verifyOneErrorLine(run);
    QVERIFY2(run.err.contains("out.glb"), run.err.constData());
}

void TestCliOptimize::refusesToOverwriteInput()
{
    const QString copy = m_dir.filePath(QStringLiteral("copy.glb"));
    QFile::remove(copy);
    QVERIFY(QFile::copy(m_fixture, copy));
    QFile before(copy);
    QVERIFY(before.open(QIODevice::ReadOnly));
    const QByteArray original = before.readAll();
    before.close();
    const test::CliRun refused = test::runCli({QStringLiteral("optimize"), copy, QStringLiteral("-o"), copy});
    QCOMPARE(refused.exitCode, 2);
    verifyOneErrorLine(refused);
    QVERIFY(refused.err.contains("--force"));
    QFile after(copy);
    QVERIFY(after.open(QIODevice::ReadOnly));
    QCOMPARE(after.readAll(), original);
    after.close();
    const test::CliRun forced =
        test::runCli({QStringLiteral("optimize"), copy, QStringLiteral("-o"), copy, QStringLiteral("--force")});
    QCOMPARE(forced.exitCode, 0);
    Result<Character> reread = loadCharacter(copy.toStdString());
    QVERIFY(reread.ok());
}

void TestCliOptimize::jsonReport_data()
{
    QTest::addColumn<QStringList>("options");
    QTest::addColumn<QString>("mode");
    QTest::newRow("default") << QStringList{} << QStringLiteral("lossless");
    QTest::newRow("meep") << QStringList{QStringLiteral("--mode"), QStringLiteral("meep")} << QStringLiteral("meep");
    QTest::newRow("lossy") << QStringList{QStringLiteral("--mode"), QStringLiteral("lossy"),
                                          QStringLiteral("--tolerance"), QStringLiteral("0.001")}
                           << QStringLiteral("lossy");
}

void TestCliOptimize::jsonReport()
{
    QFETCH(QStringList, options);
    QFETCH(QString, mode);
    QStringList arguments{QStringLiteral("optimize"), m_fixture, QStringLiteral("--json")};
    arguments += options;
    const test::CliRun run = test::runCli(arguments);
    QCOMPARE(run.exitCode, 0);
    QVERIFY(run.err.isEmpty());
    const QJsonObject json = parseJson(run.out);
    QCOMPARE(json.value(QStringLiteral("file")).toString(), m_fixture);
    QCOMPARE(json.value(QStringLiteral("mode")).toString(), mode);
    Result<Character> character = loadCharacter(m_fixture.toStdString());
    QVERIFY(character.ok());
    const QJsonArray clips = json.value(QStringLiteral("clips")).toArray();
    QCOMPARE(clips.size(), qsizetype(character->clips.size()));
    QCOMPARE(clips[0].toObject().value(QStringLiteral("name")).toString(), QStringLiteral("Second"));
    QCOMPARE(clips[1].toObject().value(QStringLiteral("name")).toString(), QStringLiteral("First"));
    qint64 fileKeysBefore = 0;
    qint64 fileKeysAfter = 0;
    for (qsizetype c = 0; c < clips.size(); ++c) {
        const QJsonObject clip = clips[c].toObject();
        const QJsonArray tracks = clip.value(QStringLiteral("tracks")).toArray();
        const Clip& source = character->clips[std::size_t(c)];
        QCOMPARE(tracks.size(), qsizetype(source.channels.size()));
        const QJsonObject totals = clip.value(QStringLiteral("totals")).toObject();
        for (const char* field : kCountFields) {
            qint64 sum = 0;
            for (const QJsonValue& t : tracks)
                sum += t.toObject().value(QLatin1String(field)).toInteger();
            QCOMPARE(totals.value(QLatin1String(field)).toInteger(), sum);
        }
        for (qsizetype i = 0; i < tracks.size(); ++i) {
            const QJsonObject track = tracks[i].toObject();
            for (const char* field : kTrackFields)
                QVERIFY2(track.contains(QLatin1String(field)), field);
            const Channel& channel = source.channels[std::size_t(i)];
            QCOMPARE(track.value(QStringLiteral("node")).toString(),
                     QString::fromStdString(character->nodes[std::size_t(channel.targetNode)].name));
            QCOMPARE(track.value(QStringLiteral("path")).toString(), QString::fromLatin1(toString(channel.path)));
            QCOMPARE(track.value(QStringLiteral("keysBefore")).toInteger(), qint64(channel.keyCount()));
            const qint64 removed = track.value(QStringLiteral("removedSameTime")).toInteger() +
                                   track.value(QStringLiteral("removedConstant")).toInteger() +
                                   track.value(QStringLiteral("removedByTolerance")).toInteger();
            QCOMPARE(track.value(QStringLiteral("keysAfter")).toInteger() + removed, qint64(channel.keyCount()));
            if (mode != QLatin1String("lossy"))
                QCOMPARE(track.value(QStringLiteral("removedByTolerance")).toInteger(), qint64(0));
        }
        fileKeysBefore += totals.value(QStringLiteral("keysBefore")).toInteger();
        fileKeysAfter += totals.value(QStringLiteral("keysAfter")).toInteger();
    }
    const QJsonObject totals = json.value(QStringLiteral("totals")).toObject();
    QCOMPARE(totals.value(QStringLiteral("keysBefore")).toInteger(), fileKeysBefore);
    QCOMPARE(totals.value(QStringLiteral("keysAfter")).toInteger(), fileKeysAfter);
    QVERIFY(fileKeysAfter < fileKeysBefore);
    const double percent = 100.0 * double(fileKeysBefore - fileKeysAfter) / double(fileKeysBefore);
    QVERIFY(std::abs(totals.value(QStringLiteral("percentKeysSaved")).toDouble() - percent) < 1e-9);
    const double bytesPercent = 100.0 *
                                double(totals.value(QStringLiteral("bytesBefore")).toInteger() -
                                       totals.value(QStringLiteral("bytesAfter")).toInteger()) /
                                double(totals.value(QStringLiteral("bytesBefore")).toInteger());
    QVERIFY(std::abs(totals.value(QStringLiteral("percentSaved")).toDouble() - bytesPercent) < 1e-9);
}

void TestCliOptimize::lossyWritesFile()
{
    const QString out = m_dir.filePath(QStringLiteral("lossy.glb"));
    const test::CliRun run =
        test::runCli({QStringLiteral("optimize"), m_fixture, QStringLiteral("--mode"), QStringLiteral("lossy"),
                      QStringLiteral("--tolerance"), QStringLiteral("0.002"), QStringLiteral("--tolerance-rotation"),
                      QStringLiteral("0.5"), QStringLiteral("-o"), out, QStringLiteral("--json")});
    QCOMPARE(run.exitCode, 0);
    const QJsonObject json = parseJson(run.out);
    Result<Character> written = loadCharacter(out.toStdString());
    QVERIFY2(written.ok(), written.ok() ? "" : written.error().toString().c_str());
    const QJsonArray clips = json.value(QStringLiteral("clips")).toArray();
    QCOMPARE(qsizetype(written->clips.size()), clips.size());
    for (qsizetype c = 0; c < clips.size(); ++c) {
        const QJsonArray tracks = clips[c].toObject().value(QStringLiteral("tracks")).toArray();
        for (qsizetype i = 0; i < tracks.size(); ++i) {
            const QJsonObject track = tracks[i].toObject();
            QCOMPARE(qint64(written->clips[std::size_t(c)].channels[std::size_t(i)].keyCount()),
                     track.value(QStringLiteral("fileKeysAfter")).toInteger());
            const double limit = track.value(QStringLiteral("path")).toString() == QLatin1String("rotation")
                                     ? 0.5 * M_PI / 180.0
                                     : 0.002;
            QVERIFY(track.value(QStringLiteral("maxError")).toDouble() <= limit);
        }
    }
    RIGSCOPE_VALIDATE_GLTF(out);
}

// Three clips; the middle one's only channel has no target node (glTF allows it: readers ignore it).
QByteArray untargetedClipGlb()
{
    QByteArray bin;
    for (float f : {0.0f, 1.0f, 2.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f})
        bin.append(reinterpret_cast<const char*>(&f), sizeof f);
    const QByteArray json = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"name":"root"}],
        "buffers":[{"byteLength":48}],
        "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":12},{"buffer":0,"byteOffset":12,"byteLength":36}],
        "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"SCALAR","min":[0],"max":[2]},
                     {"bufferView":1,"componentType":5126,"count":3,"type":"VEC3"}],
        "animations":[
          {"name":"Walk","samplers":[{"input":0,"output":1}],"channels":[{"sampler":0,"target":{"node":0,"path":"translation"}}]},
          {"name":"Pointer","samplers":[{"input":0,"output":1}],"channels":[{"sampler":0,"target":{"path":"translation"},"extras":{"why":"kept"}}]},
          {"name":"Run","samplers":[{"input":0,"output":1}],"channels":[{"sampler":0,"target":{"node":0,"path":"translation"}}]}]})";
    return test::makeGlb(json, bin);
}

void TestCliOptimize::keepsClipWithUntargetedChannel()
{
    const QString in = m_dir.filePath(QStringLiteral("untargeted.glb"));
    const QString out = m_dir.filePath(QStringLiteral("untargeted_out.glb"));
    QVERIFY(test::writeFile(in, untargetedClipGlb()));
    const QByteArray inputBytes = untargetedClipGlb();
    const test::CliRun run =
        test::runCli({QStringLiteral("optimize"), in, QStringLiteral("-o"), out, QStringLiteral("--json")});
    QCOMPARE(run.exitCode, 0);
    const QJsonObject json = parseJson(run.out);
    const QJsonArray clips = json.value(QStringLiteral("clips")).toArray();
    QCOMPARE(clips.size(), qsizetype(3));
    QCOMPARE(clips[1].toObject().value(QStringLiteral("name")).toString(), QStringLiteral("Pointer"));
    QCOMPARE(clips[1].toObject().value(QStringLiteral("tracks")).toArray().size(), qsizetype(0));
    // The report says what happened to the channel.
    const QJsonArray warnings = json.value(QStringLiteral("warnings")).toArray();
    QCOMPARE(warnings.size(), qsizetype(1));
    QVERIFY2(warnings[0].toString().contains(QStringLiteral("animations[1].channels[0]: no target node")),
             qPrintable(warnings[0].toString()));
    QCOMPARE(test::readAll(in), inputBytes);

    // Every clip at its index, so --clip N means the same before and after; the channel as it was.
    Result<GltfDocument> written = readGltfDocument(out.toStdString());
    QVERIFY2(written.ok(), written.ok() ? "" : written.error().toString().c_str());
    const std::vector<tinygltf::Animation>& animations = written->model->animations;
    QCOMPARE(animations.size(), std::size_t(3));
    QCOMPARE(animations[0].name, std::string("Walk"));
    QCOMPARE(animations[1].name, std::string("Pointer"));
    QCOMPARE(animations[2].name, std::string("Run"));
    QCOMPARE(animations[1].channels.size(), std::size_t(1));
    QCOMPARE(animations[1].channels[0].target_node, -1);
    QCOMPARE(animations[1].channels[0].target_path, std::string("translation"));
    QCOMPARE(animations[1].channels[0].extras.Get("why").Get<std::string>(), std::string("kept"));
    QVERIFY(!test::readAll(out).contains("\"node\":-1"));
    const test::CliRun text = test::runCli({QStringLiteral("optimize"), in});
    QCOMPARE(text.exitCode, 0);
    QVERIFY2(text.out.contains("warning: animations[1].channels[0]: no target node"), text.out.constData());
    RIGSCOPE_VALIDATE_GLTF(out);
}

void TestCliOptimize::humanTable()
{
    const test::CliRun run =
        test::runCli({QStringLiteral("optimize"), m_fixture, QStringLiteral("--mode"), QStringLiteral("lossless")});
    QCOMPARE(run.exitCode, 0);
    const QString out = QString::fromUtf8(run.out);
    QVERIFY(out.contains(QStringLiteral("clip 'Second'")));
    QVERIFY(out.indexOf(QStringLiteral("clip 'Second'")) < out.indexOf(QStringLiteral("clip 'First'")));
    QVERIFY(out.contains(QStringLiteral("file total")));
    QVERIFY(out.contains(QStringLiteral("arm")));
}

void TestCliOptimize::help()
{
    const test::CliRun run = test::runCli({QStringLiteral("optimize"), QStringLiteral("--help")});
    QCOMPARE(run.exitCode, 0);
    QVERIFY(run.out.contains("--tolerance-rotation"));
    QVERIFY(run.out.contains("2*asin(T/2)"));
}

QTEST_GUILESS_MAIN(TestCliOptimize)
#include "test_cli_optimize.moc"
