// The Bounds panel's clip-wide numbers and plot on the bundled sample: the clip bounds are the core's
// (and the CLI's) for the clip, computed on a worker with "computing…" meanwhile, a newer clip supersedes
// an older one; the plot holds the core series, its values are FrameEvaluator's at their times, its
// cursor follows the time and a click seeks; the LOD readout gives px and px^2 apart.

#include "core/animation/sample_times.h"
#include "core/evaluation/clip_bounds.h"
#include "tests/support/test_support.h"
#include "tests/ui/fake_user_interaction.h"
#include "ui/animation/animation_controller.h"
#include "ui/animation/clip_analysis.h"
#include "ui/document/character_document.h"
#include "ui/main_window.h"
#include "ui/panels/bounds_panel.h"
#include "ui/viewport/viewport_widget.h"
#include "ui/widgets/clip_bounds_chart.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineSeries>
#include <QTest>

#include <cmath>
#include <memory>

using namespace rigscope;
using namespace rigscope::ui;

namespace {

std::unique_ptr<MainWindow> openSample()
{
    auto window = std::make_unique<MainWindow>(std::make_unique<test::FakeUserInteraction>());
    if (!window->openFileAndWait(test::samplePath()) || !window->animation().waitForFrame())
        return nullptr;
    return window;
}

// Shown at a size where the plot and the viewport have room (the LOD readout needs a viewport size).
bool showWindow(MainWindow& window)
{
    window.resize(1400, 900);
    window.show();
    return QTest::qWaitForWindowExposed(&window);
}

bool sameFloat(double a, double b)
{
    return std::abs(a - b) <= 1e-6 * std::max(1.0, std::abs(b));
}

} // namespace

class TestBoundsQa : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void clipBoundsAreTheCoresAndTheClis();
    void newerClipSupersedes();
    void plotHoldsTheSeriesAndSeeks();
    void lodReadoutUnits();
};

void TestBoundsQa::clipBoundsAreTheCoresAndTheClis()
{
    const std::unique_ptr<MainWindow> window = openSample();
    QVERIFY(window);
    BoundsPanel* panel = window->boundsPanel();
    QVERIFY(panel->clipSummary().contains(QStringLiteral("rest pose")));
    window->animation().setClip(0);
    // Asked at once, answered later: the readout says so meanwhile.
    QVERIFY(panel->clipAnalysis()->isBusy());
    QVERIFY2(panel->clipSummary().contains(QStringLiteral("computing…")), qPrintable(panel->clipSummary()));
    QVERIFY(panel->clipAnalysis()->waitForResult());
    const ClipAnalysisResult* result = panel->clipAnalysis()->result();
    QVERIFY(result);
    QCOMPARE(result->clip, 0);

    // The core function over the same times, through the public API.
    const OpenedCharacterPtr opened = window->document().opened();
    const Clip& clip = opened->character.clips[0];
    const std::vector<float> times = boundsSampleTimes(&clip);
    const ClipBounds core = computeClipBounds(opened->evaluation, {}, &clip, times);
    QCOMPARE(result->bounds.frames.size(), times.size());
    QCOMPARE(result->bounds.sphere.radius, core.sphere.radius);
    QCOMPARE(result->bounds.sphere.center, core.sphere.center);
    QCOMPARE(result->bounds.box.min, core.box.min);
    QCOMPARE(result->bounds.box.max, core.box.max);
    QCOMPARE(result->bounds.character.sphere.radius, core.character.sphere.radius);

    // And the command line's clip bounds for the same file and clip.
    const test::CliRun run = test::runCli({QStringLiteral("bounds"), test::samplePath(), QStringLiteral("--clip"),
                                           QStringLiteral("0"), QStringLiteral("--json")});
    QVERIFY(run.finished);
    QCOMPARE(run.exitCode, 0);
    const QJsonObject clipBounds =
        QJsonDocument::fromJson(run.out).object().value(QStringLiteral("clipBounds")).toObject();
    const QJsonObject sphere = clipBounds.value(QStringLiteral("sphere")).toObject();
    QVERIFY(sameFloat(result->bounds.sphere.radius, sphere.value(QStringLiteral("radius")).toDouble()));
    const QJsonArray max = clipBounds.value(QStringLiteral("aabb")).toObject().value(QStringLiteral("max")).toArray();
    QCOMPARE(max.size(), 3);
    for (int axis = 0; axis < 3; ++axis)
        QVERIFY(sameFloat(result->bounds.box.max[axis], max[axis].toDouble()));
    const double characterRadius = clipBounds.value(QStringLiteral("character"))
                                       .toObject()
                                       .value(QStringLiteral("sphere"))
                                       .toObject()
                                       .value(QStringLiteral("radius"))
                                       .toDouble();
    QVERIFY(sameFloat(result->bounds.character.sphere.radius, characterRadius));

    // The panel shows those numbers, in metres.
    const QString shown = panel->clipSummary();
    QVERIFY2(shown.contains(QStringLiteral("sphere r %1 m").arg(double(core.sphere.radius), 0, 'f', 3)),
             qPrintable(shown));
    QVERIFY2(shown.contains(QStringLiteral("%1 samples").arg(times.size())), qPrintable(shown));
    QVERIFY(!shown.contains(QStringLiteral("computing")));
}

