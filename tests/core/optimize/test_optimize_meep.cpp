// `meep`: the seed's optimizer (three.js KeyframeTrack.optimize rules) on hand-worked sequences.
#include "core/optimize/keyframe_optimizer.h"
#include "core/optimize/keyframe_reduction.h"
#include "tests/core/optimize/optimize_fixtures.h"
#include "tests/support/test_support.h"

#include <cmath>
#include <limits>

using namespace rigscope;

Q_DECLARE_METATYPE(std::vector<float>)

namespace {

const float kNaN = std::numeric_limits<float>::quiet_NaN();

} // namespace

class TestOptimizeMeep : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void handWorked_data();
    void handWorked();
    void inPlaceLeavesPrefix();
    void throughOptimizer();
    void cubicIsSmooth();
    void maxErrorOfARamp();
};

void TestOptimizeMeep::handWorked_data()
{
    QTest::addColumn<std::vector<float>>("times");
    QTest::addColumn<std::vector<float>>("values");
    QTest::addColumn<int>("stride");
    QTest::addColumn<bool>("smooth");
    QTest::addColumn<std::vector<float>>("expectedTimes");
    QTest::addColumn<std::vector<float>>("expectedValues");
    QTest::addColumn<int>("sameTime");
    QTest::addColumn<int>("constant");

    using V = std::vector<float>;
    QTest::newRow("empty") << V{} << V{} << 1 << false << V{} << V{} << 0 << 0;
    QTest::newRow("one key") << V{0} << V{5} << 1 << false << V{0} << V{5} << 0 << 0;
    QTest::newRow("two equal keys stay") << V{0, 1} << V{5, 5} << 1 << false << V{0, 1} << V{5, 5} << 0 << 0;
    QTest::newRow("constant run") << V{0, 1, 2, 3, 4} << V{0, 0, 0, 0, 1} << 1 << false << V{0, 3, 4} << V{0, 0, 1} << 0
                                  << 2;
    QTest::newRow("all constant keeps ends")
        << V{0, 1, 2, 3} << V{2, 2, 2, 2} << 1 << false << V{0, 3} << V{2, 2} << 0 << 2;
    QTest::newRow("plateau keeps its edges")
        << V{0, 1, 2, 3, 4, 5} << V{0, 1, 1, 1, 1, 0} << 1 << false << V{0, 1, 4, 5} << V{0, 1, 1, 0} << 0 << 2;
    // i == 1 and times[1] == times[0]: key 1 goes even though its value differs.
    QTest::newRow("i==1 same time as first")
        << V{0, 0, 1, 2} << V{1, 2, 3, 4} << 1 << false << V{0, 1, 2} << V{1, 3, 4} << 1 << 0;
    // The earlier key of a same-time pair goes: the jump becomes a ramp.
    QTest::newRow("same time as next") << V{0, 1, 1, 2} << V{0, 0, 5, 5} << 1 << false << V{0, 1, 2} << V{0, 5, 5} << 1
                                       << 0;
    // Key 2 has the first key's time but i != 1: the rule does not apply, and key 2's value differs from
    // its original neighbour key 1, so it stays.
    QTest::newRow("triple at start") << V{0, 0, 0, 1} << V{1, 2, 3, 4} << 1 << false << V{0, 0, 1} << V{1, 3, 4} << 1
                                     << 0;
    // Key 2's original neighbour (key 1, value 7, dropped for its time) is compared, not the last kept key
    // (key 0, value 0): key 2 stays, key 3 goes.
    QTest::newRow("original neighbours") << V{0, 1, 1, 2, 3} << V{0, 7, 0, 0, 0} << 1 << false << V{0, 1, 3}
                                         << V{0, 0, 0} << 1 << 1;
    QTest::newRow("duplicate at the end")
        << V{0, 1, 2, 2} << V{0, 1, 2, 2} << 1 << false << V{0, 1, 2} << V{0, 1, 2} << 1 << 0;
    QTest::newRow("last key always kept")
        << V{0, 1, 2, 2, 2} << V{0, 1, 2, 3, 4} << 1 << false << V{0, 1, 2} << V{0, 1, 4} << 2 << 0;
    QTest::newRow("vec3 one component differs") << V{0, 1, 2} << V{1, 2, 3, 1, 2, 4, 1, 2, 3} << 3 << false
                                                << V{0, 1, 2} << V{1, 2, 3, 1, 2, 4, 1, 2, 3} << 0 << 0;
    QTest::newRow("vec3 constant") << V{0, 1, 2, 3} << V{1, 2, 3, 1, 2, 3, 1, 2, 3, 4, 5, 6} << 3 << false << V{0, 2, 3}
                                   << V{1, 2, 3, 1, 2, 3, 4, 5, 6} << 0 << 1;
    // q and -q are the same rotation but not the same numbers: meep compares numbers.
    QTest::newRow("quat sign flip kept") << V{0, 1, 2} << V{0, 0, 0, 1, 0, 0, 0, -1, 0, 0, 0, 1} << 4 << false
                                         << V{0, 1, 2} << V{0, 0, 0, 1, 0, 0, 0, -1, 0, 0, 0, 1} << 0 << 0;
    QTest::newRow("quat constant") << V{0, 1, 2} << V{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1} << 4 << false << V{0, 2}
                                   << V{0, 0, 0, 1, 0, 0, 0, 1} << 0 << 1;
    QTest::newRow("negative zero equals zero")
        << V{0, 1, 2} << V{0.0f, -0.0f, 0.0f} << 1 << false << V{0, 2} << V{0, 0} << 0 << 1;
    QTest::newRow("NaN never equal") << V{0, 1, 2} << V{kNaN, kNaN, kNaN} << 1 << false << V{0, 1, 2}
                                     << V{kNaN, kNaN, kNaN} << 0 << 0;
    QTest::newRow("smooth skips value test")
        << V{0, 1, 2, 3} << V{1, 1, 1, 1} << 1 << true << V{0, 1, 2, 3} << V{1, 1, 1, 1} << 0 << 0;
    QTest::newRow("smooth drops same time")
        << V{0, 1, 1, 2} << V{1, 2, 3, 4} << 1 << true << V{0, 1, 2} << V{1, 3, 4} << 1 << 0;
    // CUBICSPLINE records: stride 3 * components moves whole [in, value, out] records.
    QTest::newRow("smooth record stride 3")
        << V{0, 0, 1} << V{1, 2, 3, 4, 5, 6, 7, 8, 9} << 3 << true << V{0, 1} << V{1, 2, 3, 7, 8, 9} << 1 << 0;
}

