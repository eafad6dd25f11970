// RigScope's core meep pass (reduceMeep) against three.js's KeyframeTrack.optimize() on tracks no glTF
// file can hold (same-time keys: the i == 1 rule, runs of equal times, equal times at the end), so the
// CLI cross-check cannot reach them. The expected results in meep_three_golden.json were made by three.js
// (make_meep_golden.mjs; CTest's crosscheck_meep_golden_current checks the file is still what it gives).
#include "core/optimize/keyframe_reduction.h"
#include "tests/support/test_support.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtTest>

#include <vector>

using namespace rigscope;

namespace {

std::vector<float> floats(const QJsonValue& value)
{
    std::vector<float> out;
    for (const QJsonValue& v : value.toArray())
        out.push_back(float(v.toDouble()));
    return out;
}

QString list(const std::vector<float>& v, std::size_t count)
{
    QStringList parts;
    for (std::size_t i = 0; i < count && i < v.size(); ++i)
        parts << QString::number(v[i]);
    return parts.join(QLatin1Char(','));
}

} // namespace

class TestCrosscheckMeepGolden : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void matchesThree_data();
    void matchesThree();
};

void TestCrosscheckMeepGolden::matchesThree_data()
{
    QFile file(QStringLiteral(RIGSCOPE_SOURCE_DIR "/tests/crosscheck/meep_three_golden.json"));
    QVERIFY2(file.open(QIODevice::ReadOnly), qPrintable(file.fileName()));
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &error);
    QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(error.errorString()));
    const QJsonArray cases = doc.object().value(QStringLiteral("cases")).toArray();
    QVERIFY(cases.size() >= 100);

    QTest::addColumn<QJsonObject>("track");
    for (qsizetype i = 0; i < cases.size(); ++i)
        QTest::newRow(qPrintable(QStringLiteral("case %1").arg(i))) << cases[i].toObject();
}

void TestCrosscheckMeepGolden::matchesThree()
{
    QFETCH(QJsonObject, track);
    std::vector<float> times = floats(track.value(QStringLiteral("times")));
    std::vector<float> values = floats(track.value(QStringLiteral("values")));
    const std::size_t stride = std::size_t(track.value(QStringLiteral("stride")).toInt());
    const bool smooth = track.value(QStringLiteral("smooth")).toBool();
    const std::vector<float> keptTimes = floats(track.value(QStringLiteral("keptTimes")));
    const std::vector<float> keptValues = floats(track.value(QStringLiteral("keptValues")));
    QCOMPARE(values.size(), times.size() * stride);
    const std::vector<float> inputTimes = times;

    ReductionCounts removed;
    const std::size_t kept = reduceMeep(times.data(), values.data(), times.size(), stride, smooth, removed);

    QVERIFY2(kept == keptTimes.size(), qPrintable(QStringLiteral("input times [%1] stride %2 smooth %3: rigscope keeps "
                                                                 "[%4], three.js [%5]")
                                                      .arg(list(inputTimes, inputTimes.size()))
                                                      .arg(stride)
                                                      .arg(smooth)
                                                      .arg(list(times, kept), list(keptTimes, keptTimes.size()))));
    QCOMPARE(removed.sameTime + removed.constant, inputTimes.size() - kept);
    for (std::size_t k = 0; k < kept; ++k)
        QCOMPARE(times[k], keptTimes[k]);
    for (std::size_t k = 0; k < kept * stride; ++k)
        QCOMPARE(values[k], keptValues[k]);
}

QTEST_GUILESS_MAIN(TestCrosscheckMeepGolden)
#include "test_crosscheck_meep_golden.moc"
