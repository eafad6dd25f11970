// `bounds` says why the bind-pose box does not hold the rest pose (issue 18): "100 % outside" alone reads
// as a broken measurement. The finding is the GUI's explanation (core/evaluation/bind_pose_check.h), in the
// text and in the JSON output.
#include <tiny_gltf.h>

#include "tests/core/profile/skinned_fixture.h"
#include "tests/support/test_support.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using namespace rigscope;
using namespace rigscope::test;

class TestCliBoundsFindings : public QObject {
    Q_OBJECT

private:
    QTemporaryDir m_dir;

private Q_SLOTS:
    void bindBoxIsExplained_data()
    {
        QTest::addColumn<double>("meshNodeScale");
        QTest::addColumn<QString>("finding"); // empty: none
        QTest::newRow("mesh node scaled 0.01")
            << 0.01
            << "The mesh node 'body' is placed with a scale of 0.01, which the skin does not apply: glTF skins "
               "ignore the mesh node's transform, so the bind box an engine culls with is 100 times too small";
        QTest::newRow("mesh node unscaled") << 1.0 << "";
    }

    void bindBoxIsExplained()
    {
        QFETCH(double, meshNodeScale);
        QFETCH(QString, finding);
        FixtureBuilder builder;
        const SkinnedFixture fixture = buildSkinnedFixture(builder, humanoidJoints("mixamorig:"));
        builder.model().nodes[std::size_t(fixture.meshNode)].scale = {meshNodeScale, meshNodeScale, meshNodeScale};
        const QString rig = m_dir.filePath(QStringLiteral("rig.glb"));
        QVERIFY(builder.writeGlb(rig));

        const CliRun text = runCli({QStringLiteral("bounds"), rig});
        QVERIFY2(text.finished && text.exitCode == 0, text.err.constData());
        const QString out = QString::fromUtf8(text.out);
        if (finding.isEmpty())
            QVERIFY2(!out.contains(QLatin1String("finding:")), qPrintable(out));
        else
            QVERIFY2(out.contains(QStringLiteral("\nfinding: ") + finding), qPrintable(out));

        const CliRun json = runCli({QStringLiteral("bounds"), rig, QStringLiteral("--json")});
        QVERIFY2(json.finished && json.exitCode == 0, json.err.constData());
        const QJsonArray findings =
            QJsonDocument::fromJson(json.out).object().value(QStringLiteral("findings")).toArray();
        if (finding.isEmpty()) {
            QCOMPARE(findings.size(), 0);
        } else {
            QCOMPARE(findings.size(), 1);
            QVERIFY2(findings[0].toString().startsWith(finding), qPrintable(findings[0].toString()));
        }
    }

    // The shared characters whose mesh sits under a scaled armature: the scale's node is named.
    void sharedCharacterNamesTheScaledNode()
    {
        RIGSCOPE_REQUIRE_ASSET(xbot, "Xbot.glb");
        const CliRun run = runCli({QStringLiteral("bounds"), xbot});
        QVERIFY2(run.finished && run.exitCode == 0, run.err.constData());
        QVERIFY2(run.out.contains("100.00% outside the bind-pose box"), run.out.constData());
        QVERIFY2(run.out.contains("finding: The mesh node 'Beta_Joints' is placed with a scale of 0.01 (from "
                                  "'Armature')"),
                 run.out.constData());
    }
};

QTEST_GUILESS_MAIN(TestCliBoundsFindings)
#include "test_cli_bounds_findings.moc"
