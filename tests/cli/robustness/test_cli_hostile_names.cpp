// Names from the file reach every table and message of rigscope-cli escaped (issue 18, items 8 and 9): a
// joint, skin, mesh, node or clip name holding ESC, CR, BEL, NUL, a newline or U+202E must not act on the
// terminal or forge a line, and one holding "%1" or "%2" must be printed as written, not used as a
// QString::arg placeholder. Each command runs on a hostile rig and on the same rig with plain names: the
// hostile output must hold no raw control or bidirectional character, show the escaped names, and have
// exactly as many lines as the plain one.
#include <tiny_gltf.h>

#include "tests/core/profile/skinned_fixture.h"
#include "tests/support/test_support.h"

#include <QDir>
#include <QTemporaryDir>
#include <QTest>

using namespace rigscope;
using namespace rigscope::test;

namespace {

struct RigNames {
    std::string skin, mesh, meshNode, clip;
    std::vector<std::string> joints; // replaces the first names of humanoidJoints
};

RigNames hostileNames()
{
    return {"Rig%1\x1b]0;title\x07",
            "body\r  warnings: none",
            "Mesh\x1b[1m",
            "wave\x1b[31m%1\u202e",
            {"mixamorig:Hips", "%2\x1b[0m", "Spine@NUL@@Nul", "Spine2\x1b[2J", "Neck\r  warnings: none",
             "Head\x07\u202eevil", "LeftShoulder\n  warnings: none", "Left\u2066Arm\u2069\xc2\x9b"}};
}

RigNames plainNames()
{
    return {"skin",
            "body",
            "bodyNode",
            "wave",
            {"mixamorig:Hips", "Spine", "Spine1", "Spine2", "Neck", "Head", "LeftShoulder", "LeftArm"}};
}

// The shared humanoid fixture with the given names, its mesh node scaled (so `bounds` explains the bind box,
// quoting the mesh node's name).
QString writeRig(const QString& path, const RigNames& names)
{
    FixtureBuilder builder;
    std::vector<FixtureJoint> joints = humanoidJoints("mixamorig:");
    for (std::size_t i = 0; i < names.joints.size(); ++i)
        joints[i].name = names.joints[i];
    const SkinnedFixture fixture = buildSkinnedFixture(builder, joints);
    tinygltf::Model& model = builder.model();
    model.skins[std::size_t(fixture.skin)].name = names.skin;
    model.meshes[0].name = names.mesh;
    model.nodes[std::size_t(fixture.meshNode)].name = names.meshNode;
    model.nodes[std::size_t(fixture.meshNode)].scale = {0.01, 0.01, 0.01};
    model.animations[0].name = names.clip;
    // tinygltf's writer passes names as C strings, so a NUL is put into the JSON afterwards, as a glTF
    // string may hold it (the placeholder has the escape's length: the GLB's chunk lengths stay right).
    QByteArray glb = builder.toGlb();
    glb.replace("@NUL@@", "\\u0000");
    if (!writeFile(path, glb))
        qFatal("cannot write %s", qPrintable(path));
    return path;
}

// The first raw character of `out` that acts on a terminal or on the reading order, or -1.
qsizetype firstRawControl(const QByteArray& out)
{
    const QString text = QString::fromUtf8(out);
    for (qsizetype i = 0; i < text.size(); ++i) {
        const char16_t c = text[i].unicode();
        const bool c0 = c < 0x20 && c != u'\n';
        const bool bidi =
            c == 0x061C || c == 0x200E || c == 0x200F || (c >= 0x2028 && c <= 0x202E) || (c >= 0x2066 && c <= 0x2069);
        if (c0 || c == 0x7f || (c >= 0x80 && c <= 0x9f) || bidi)
            return i;
    }
    return -1;
}

} // namespace