static bool sameFloats(const std::vector<float>& a, const float* b, std::size_t n)
{
    if (a.size() != n)
        return false;
    for (std::size_t i = 0; i < n; ++i)
        if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i]))))
            return false;
    return true;
}

void TestOptimizeMeep::handWorked()
{
    QFETCH(std::vector<float>, times);
    QFETCH(std::vector<float>, values);
    QFETCH(int, stride);
    QFETCH(bool, smooth);
    QFETCH(std::vector<float>, expectedTimes);
    QFETCH(std::vector<float>, expectedValues);
    QFETCH(int, sameTime);
    QFETCH(int, constant);

    ReductionCounts removed;
    const std::size_t kept =
        reduceMeep(times.data(), values.data(), times.size(), std::size_t(stride), smooth, removed);
    QCOMPARE(kept, expectedTimes.size());
    QVERIFY(sameFloats(expectedTimes, times.data(), kept));
    QVERIFY(sameFloats(expectedValues, values.data(), kept * std::size_t(stride)));
    QCOMPARE(int(removed.sameTime), sameTime);
    QCOMPARE(int(removed.constant), constant);
    QCOMPARE(removed.sameTime + removed.constant + kept, times.size());
}

void TestOptimizeMeep::inPlaceLeavesPrefix()
{
    // The compaction is in place: the same arrays hold the result at their front.
    std::vector<float> times{0, 1, 2, 3, 4, 5};
    std::vector<float> values{0, 0, 0, 1, 1, 1};
    const float* t = times.data();
    ReductionCounts removed;
    const std::size_t kept = reduceMeep(times.data(), values.data(), times.size(), 1, false, removed);
    QCOMPARE(kept, std::size_t(4));
    QCOMPARE(times.data(), t);
    QCOMPARE((std::vector<float>(times.begin(), times.begin() + 4)), (std::vector<float>{0, 2, 3, 5}));
    QCOMPARE((std::vector<float>(values.begin(), values.begin() + 4)), (std::vector<float>{0, 0, 1, 1}));
}

