// Batch output names (core/output/output_naming.h): DIR/NAME for a file given directly, DIR/<path below the
// folder> for a file found in one, the extension replaced, never outside DIR; two outputs on one path are a
// collision naming both inputs.
#include "core/output/output_naming.h"

#include <QTest>

using namespace rigscope;

class TestOutputNaming : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void namesLieInsideTheFolder_data()
    {
        QTest::addColumn<QString>("dir");
        QTest::addColumn<QString>("below");
        QTest::addColumn<QString>("extension");
        QTest::addColumn<QString>("path"); // empty: refused
        QTest::newRow("a file name") << "out"
                                     << "a.glb"
                                     << "glb"
                                     << "out/a.glb";
        QTest::newRow("the extension replaced") << "out"
                                                << "a.gltf"
                                                << "json"
                                                << "out/a.json";
        QTest::newRow("only the last extension") << "out"
                                                 << "a.b.glb"
                                                 << "json"
                                                 << "out/a.b.json";
        QTest::newRow("a path below a folder") << "out"
                                               << "models/deep/a.glb"
                                               << "glb"
                                               << "out/models/deep/a.glb";
        QTest::newRow("dots and doubled slashes dropped") << "out/"
                                                          << "./models//./a.glb"
                                                          << "glb"
                                                          << "out/models/a.glb";
        QTest::newRow("a folder outside the working one") << "../../out"
                                                          << "a.glb"
                                                          << "glb"
                                                          << "../../out/a.glb";
        QTest::newRow("the root") << "/"
                                  << "a.glb"
                                  << "glb"
                                  << "/a.glb";
        QTest::newRow("an empty folder is the working one") << ""
                                                            << "a.glb"
                                                            << "glb"
                                                            << "./a.glb";
        QTest::newRow("a hidden name keeps its stem") << "out"
                                                      << ".glb"
                                                      << "json"
                                                      << "out/.glb.json";
        QTest::newRow("..") << "out"
                            << "../a.glb"
                            << "glb"
                            << "";
        QTest::newRow(".. inside") << "out"
                                   << "x/../../a.glb"
                                   << "glb"
                                   << "";
        QTest::newRow("absolute") << "out"
                                  << "/etc/a.glb"
                                  << "glb"
                                  << "";
        QTest::newRow("empty") << "out"
                               << ""
                               << "glb"
                               << "";
        QTest::newRow("only dots") << "out"
                                   << "./."
                                   << "glb"
                                   << "";
        QTest::newRow("no extension") << "out"
                                      << "a.glb"
                                      << ""
                                      << "";
        QTest::newRow("an extension with a slash") << "out"
                                                   << "a.glb"
                                                   << "x/../../y"
                                                   << "";
    }

    void namesLieInsideTheFolder()
    {
        QFETCH(QString, dir);
        QFETCH(QString, below);
        QFETCH(QString, extension);
        QFETCH(QString, path);
        const Result<std::string> named =
            outputPathInFolder(dir.toStdString(), below.toStdString(), extension.toStdString());
        if (path.isEmpty()) {
            QVERIFY(!named.ok());
            QCOMPARE(named.error().file, below.toStdString());
        } else {
            QVERIFY2(named.ok(), named ? "" : named.error().toString().c_str());
            QCOMPARE(QString::fromStdString(*named), path);
        }
    }

    void collisionsNameBothInputs()
    {
        const Result<std::vector<std::string>> planned = planOutputPaths(
            "out", {{"in/a.glb", "a.glb", "glb"}, {"in/b.glb", "b.glb", "glb"}, {"other/a.glb", "a.glb", "glb"}});
        QVERIFY(!planned.ok());
        QCOMPARE(planned.error().message, std::string("in/a.glb and other/a.glb would both write out/a.glb"));

        const Result<std::vector<std::string>> distinct =
            planOutputPaths("out", {{"a.glb", "a.glb", "glb"}, {"a.glb", "a.glb", "json"}});
        QVERIFY(distinct.ok());
        QCOMPARE(*distinct, (std::vector<std::string>{"out/a.glb", "out/a.json"}));
    }
};

QTEST_GUILESS_MAIN(TestOutputNaming)
#include "test_output_naming.moc"
