// `lossless`: hand-worked rules, and the sampled curve unchanged at every probed time on random and
// adversarial tracks.
//
// "Unchanged" is decided per kind of segment: LINEAR translation/scale/weights and every STEP track are
// compared bitwise (lerp between equal keys, a + u * (b - a), is exact). Where the sampler's own arithmetic
// depends on where in a segment the time falls (slerp of two equal keys computes (1-u)q + uq and normalises;
// Hermite computes h00 v + h01 v), merging two segments moves the evaluation point and the result may differ
// in the last bits although the curve is mathematically the same: there we allow 4 ulps (each side of the
// comparison rounds the weighted sum and the normalisation, up to 2 ulps each), and nothing more. Bitwise
// identity would need the sampler to return a key unchanged when both keys of a segment are equal.
#include "core/optimize/keyframe_optimizer.h"
#include "core/optimize/keyframe_reduction.h"
#include "tests/core/optimize/optimize_fixtures.h"
#include "tests/support/test_support.h"

#include <cmath>

using namespace rigscope;

Q_DECLARE_METATYPE(std::vector<float>)
Q_DECLARE_METATYPE(rigscope::Interpolation)

class TestOptimizeLossless : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void rules_data();
    void rules();
    void randomCurvesUnchanged_data();
    void randomCurvesUnchanged();
    void cubicLinearConsistentKept();
};

void TestOptimizeLossless::rules_data()
{
    QTest::addColumn<Interpolation>("interpolation");
    QTest::addColumn<int>("components");
    QTest::addColumn<std::vector<float>>("times");
    QTest::addColumn<std::vector<float>>("values");
    QTest::addColumn<std::vector<float>>("expectedTimes");
    QTest::addColumn<std::vector<float>>("expectedValues");
    QTest::addColumn<int>("sameTime");
    QTest::addColumn<int>("constant");
    using V = std::vector<float>;
    const Interpolation L = Interpolation::Linear;
    const Interpolation S = Interpolation::Step;
    const Interpolation C = Interpolation::CubicSpline;
    // A jump (same time, different values) is kept whole, unlike meep.
    QTest::newRow("jump kept") << L << 1 << V{0, 1, 1, 2} << V{0, 0, 4, 4} << V{0, 1, 1, 2} << V{0, 0, 4, 4} << 0 << 0;
    QTest::newRow("i==1 jump kept") << L << 1 << V{0, 0, 1} << V{1, 2, 3} << V{0, 0, 1} << V{1, 2, 3} << 0 << 0;
    QTest::newRow("true duplicate") << L << 1 << V{0, 1, 1, 2} << V{0, 3, 3, 5} << V{0, 1, 2} << V{0, 3, 5} << 1 << 0;
    QTest::newRow("duplicate first") << L << 1 << V{0, 0, 1} << V{2, 2, 3} << V{0, 1} << V{2, 3} << 1 << 0;
    QTest::newRow("duplicate last") << L << 1 << V{0, 1, 1} << V{2, 3, 3} << V{0, 1} << V{2, 3} << 1 << 0;
    QTest::newRow("inside a same-time run")
        << L << 1 << V{0, 1, 1, 1, 2} << V{0, 1, 7, 2, 2} << V{0, 1, 1, 2} << V{0, 1, 2, 2} << 1 << 0;
    QTest::newRow("constant run") << L << 1 << V{0, 1, 2, 3, 4} << V{0, 0, 0, 0, 1} << V{0, 3, 4} << V{0, 0, 1} << 0
                                  << 2;
    QTest::newRow("linear ramp not touched")
        << L << 1 << V{0, 1, 2} << V{0, 1, 2} << V{0, 1, 2} << V{0, 1, 2} << 0 << 0;
    // STEP holds the previous value until the next key: a key repeating it changes nothing.
    QTest::newRow("step repeat") << S << 1 << V{0, 1, 2, 3} << V{0, 0, 5, 5} << V{0, 2, 3} << V{0, 5, 5} << 0 << 1;
    QTest::newRow("vec3 constant") << L << 3 << V{0, 1, 2} << V{1, 2, 3, 1, 2, 3, 1, 2, 3} << V{0, 2}
                                   << V{1, 2, 3, 1, 2, 3} << 0 << 1;
    QTest::newRow("cubic flat zero tangents")
        << C << 1 << V{0, 1, 2} << V{0, 5, 0, 0, 5, 0, 0, 5, 0} << V{0, 2} << V{0, 5, 0, 0, 5, 0} << 0 << 1;
    QTest::newRow("cubic flat nonzero tangent")
        << C << 1 << V{0, 1, 2} << V{0, 5, 0, 0, 5, 1, 0, 5, 0} << V{0, 1, 2} << V{0, 5, 0, 0, 5, 1, 0, 5, 0} << 0 << 0;
    // A duplicate cubic key: the kept one takes the dropped key's out-tangent (the one still used).
    QTest::newRow("cubic duplicate merges tangents") << C << 1 << V{0, 1, 1, 2} << V{0, 0, 1, 2, 5, 3, 4, 5, 6, 0, 9, 0}
                                                     << V{0, 1, 2} << V{0, 0, 1, 2, 5, 6, 0, 9, 0} << 1 << 0;
}

