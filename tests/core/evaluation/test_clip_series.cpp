// The per-frame series of a clip (sphere radius, fraction outside the bind box): one entry per time, each
// equal to what a fresh FrameEvaluator gives at that time; rest pose, no times, a stop request, and a
// frame that is not finite.

#include "core/animation/sample_times.h"
#include "core/evaluation/clip_series.h"
#include "tests/core/evaluation/evaluation_rigs.h"

#include <QTest>

#include <cmath>

using namespace rigscope;

namespace {

FrameBounds evaluateAlone(const CharacterEvaluation& evaluation, const FrameEvaluatorOptions& options, const Clip* clip,
                          float time)
{
    FrameEvaluator evaluator(evaluation, options);
    PosedFrame frame = evaluator.makeFrame();
    return evaluator.evaluate(clip, time, frame);
}

} // namespace

class TestClipSeries : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void valuesAreTheFrameEvaluators_data()
    {
        QTest::addColumn<int>("meshes");
        QTest::addColumn<int>("samples");
        QTest::addColumn<QVector<int>>("selection");
        QTest::newRow("1 mesh, 50 samples") << 1 << 50 << QVector<int>{};
        QTest::newRow("3 meshes, 17 samples, mesh 1") << 3 << 17 << QVector<int>{1};
        QTest::newRow("2 meshes, 2 samples") << 2 << 2 << QVector<int>{};
    }
    void valuesAreTheFrameEvaluators()
    {
        QFETCH(int, meshes);
        QFETCH(int, samples);
        QFETCH(QVector<int>, selection);
        const Character character = test::evaluationCharacter(meshes, 7);
        const CharacterEvaluation evaluation(character);
        FrameEvaluatorOptions options;
        options.selection.assign(selection.begin(), selection.end());
        const Clip& clip = character.clips[0];
        const std::vector<float> times = evenSampleTimes(clip.duration(), samples);
        const ClipSeries series = computeClipSeries(evaluation, options, &clip, times);
        QVERIFY(!series.cancelled);
        QVERIFY(series.finite);
        QCOMPARE(series.size(), std::size_t(samples));
        QCOMPARE(series.sphereRadius.size(), std::size_t(samples));
        QCOMPARE(series.outsideBindPose.size(), std::size_t(samples));
        QCOMPARE(series.times, times);
        // Two times (the second last and the last), each against an evaluator that saw no other frame.
        for (const std::size_t i : {std::size_t(samples) - 2, std::size_t(samples) - 1}) {
            const FrameBounds alone = evaluateAlone(evaluation, options, &clip, times[i]);
            QVERIFY2(std::abs(series.sphereRadius[i] - alone.sphere.radius) <= 1e-6f * alone.sphere.radius,
                     qPrintable(QStringLiteral("t %1: %2 vs %3")
                                    .arg(times[i])
                                    .arg(series.sphereRadius[i], 0, 'g', 9)
                                    .arg(alone.sphere.radius, 0, 'g', 9)));
            QCOMPARE(series.outsideBindPose[i], alone.outsideBindPose);
        }
        // The clip moves the mesh: the series is not constant.
        const auto [low, high] = std::minmax_element(series.sphereRadius.begin(), series.sphereRadius.end());
        QVERIFY(samples < 3 || *high > *low);
    }

    void restPoseAndNoTimes()
    {
        const Character character = test::evaluationCharacter(1, 8);
        const CharacterEvaluation evaluation(character);
        const float times[] = {0.0f, 0.5f};
        const ClipSeries rest = computeClipSeries(evaluation, {}, nullptr, times);
        QCOMPARE(rest.size(), std::size_t(2));
        QCOMPARE(rest.sphereRadius[0], rest.sphereRadius[1]); // the rest pose ignores the time
        QCOMPARE(rest.outsideBindPose[0], evaluateAlone(evaluation, {}, nullptr, 0.0f).outsideBindPose);
        const ClipSeries none = computeClipSeries(evaluation, {}, &character.clips[0], {});
        QCOMPARE(none.size(), std::size_t(0));
        QVERIFY(!none.cancelled);
    }

    void stopRequestCancels()
    {
        const Character character = test::evaluationCharacter(1, 9);
        const CharacterEvaluation evaluation(character);
        const std::vector<float> times = evenSampleTimes(1.0f, 30);
        std::stop_source source;
        source.request_stop();
        const ClipSeries series = computeClipSeries(evaluation, {}, &character.clips[0], times, source.get_token());
        QVERIFY(series.cancelled);
    }

    void nonFiniteFrame()
    {
        const Character character = test::overflowingCharacter(10);
        const CharacterEvaluation evaluation(character);
        const std::vector<float> times = evenSampleTimes(1.0f, 4);
        const ClipSeries series = computeClipSeries(evaluation, {}, &character.clips[0], times);
        QVERIFY(!series.finite);
        QVERIFY(std::isinf(series.sphereRadius[0]));
    }
};

QTEST_GUILESS_MAIN(TestClipSeries)
#include "test_clip_series.moc"