class TestCliHostileNames : public QObject {
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_hostile, m_plain;

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        QDir(m_dir.path()).mkpath(QStringLiteral("hostile"));
        QDir(m_dir.path()).mkpath(QStringLiteral("plain"));
        m_hostile = writeRig(m_dir.filePath(QStringLiteral("hostile/rig.glb")), hostileNames());
        m_plain = writeRig(m_dir.filePath(QStringLiteral("plain/rig.glb")), plainNames());
    }

    void tablesEscapeNames_data()
    {
        QTest::addColumn<QStringList>("arguments"); // FILE is appended
        QTest::addColumn<QStringList>("shown");     // what the hostile output must contain
        QTest::newRow("info") << QStringList{QStringLiteral("info")}
                              << QStringList{QStringLiteral("Rig%1\\x1b]0;title\\x07: 24 joints"),
                                             QStringLiteral("body\\x0d  warnings: none: 1 primitive(s), 72 vertices"),
                                             QStringLiteral("wave\\x1b[31m%1\\u202e: 1.000 s, 1 channels, 2 keys")};
        QTest::newRow("map") << QStringList{QStringLiteral("map")}
                             << QStringList{QStringLiteral("%2\\x1b[0m"),
                                            QStringLiteral("Spine\\x00Nul"),
                                            QStringLiteral("Neck\\x0d  warnings: none"),
                                            QStringLiteral("Head\\x07\\u202eevil"),
                                            QStringLiteral("LeftShoulder\\x0a  warnings: none"),
                                            QStringLiteral("Left\\u2066Arm\\u2069\\u009b"),
                                            QStringLiteral(": skin 0, 24 joints, algorithm smart")};
        QTest::newRow("bounds, rest pose")
            << QStringList{QStringLiteral("bounds")}
            << QStringList{QStringLiteral("finding: The mesh node 'Mesh\\x1b[1m' is placed with a scale of 0.01")};
        QTest::newRow("bounds, clip")
            << QStringList{QStringLiteral("bounds"), QStringLiteral("--clip"), QStringLiteral("0")}
            << QStringList{QStringLiteral(": clip 'wave\\x1b[31m%1\\u202e' (1 s), 2 samples, 1 skinned mesh")};
        QTest::newRow("optimize") << QStringList{QStringLiteral("optimize")}
                                  << QStringList{QStringLiteral("clip 'wave\\x1b[31m%1\\u202e'"),
                                                 QStringLiteral("  %2\\x1b[0m "), QStringLiteral(" rotation ")};
        QTest::newRow("map, batch of a folder")
            << QStringList{QStringLiteral("map"), QStringLiteral("--jobs"), QStringLiteral("1")}
            << QStringList{QStringLiteral("%2\\x1b[0m")};
    }

    void tablesEscapeNames()
    {
        QFETCH(QStringList, arguments);
        QFETCH(QStringList, shown);
        const bool folder = QString::fromLatin1(QTest::currentDataTag()).contains(QLatin1String("folder"));
        const QString hostileInput = folder ? QFileInfo(m_hostile).path() : m_hostile;
        const QString plainInput = folder ? QFileInfo(m_plain).path() : m_plain;
        const CliRun hostile = runCli(arguments + QStringList{hostileInput});
        const CliRun plain = runCli(arguments + QStringList{plainInput});
        QVERIFY2(hostile.finished && hostile.exitCode == 0, hostile.err.constData());
        QVERIFY2(plain.finished && plain.exitCode == 0, plain.err.constData());
        const qsizetype raw = firstRawControl(hostile.out);
        QVERIFY2(raw < 0,
                 qPrintable(QStringLiteral("raw control character at %1 in:\n%2")
                                .arg(QString::number(raw), QString::fromUtf8(hostile.out.toPercentEncoding(" \n")))));
        QCOMPARE(hostile.out.count('\n'), plain.out.count('\n')); // no forged line
        const QString out = QString::fromUtf8(hostile.out);
        for (const QString& text : shown)
            QVERIFY2(out.contains(text), qPrintable(QStringLiteral("'%1' not in:\n%2").arg(text, out)));
    }

    // An error quoting a name (here the clip asked for) is one line, escaped, with "%1" as written.
    void errorsEscapeNames()
    {
        const CliRun run =
            runCli({QStringLiteral("bounds"), m_hostile, QStringLiteral("--clip"),
                    QStringLiteral("wave\x1b[31m%1\u202e"), QStringLiteral("--time"), QStringLiteral("5")});
        QVERIFY(run.finished);
        QCOMPARE(run.exitCode, 2);
        QVERIFY2(firstRawControl(run.err.chopped(1)) < 0, run.err.constData());
        QCOMPARE(run.err.count('\n'), 1);
        QVERIFY2(run.err.contains("--time 5 is past the end of clip 'wave\\x1b[31m%1\\u202e' (duration 1 s)"),
                 run.err.constData());
    }
};

QTEST_GUILESS_MAIN(TestCliHostileNames)
#include "test_cli_hostile_names.moc"