void TestBoundsQa::newerClipSupersedes()
{
    const std::unique_ptr<MainWindow> window = openSample();
    QVERIFY(window);
    ClipAnalysis* analysis = window->boundsPanel()->clipAnalysis();
    int finished = 0;
    connect(analysis, &ClipAnalysis::finished, this, [&] { ++finished; });
    window->animation().setClip(1);
    window->animation().setClip(2);
    QVERIFY(analysis->waitForResult());
    QCOMPARE(analysis->result()->clip, 2);
    // The superseded clip's result never shows, not even later.
    QTest::qWait(200);
    QCOMPARE(finished, 1);
    QCOMPARE(analysis->result()->clip, 2);
    // Back to the rest pose: nothing to compute, nothing shown.
    window->animation().setClip(-1);
    QVERIFY(!analysis->isBusy());
    QVERIFY(!analysis->result());
}

void TestBoundsQa::plotHoldsTheSeriesAndSeeks()
{
    const std::unique_ptr<MainWindow> window = openSample();
    QVERIFY(window && showWindow(*window));
    AnimationController& controller = window->animation();
    BoundsPanel* panel = window->boundsPanel();
    controller.setClip(1);
    QVERIFY(panel->clipAnalysis()->waitForResult());
    const ClipAnalysisResult* result = panel->clipAnalysis()->result();
    QVERIFY(result);
    const ClipSeries& series = result->series;
    QCOMPARE(series.size(), std::size_t(ClipAnalysis::kSeriesSamples));
    ClipBoundsChart* chart = panel->chart();
    QCOMPARE(chart->radiusLine()->count(), ClipAnalysis::kSeriesSamples);
    QCOMPARE(chart->outsideLine()->count(), ClipAnalysis::kSeriesSamples);
    const float duration = controller.duration();
    QCOMPARE(chart->duration(), duration);

    // Two samples against FrameEvaluator at their times (a fresh evaluator each).
    const OpenedCharacterPtr opened = window->document().opened();
    const Clip& clip = opened->character.clips[1];
    for (const int i : {37, ClipAnalysis::kSeriesSamples - 1}) {
        FrameEvaluator evaluator(opened->evaluation);
        PosedFrame frame = evaluator.makeFrame();
        const FrameBounds& alone = evaluator.evaluate(&clip, series.times[std::size_t(i)], frame);
        QVERIFY(sameFloat(series.sphereRadius[std::size_t(i)], alone.sphere.radius));
        QCOMPARE(series.outsideBindPose[std::size_t(i)], alone.outsideBindPose);
        const QPointF plotted = chart->radiusLine()->at(i);
        QCOMPARE(plotted.x(), double(series.times[std::size_t(i)]));
        QVERIFY(sameFloat(plotted.y(), alone.sphere.radius));
        QVERIFY(sameFloat(chart->outsideLine()->at(i).y(), 100.0 * double(alone.outsideBindPose)));
    }

    // The cursor follows the time.
    controller.setTime(0.25f * duration);
    QCOMPARE(chart->cursorTime(), 0.25f * duration);
    controller.setTime(duration);
    QCOMPARE(chart->cursorTime(), duration);

    // A click seeks there (to a pixel's worth of time).
    chart->show();
    QVERIFY(chart->width() > 100);
    const float target = 0.6f * duration;
    QTest::mouseClick(chart->viewport(), Qt::LeftButton, {}, chart->positionOfTime(target));
    const float pixel = duration / float(chart->width() / 2);
    QVERIFY2(std::abs(controller.time() - target) <= pixel,
             qPrintable(QStringLiteral("%1 vs %2").arg(controller.time()).arg(target)));
    QCOMPARE(chart->cursorTime(), controller.time());
}

void TestBoundsQa::lodReadoutUnits()
{
    const std::unique_ptr<MainWindow> window = openSample();
    QVERIFY(window && showWindow(*window));
    BoundsPanel* panel = window->boundsPanel();
    window->viewport()->frameAll();
    Q_EMIT window->viewport()->cameraChanged();
    const ScreenSize& size = panel->screenSize();
    QVERIFY(size.diameterPixels > 32.0);
    QVERIFY(std::abs(size.areaPixels - M_PI / 4.0 * size.diameterPixels * size.diameterPixels) <
            1e-6 * size.areaPixels);
    const QString shown = panel->summary();
    // A diameter in px and an area in px², never an area called "px".
    QVERIFY2(shown.contains(QStringLiteral("%1 px across").arg(size.diameterPixels, 0, 'f', 0)), qPrintable(shown));
    QVERIFY2(shown.contains(QStringLiteral("%1 px² area").arg(size.areaPixels, 0, 'f', 0)), qPrintable(shown));
    QVERIFY(!shown.contains(QStringLiteral("%1 px ").arg(size.areaPixels, 0, 'f', 0)));
    QVERIFY2(shown.contains(QStringLiteral("below 32 px")) && shown.contains(QStringLiteral("restarts at 40 px")),
             qPrintable(shown));
    // The stop distance: beyond the current distance while ticked, and named in metres.
    QVERIFY(panel->lod().ticking);
    const double stop = panel->stopDistance();
    QVERIFY(stop > 0.0);
    QVERIFY(shown.contains(QStringLiteral("stops beyond %1 m").arg(stop, 0, 'f', stop < 10.0 ? 2 : 1)));
    const Sphere& sphere = window->animation().frame()->frame.bounds.sphere;
    QVERIFY(glm::length(window->viewport()->camera().eye() - sphere.center) < stop);
    // Far beyond the stop distance the animation is not ticked.
    window->viewport()->camera().zoom(-60.0f);
    Q_EMIT window->viewport()->cameraChanged();
    QVERIFY(glm::length(window->viewport()->camera().eye() - sphere.center) > stop);
    QVERIFY(!panel->lod().ticking);
    QVERIFY(panel->screenSize().diameterPixels < 32.0);
}

QTEST_MAIN(TestBoundsQa)
#include "test_bounds_qa.moc"
