// rigscope-cli bounds as a program: exit codes, one-line errors, JSON shape and values on a small skinned
// fixture with known answers, option combinations, bad values; the sample and real characters when present.

#include "tests/support/test_support.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <tiny_gltf.h>

#include <cmath>

using rigscope::test::runCli;

namespace {

// Two joints (root at the origin, child at y = 1), a quad of four vertices: the lower two on the root,
// the upper two on the child. Clip "Bend" turns the child 90 degrees about z between t = 0 and t = 1;
// clip "Move" moves the root by +3 in x at t = 2 (keys 0, 0.5, 2). The mesh node is moved by (10, 0, 0),
// which skinning ignores (the glTF rule) but the bind pose (the stored shape placed by that node) does not.
QByteArray skinnedFixture(bool withSkin = true)
{
    rigscope::test::FixtureBuilder b;
    tinygltf::Model& m = b.model();
    const int root = b.addNode("Root");
    const int child = b.addNode("Child", root, {0, 1, 0});
    const int body = b.addNode("BodyNode", -1, {10, 0, 0});
    const std::vector<float> positions = {0, 0, 0, 1, 0, 0, 0, 2, 0, 1, 2, 0};
    const int pos = b.addFloats(positions, TINYGLTF_TYPE_VEC3);
    m.accessors[std::size_t(pos)].minValues = {0, 0, 0};
    m.accessors[std::size_t(pos)].maxValues = {1, 2, 0};
    const std::uint16_t joints[16] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
    const int jnt = b.addAccessor(joints, 4, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4);
    const int wgt = b.addFloats({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, TINYGLTF_TYPE_VEC4);
    const std::uint16_t indices[6] = {0, 1, 2, 1, 3, 2};
    const int idx = b.addAccessor(indices, 6, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR);
    tinygltf::Primitive primitive;
    primitive.attributes = {{"POSITION", pos}, {"JOINTS_0", jnt}, {"WEIGHTS_0", wgt}};
    primitive.indices = idx;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Mesh mesh;
    mesh.name = "BodyMesh";
    mesh.primitives.push_back(primitive);
    m.meshes.push_back(mesh);
    m.nodes[std::size_t(body)].mesh = 0;
    if (withSkin) {
        tinygltf::Skin skin;
        skin.joints = {root, child};
        skin.inverseBindMatrices = b.addFloats(
            {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1},
            TINYGLTF_TYPE_MAT4);
        m.skins.push_back(skin);
        m.nodes[std::size_t(body)].skin = 0;
    }
    auto addClip = [&](const std::string& name, int node, const std::string& path, const std::vector<float>& times,
                       const std::vector<float>& values, int type) {
        tinygltf::Animation animation;
        animation.name = name;
        tinygltf::AnimationSampler sampler;
        sampler.input = b.addFloats(times, TINYGLTF_TYPE_SCALAR);
        sampler.output = b.addFloats(values, type);
        sampler.interpolation = "LINEAR";
        animation.samplers.push_back(sampler);
        tinygltf::AnimationChannel channel;
        channel.sampler = 0;
        channel.target_node = node;
        channel.target_path = path;
        animation.channels.push_back(channel);
        m.animations.push_back(animation);
    };
    const float s = float(std::sqrt(0.5));
    addClip("Bend", child, "rotation", {0, 1}, {0, 0, 0, 1, 0, 0, s, s}, TINYGLTF_TYPE_VEC4);
    addClip("Move", root, "translation", {0, 0.5f, 2}, {0, 0, 0, 0, 0, 0, 3, 0, 0}, TINYGLTF_TYPE_VEC3);
    return b.toGlb();
}

QJsonObject parseJson(const rigscope::test::CliRun& run)
{
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(run.out, &error);
    if (error.error != QJsonParseError::NoError)
        qWarning() << "not JSON:" << error.errorString() << run.out.left(200);
    return doc.object();
}

QVector<double> vec(const QJsonValue& v)
{
    QVector<double> out;
    for (const QJsonValue& x : v.toArray())
        out << x.toDouble();
    return out;
}

bool near(const QVector<double>& a, const QVector<double>& b, double tolerance = 1e-5)
{
    if (a.size() != b.size())
        return false;
    for (qsizetype i = 0; i < a.size(); ++i)
        if (std::abs(a[i] - b[i]) > tolerance)
            return false;
    return true;
}

void checkShape(const QJsonObject& root)
{
    for (const char* key : {"file", "clip", "samples", "clipBounds", "bindPose"})
        QVERIFY2(root.contains(QLatin1String(key)), key);
    for (const QJsonValue& sample : root[QStringLiteral("samples")].toArray()) {
        const QJsonObject s = sample.toObject();
        QVERIFY(s[QStringLiteral("time")].isDouble());
        QCOMPARE(vec(s[QStringLiteral("aabb")][QStringLiteral("min")]).size(), 3);
        QCOMPARE(vec(s[QStringLiteral("aabb")][QStringLiteral("max")]).size(), 3);
        QCOMPARE(vec(s[QStringLiteral("sphere")][QStringLiteral("center")]).size(), 3);
        QVERIFY(s[QStringLiteral("sphere")][QStringLiteral("radius")].toDouble() >= 0.0);
        const double outside = s[QStringLiteral("outsideBindPose")].toDouble(-1.0);
        QVERIFY(outside >= 0.0 && outside <= 1.0);
    }
    for (const char* key : {"clipBounds", "bindPose"}) {
        const QJsonObject b = root[QLatin1String(key)].toObject();
        QCOMPARE(vec(b[QStringLiteral("aabb")][QStringLiteral("min")]).size(), 3);
        QCOMPARE(vec(b[QStringLiteral("sphere")][QStringLiteral("center")]).size(), 3);
        QVERIFY(b[QStringLiteral("sphere")][QStringLiteral("radius")].isDouble());
    }
}

QVector<double> times(const QJsonObject& root)
{
    QVector<double> out;
    for (const QJsonValue& s : root[QStringLiteral("samples")].toArray())
        out << s[QStringLiteral("time")].toDouble();
    return out;
}

} // namespace

class TestCliBounds : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_file;
    QString m_unskinned;

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_file = m_dir.filePath(QStringLiteral("quad.glb"));
        QVERIFY(rigscope::test::writeFile(m_file, skinnedFixture()));
        m_unskinned = m_dir.filePath(QStringLiteral("rigid.glb"));
        QVERIFY(rigscope::test::writeFile(m_unskinned, skinnedFixture(false)));
    }

    void restPose()
    {
        const auto run = runCli({QStringLiteral("bounds"), m_file, QStringLiteral("--json")});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        const QJsonObject root = parseJson(run);
        checkShape(root);
        QCOMPARE(root[QStringLiteral("file")].toString(), m_file);
        QVERIFY(root[QStringLiteral("clip")].isNull());
        const QJsonArray samples = root[QStringLiteral("samples")].toArray();
        QCOMPARE(samples.size(), 1);
        const QJsonObject s = samples[0].toObject();
        QCOMPARE(s[QStringLiteral("time")].toDouble(), 0.0);
        QVERIFY(near(vec(s[QStringLiteral("aabb")][QStringLiteral("min")]), {0, 0, 0}));
        QVERIFY(near(vec(s[QStringLiteral("aabb")][QStringLiteral("max")]), {1, 2, 0}));
        QVERIFY(near(vec(s[QStringLiteral("sphere")][QStringLiteral("center")]), {0.5, 1, 0}));
        QVERIFY(std::abs(s[QStringLiteral("sphere")][QStringLiteral("radius")].toDouble() - std::sqrt(1.25)) < 1e-5);
        // The bind pose is the stored quad moved by the mesh node: every skinned vertex is outside it.
        QCOMPARE(s[QStringLiteral("outsideBindPose")].toDouble(), 1.0);
        const QJsonObject bind = root[QStringLiteral("bindPose")].toObject();
        QVERIFY(near(vec(bind[QStringLiteral("aabb")][QStringLiteral("min")]), {10, 0, 0}));
        QVERIFY(near(vec(bind[QStringLiteral("aabb")][QStringLiteral("max")]), {11, 2, 0}));
        QVERIFY(near(vec(bind[QStringLiteral("sphere")][QStringLiteral("center")]), {10.5, 1, 0}));
    }

    void clipKeyTimesByDefault()
    {
        const auto run = runCli({QStringLiteral("bounds"), m_file, QStringLiteral("--clip"), QStringLiteral("Bend"),
                                 QStringLiteral("--json")});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        const QJsonObject root = parseJson(run);
        checkShape(root);
        QCOMPARE(root[QStringLiteral("clip")].toString(), QStringLiteral("Bend"));
        QCOMPARE(times(root), (QVector<double>{0, 1}));
        // At t = 1 the upper vertices are at (-1, 1, 0) and (-1, 2, 0).
        const QJsonObject last = root[QStringLiteral("samples")].toArray()[1].toObject();
        QVERIFY(near(vec(last[QStringLiteral("aabb")][QStringLiteral("min")]), {-1, 0, 0}));
        QVERIFY(near(vec(last[QStringLiteral("aabb")][QStringLiteral("max")]), {1, 2, 0}));
        const QJsonObject clip = root[QStringLiteral("clipBounds")].toObject();
        QVERIFY(near(vec(clip[QStringLiteral("aabb")][QStringLiteral("min")]), {-1, 0, 0}));
        QVERIFY(near(vec(clip[QStringLiteral("aabb")][QStringLiteral("max")]), {1, 2, 0}));
        // Clip sphere: minimal over {(0,0),(1,0),(0,2),(1,2),(-1,1),(-1,2)}: the points (1,0), (-1,2) and
        // (1,2)... its radius is at least half the diagonal from (1,0) to (-1,2).
        const double radius = clip[QStringLiteral("sphere")][QStringLiteral("radius")].toDouble();
        QVERIFY(radius >= std::sqrt(8.0) / 2 - 1e-6);
        QVERIFY(radius <= std::sqrt(1.25) * 2);
    }

    void clipByIndexAndSamples()
    {
        const auto run = runCli({QStringLiteral("bounds"), m_file, QStringLiteral("--clip"), QStringLiteral("1"),
                                 QStringLiteral("--samples"), QStringLiteral("5"), QStringLiteral("--json")});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        const QJsonObject root = parseJson(run);
        QCOMPARE(root[QStringLiteral("clip")].toString(), QStringLiteral("Move"));
        QCOMPARE(times(root), (QVector<double>{0, 0.5, 1, 1.5, 2}));
        const QJsonObject last = root[QStringLiteral("samples")].toArray()[4].toObject();
        QVERIFY(near(vec(last[QStringLiteral("aabb")][QStringLiteral("min")]), {3, 0, 0}));
        QVERIFY(near(vec(last[QStringLiteral("aabb")][QStringLiteral("max")]), {4, 2, 0}));
        const QJsonObject clip = root[QStringLiteral("clipBounds")].toObject();
        QVERIFY(near(vec(clip[QStringLiteral("aabb")][QStringLiteral("max")]), {4, 2, 0}));
        // The quad slides from x in [0, 1] to [3, 4]: the clip sphere is the sphere of the end rectangles.
        QVERIFY(near(vec(clip[QStringLiteral("sphere")][QStringLiteral("center")]), {2, 1, 0}));
        QVERIFY(std::abs(clip[QStringLiteral("sphere")][QStringLiteral("radius")].toDouble() - std::sqrt(5.0)) < 1e-5);
    }

    void combinedSampling()
    {
        // The union of --time, --samples and --fps, sorted, duplicates removed.
        const auto run = runCli({QStringLiteral("bounds"), m_file, QStringLiteral("--clip"), QStringLiteral("Move"),
                                 QStringLiteral("--time"), QStringLiteral("1.25"), QStringLiteral("--time"),
                                 QStringLiteral("0.5"), QStringLiteral("--samples"), QStringLiteral("3"),
                                 QStringLiteral("--fps"), QStringLiteral("0.75"), QStringLiteral("--json")});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        const QVector<double> t = times(parseJson(run));
        const QVector<double> expected{0, 0.5, 1, 1.25, 4.0 / 3.0, 2};
        QVERIFY2(near(t, expected), qPrintable(QString::number(t.size())));
    }

    void fpsIncludesTheEnd()
    {
        const auto run = runCli({QStringLiteral("bounds"), m_file, QStringLiteral("--clip"), QStringLiteral("Bend"),
                                 QStringLiteral("--fps"), QStringLiteral("30"), QStringLiteral("--json")});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        const QVector<double> t = times(parseJson(run));
        QCOMPARE(t.size(), 31);
        QCOMPARE(t.back(), 1.0);
    }

    void meshSelection()
    {
        for (const char* name : {"BodyMesh", "BodyNode"}) {
            const auto run = runCli({QStringLiteral("bounds"), m_file, QStringLiteral("--mesh"),
                                     QString::fromLatin1(name), QStringLiteral("--json")});
            QVERIFY2(run.exitCode == 0, run.err.constData());
            checkShape(parseJson(run));
        }
    }

    void textOutput()
    {
        const auto run = runCli({QStringLiteral("bounds"), m_file, QStringLiteral("--clip"), QStringLiteral("Bend")});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        QVERIFY(run.out.contains("clip 'Bend'"));
        QVERIFY(run.out.contains("clip bounds:"));
        QVERIFY(run.out.contains("bind pose:"));
        QCOMPARE(run.out.count("t="), 2);
        QVERIFY(run.err.isEmpty());
    }

    void help()
    {
        const auto run = runCli({QStringLiteral("bounds"), QStringLiteral("--help")});
        QCOMPARE(run.exitCode, 0);
        QVERIFY(run.out.contains("rigscope-cli bounds"));
        QVERIFY(run.out.contains("--samples"));
    }

    void badUsage_data()
    {
        QTest::addColumn<QStringList>("arguments"); // FILE is the fixture where "@" appears
        QTest::addColumn<int>("exitCode");
        QTest::addColumn<QString>("message"); // a part of the one-line error
        auto row = [](const char* name, QStringList args, int code, const char* message) {
            QTest::newRow(name) << args << code << QString::fromLatin1(message);
        };
        const QString clip = QStringLiteral("--clip"), bend = QStringLiteral("Bend");
        row("no file", {}, 2, "expected one FILE");
        row("unknown option", {"@", "--frobnicate"}, 2, "frobnicate");
        row("missing value", {"@", "--clip"}, 2, "clip");
        row("empty clip", {"@", "--clip", ""}, 2, "--clip needs");
        row("unknown clip", {"@", "--clip", "Dance"}, 2, "clips: 0 'Bend', 1 'Move'");
        row("clip index out of range", {"@", "--clip", "2"}, 2, "no clip '2'");
        row("negative clip index", {"@", "--clip", "-1"}, 2, "no clip '-1'");
        row("time not a number", {"@", "--clip", "Bend", "--time", "soon"}, 2, "--time 'soon'");
        row("negative time", {"@", "--clip", "Bend", "--time", "-0.5"}, 2, "--time '-0.5'");
        row("nan time", {"@", "--clip", "Bend", "--time", "nan"}, 2, "--time 'nan'");
        row("infinite time", {"@", "--clip", "Bend", "--time", "inf"}, 2, "--time 'inf'");
        row("time past the end", {"@", "--clip", "Bend", "--time", "1.5"}, 2, "past the end of clip 'Bend'");
        row("zero samples", {"@", "--clip", "Bend", "--samples", "0"}, 2, "--samples '0'");
        row("negative samples", {"@", "--clip", "Bend", "--samples", "-3"}, 2, "--samples '-3'");
        row("fractional samples", {"@", "--clip", "Bend", "--samples", "2.5"}, 2, "--samples '2.5'");
        row("too many samples", {"@", "--clip", "Bend", "--samples", "1000001"}, 2, "--samples '1000001'");
        row("zero fps", {"@", "--clip", "Bend", "--fps", "0"}, 2, "--fps '0'");
        row("negative fps", {"@", "--clip", "Bend", "--fps", "-30"}, 2, "--fps '-30'");
        row("fps not a number", {"@", "--clip", "Bend", "--fps", "fast"}, 2, "--fps 'fast'");
        row("infinite fps", {"@", "--clip", "Bend", "--fps", "inf"}, 2, "--fps 'inf'");
        row("fps giving too many samples", {"@", "--clip", "Move", "--fps", "1e7"}, 2, "more than 1000000 samples");
        row("time without clip", {"@", "--time", "0.5"}, 2, "need --clip");
        row("samples without clip", {"@", "--samples", "4"}, 2, "need --clip");
        row("fps without clip", {"@", "--fps", "30"}, 2, "need --clip");
        row("unknown mesh", {"@", "--mesh", "Head"}, 2, "skinned meshes: 'BodyMesh' (node 'BodyNode')");
        row("empty mesh", {"@", "--mesh", ""}, 2, "--mesh needs");
        row("missing file", {"#missing.glb"}, 3, "missing.glb");
        row("not a glTF", {"#garbage.glb"}, 3, "garbage.glb");
        row("no skinned mesh", {"#rigid.glb"}, 3, "no skinned mesh");
        (void)clip;
        (void)bend;
    }
    void badUsage()
    {
        QFETCH(QStringList, arguments);
        QFETCH(int, exitCode);
        QFETCH(QString, message);
        QVERIFY(rigscope::test::writeFile(m_dir.filePath(QStringLiteral("garbage.glb")), QByteArray("glTF\x02junk")));
        QStringList args{QStringLiteral("bounds")};
        for (const QString& a : arguments) {
            if (a == QLatin1String("@"))
                args << m_file;
            else if (a.startsWith(QLatin1Char('#')))
                args << m_dir.filePath(a.mid(1));
            else
                args << a;
        }
        const auto run = runCli(args);
        QVERIFY(run.finished);
        QVERIFY2(run.exitCode == exitCode, run.err.constData());
        QVERIFY(run.out.isEmpty());
        QCOMPARE(run.err.count('\n'), 1);
        QVERIFY2(run.err.startsWith("rigscope-cli: "), run.err.constData());
        QVERIFY2(QString::fromUtf8(run.err).contains(message), run.err.constData());
    }

    void sampleCharacter()
    {
        const QString sample = rigscope::test::samplePath();
        if (!QFileInfo::exists(sample))
            QSKIP("the sample character is not generated yet");
        auto run = runCli({QStringLiteral("bounds"), sample, QStringLiteral("--json")});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        checkShape(parseJson(run));
        run = runCli({QStringLiteral("bounds"), sample, QStringLiteral("--clip"), QStringLiteral("0"),
                      QStringLiteral("--samples"), QStringLiteral("20"), QStringLiteral("--json")});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        const QJsonObject root = parseJson(run);
        checkShape(root);
        QCOMPARE(root[QStringLiteral("samples")].toArray().size(), 20);
        // Clip bounds hold every sample's box; the clip sphere is at least as large as any sample's.
        const QJsonObject clip = root[QStringLiteral("clipBounds")].toObject();
        const QVector<double> lo = vec(clip[QStringLiteral("aabb")][QStringLiteral("min")]);
        const double radius = clip[QStringLiteral("sphere")][QStringLiteral("radius")].toDouble();
        for (const QJsonValue& v : root[QStringLiteral("samples")].toArray()) {
            const QVector<double> slo = vec(v[QStringLiteral("aabb")][QStringLiteral("min")]);
            for (int k = 0; k < 3; ++k)
                QVERIFY(slo[k] >= lo[k]);
            QVERIFY(v[QStringLiteral("sphere")][QStringLiteral("radius")].toDouble() <= radius * (1 + 1e-6));
        }
    }

    void realCharacter()
    {
        RIGSCOPE_REQUIRE_ASSET(path, "RobotExpressive.glb");
        // Two skinned meshes, combined by default.
        const auto run = runCli({QStringLiteral("bounds"), path, QStringLiteral("--clip"), QStringLiteral("Dance"),
                                 QStringLiteral("--fps"), QStringLiteral("30"), QStringLiteral("--json")});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        checkShape(parseJson(run));
    }
};

QTEST_GUILESS_MAIN(TestCliBounds)
#include "test_cli_bounds.moc"