void TestOptimizeLossless::rules()
{
    QFETCH(Interpolation, interpolation);
    QFETCH(int, components);
    QFETCH(std::vector<float>, times);
    QFETCH(std::vector<float>, values);
    QFETCH(std::vector<float>, expectedTimes);
    QFETCH(std::vector<float>, expectedValues);
    QFETCH(int, sameTime);
    QFETCH(int, constant);
    const Channel before = test::makeChannel(AnimationPath::Weights, interpolation, components, times, values);
    ReductionCounts removed;
    const std::size_t kept =
        reduceLossless(times.data(), values.data(), times.size(), std::size_t(components), interpolation, removed);
    times.resize(kept);
    values.resize(kept * (before.values.size() / before.times.size()));
    QCOMPARE(times, expectedTimes);
    QCOMPARE(values, expectedValues);
    QCOMPARE(int(removed.sameTime), sameTime);
    QCOMPARE(int(removed.constant), constant);
    const Channel after = test::makeChannel(AnimationPath::Weights, interpolation, components, times, values);
    std::mt19937 random(7);
    // Hermite arithmetic may round differently once segments merge (see the top of this file).
    const std::uint64_t allowed = interpolation == Interpolation::CubicSpline ? 4 : 0;
    QVERIFY(test::maxUlpDifference(before, after, test::probeTimes(before, random)) <= allowed);
}

void TestOptimizeLossless::randomCurvesUnchanged_data()
{
    QTest::addColumn<int>("path");
    QTest::addColumn<Interpolation>("interpolation");
    QTest::addColumn<int>("ulps");
    for (Interpolation interpolation : {Interpolation::Step, Interpolation::Linear, Interpolation::CubicSpline}) {
        for (AnimationPath path : {AnimationPath::Translation, AnimationPath::Rotation, AnimationPath::Weights}) {
            const bool exact = interpolation == Interpolation::Step ||
                               (interpolation == Interpolation::Linear && path != AnimationPath::Rotation);
            QTest::newRow(qPrintable(QStringLiteral("%1 %2").arg(toString(interpolation), toString(path))))
                << int(path) << interpolation << (exact ? 0 : 4);
        }
    }
}

