// Result<T> / Error: the one error style of the core.
#include "core/common/result.h"

#include <QtTest>

#include <memory>

using rigscope::Error;
using rigscope::Result;

class TestResult : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void errorToString_data();
    void errorToString();
    void valueAndError();
    void moveOnlyValue();
    void voidResult();
};

void TestResult::errorToString_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("place");
    QTest::addColumn<QString>("message");
    QTest::addColumn<QString>("expected");
    QTest::newRow("all parts") << "a.glb" << "accessors[12]" << "range ends past bufferViews[3]"
                               << "a.glb: accessors[12]: range ends past bufferViews[3]";
    QTest::newRow("no place") << "a.glb" << "" << "not a glTF file" << "a.glb: not a glTF file";
    QTest::newRow("no file") << "" << "nodes[2]" << "cycle" << "nodes[2]: cycle";
    QTest::newRow("message only") << "" << "" << "bad" << "bad";
}

void TestResult::errorToString()
{
    QFETCH(QString, file);
    QFETCH(QString, place);
    QFETCH(QString, message);
    QFETCH(QString, expected);
    const Error e{file.toStdString(), place.toStdString(), message.toStdString()};
    QCOMPARE(QString::fromStdString(e.toString()), expected);
}

void TestResult::valueAndError()
{
    Result<int> good = 42;
    QVERIFY(good.ok());
    QVERIFY(static_cast<bool>(good));
    QCOMPARE(*good, 42);

    Result<int> bad = rigscope::makeError("skins[0]", "no joints");
    QVERIFY(!bad.ok());
    QCOMPARE(QString::fromStdString(bad.error().toString()), QStringLiteral("skins[0]: no joints"));
    bad.error().file = "x.gltf";
    QCOMPARE(QString::fromStdString(bad.error().toString()), QStringLiteral("x.gltf: skins[0]: no joints"));
}

void TestResult::moveOnlyValue()
{
    Result<std::unique_ptr<int>> r = std::make_unique<int>(7);
    QVERIFY(r.ok());
    std::unique_ptr<int> taken = std::move(r).value();
    QCOMPARE(*taken, 7);
}

void TestResult::voidResult()
{
    Result<void> ok;
    QVERIFY(ok.ok());
    Result<void> failed = Error{"out.glb", "", "cannot write"};
    QVERIFY(!failed.ok());
    QCOMPARE(QString::fromStdString(failed.error().toString()), QStringLiteral("out.glb: cannot write"));
}

QTEST_GUILESS_MAIN(TestResult)
#include "test_result.moc"