void TestOptimizeMeep::throughOptimizer()
{
    Channel c = test::makeChannel(AnimationPath::Translation, Interpolation::Linear, 3, {0, 1, 2, 3, 3, 4},
                                  {0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 2, 2, 2, 2, 2, 2});
    KeyframeOptimizer optimizer({OptimizeMode::Meep, {}});
    const TrackStats s = optimizer.optimizeChannel(c);
    QCOMPARE(s.keysBefore, std::uint64_t(6));
    QCOMPARE(s.keysAfter, std::uint64_t(4));
    QCOMPARE(s.removedConstant, std::uint64_t(1));
    QCOMPARE(s.removedSameTime, std::uint64_t(1));
    QCOMPARE(s.removedByTolerance, std::uint64_t(0));
    QCOMPARE(c.times, (std::vector<float>{0, 2, 3, 4}));
    QCOMPARE(c.values.size(), std::size_t(12));
    QCOMPARE(s.bytesBefore, std::uint64_t(6 * 4 + 18 * 4));
    QCOMPARE(s.bytesAfter, std::uint64_t(4 * 4 + 12 * 4));
}

void TestOptimizeMeep::cubicIsSmooth()
{
    // A CUBICSPLINE track: constant records are all kept (no value test), same-time keys go with their
    // whole [in, value, out] record.
    std::vector<float> record{0, 0, 0, 1, 1, 1, 0, 0, 0};
    std::vector<float> values;
    for (int k = 0; k < 5; ++k)
        values.insert(values.end(), record.begin(), record.end());
    values[4 * 9 + 3] = 9.0f; // last key's value differs
    Channel c = test::makeChannel(AnimationPath::Scale, Interpolation::CubicSpline, 3, {0, 1, 2, 2, 3}, values);
    KeyframeOptimizer optimizer({OptimizeMode::Meep, {}});
    const TrackStats s = optimizer.optimizeChannel(c);
    QCOMPARE(s.keysAfter, std::uint64_t(4));
    QCOMPARE(s.removedSameTime, std::uint64_t(1));
    QCOMPARE(s.removedConstant, std::uint64_t(0));
    QCOMPARE(c.values.size(), std::size_t(4 * 9));
    QCOMPARE(c.values[3 * 9 + 3], 9.0f);
}

void TestOptimizeMeep::maxErrorOfARamp()
{
    // meep drops the earlier key of a jump at t = 1 (0 -> 4): just before t = 1 the curve was 0 and now
    // ramps towards 4; the measured error at the segment midpoint t = 0.5 is 2.
    Channel c = test::makeChannel(AnimationPath::Weights, Interpolation::Linear, 1, {0, 1, 1, 2}, {0, 0, 4, 4});
    KeyframeOptimizer optimizer({OptimizeMode::Meep, {}});
    const TrackStats s = optimizer.optimizeChannel(c);
    QCOMPARE(s.keysAfter, std::uint64_t(3));
    QCOMPARE(s.maxError, 2.0);
}

QTEST_GUILESS_MAIN(TestOptimizeMeep)
#include "test_optimize_meep.moc"