void TestOptimizeLossless::randomCurvesUnchanged()
{
    QFETCH(int, path);
    QFETCH(Interpolation, interpolation);
    QFETCH(int, ulps);
    const AnimationPath p = AnimationPath(path);
    const int components = p == AnimationPath::Rotation ? 4 : (p == AnimationPath::Weights ? 2 : 3);
    const int perKey = interpolation == Interpolation::CubicSpline ? 3 * components : components;
    std::mt19937 random(1234u + unsigned(path) * 7u + unsigned(interpolation));
    // Few distinct values and repeated times: runs, duplicates, jumps and same-time triples are common.
    std::uniform_int_distribution<int> pick(0, 2);
    std::uniform_int_distribution<int> length(1, 40);
    std::uniform_int_distribution<int> advance(0, 3);
    const float palette[3][4] = {{0, 0, 0, 1}, {0.6f, 0, 0, 0.8f}, {0, -0.28f, 0.96f, 0}};
    std::uint64_t removedTotal = 0;
    std::uint64_t worst = 0;
    for (int trial = 0; trial < 400; ++trial) {
        const int n = length(random);
        std::vector<float> times;
        std::vector<float> values;
        float t = 0.0f;
        int v = pick(random);
        for (int k = 0; k < n; ++k) {
            const int step = advance(random);
            t += step == 0 ? 0.0f : 0.1f * float(step);
            if (pick(random) == 0)
                v = pick(random);
            times.push_back(t);
            for (int j = 0; j < perKey; ++j) {
                const bool tangent = interpolation == Interpolation::CubicSpline && j / components != 1;
                // Tangents mostly zero (so flat cubic runs exist), sometimes not.
                values.push_back(tangent ? (pick(random) == 0 ? 0.5f : 0.0f) : palette[v][j % components]);
            }
        }
        Channel before = test::makeChannel(p, interpolation, components, times, values);
        Channel after = before;
        KeyframeOptimizer optimizer({OptimizeMode::Lossless, {}});
        const TrackStats s = optimizer.optimizeChannel(after);
        QCOMPARE(s.keysBefore, std::uint64_t(n));
        QCOMPARE(s.keysAfter + s.removedSameTime + s.removedConstant, s.keysBefore);
        QCOMPARE(s.maxError, 0.0);
        QCOMPARE(after.values.size(), after.times.size() * std::size_t(perKey));
        removedTotal += s.keysBefore - s.keysAfter;
        const std::uint64_t d = test::maxUlpDifference(before, after, test::probeTimes(before, random));
        worst = std::max(worst, d);
        if (d > std::uint64_t(ulps)) {
            QString dump;
            for (float x : before.times)
                dump += QString::number(x) + QLatin1Char(' ');
            QFAIL(qPrintable(QStringLiteral("trial %1: %2 ulps; times %3").arg(trial).arg(d).arg(dump)));
        }
    }
    QVERIFY2(removedTotal > 0, "the adversarial tracks should contain removable keys");
    qInfo("removed %llu keys, worst difference %llu ulps", static_cast<unsigned long long>(removedTotal),
          static_cast<unsigned long long>(worst));
}

void TestOptimizeLossless::cubicLinearConsistentKept()
{
    // A cubic key lying exactly on a straight line with matching tangents is mathematically removable, but
    // float evaluation cannot prove the merged segment identical: lossless keeps it (lossy may remove it).
    Channel c = test::makeChannel(AnimationPath::Translation, Interpolation::CubicSpline, 1, {0, 1, 2},
                                  {1, 0, 1, 1, 1, 1, 1, 2, 1});
    KeyframeOptimizer optimizer({OptimizeMode::Lossless, {}});
    QCOMPARE(optimizer.optimizeChannel(c).keysAfter, std::uint64_t(3));
    Channel lossy = test::makeChannel(AnimationPath::Translation, Interpolation::CubicSpline, 1, {0, 1, 2},
                                      {1, 0, 1, 1, 1, 1, 1, 2, 1});
    KeyframeOptimizer reducer({OptimizeMode::Lossy, OptimizeTolerances::fromLinear(1e-5)});
    const TrackStats s = reducer.optimizeChannel(lossy);
    QCOMPARE(s.keysAfter, std::uint64_t(2));
    QCOMPARE(s.removedByTolerance, std::uint64_t(1));
    QVERIFY(s.maxError <= 1e-5);
}

QTEST_GUILESS_MAIN(TestOptimizeLossless)
#include "test_optimize_lossless.moc"
