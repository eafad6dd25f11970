// How long the GUI thread stops answering while an artist works: drives a real MainWindow through
// opening a file, playing, scrubbing, switching clips and switching the reduction mode, with a 4 ms
// heartbeat timer (ui/diagnostics/stall_detector.h) measuring the longest gap. Time spent painting (the
// widgets and the viewport, which under xvfb is software OpenGL: the machine's cost, not ours) is excluded
// and reported apart, with the viewport's own GL drawing (paintGL up to glFinish) in its own column.
//
//   xvfb-run -a -s "-screen 0 1600x1000x24" bench_gui_stalls FILE.glb
// (make a 446k-vertex FILE with tests/benchmarks/tools/make_big_character)

#include "tests/ui/fake_user_interaction.h"
#include "ui/animation/animation_controller.h"
#include "ui/diagnostics/stall_detector.h"
#include "ui/document/character_document.h"
#include "ui/main_window.h"
#include "ui/panels/optimize_panel.h"
#include "ui/viewport/viewport_widget.h"

#include <QApplication>
#include <QComboBox>
#include <QElapsedTimer>
#include <QSurfaceFormat>

#include <cstdio>
#include <functional>

using namespace rigscope;

namespace {

void runFor(int milliseconds, const std::function<void(int)>& step = {})
{
    QElapsedTimer clock;
    clock.start();
    int i = 0;
    while (clock.elapsed() < milliseconds) {
        if (step)
            step(i++);
        QCoreApplication::processEvents(QEventLoop::AllEvents, 16);
    }
}

// Painting of every kind, timed where Qt delivers it: the window's backing-store flush (UpdateRequest, which
// paints the widgets and composites the viewport's framebuffer into the window) and paint events, also when
// sent synchronously inside another event (QWidget::repaint). Nested paints count once. Under software
// OpenGL this is the machine's drawing cost. The longest other event (its paint time taken out) names where
// a stall comes from: its type and its receiver's class.
class PaintTimingApplication final : public QApplication {
public:
    using QApplication::QApplication;
    bool notify(QObject* receiver, QEvent* event) override
    {
        const bool paint = event->type() == QEvent::UpdateRequest || event->type() == QEvent::Paint;
        if (paint ? m_paintDepth > 0 : m_depth > 0 || m_paintDepth > 0)
            return QApplication::notify(receiver, event);
        // Read before delivery: a DeferredDelete event destroys its receiver.
        const char* className = receiver->metaObject()->className();
        const int type = int(event->type());
        int& depth = paint ? m_paintDepth : m_depth;
        const qint64 paintBefore = m_paintNs;
        ++depth;
        QElapsedTimer clock;
        clock.start();
        const bool handled = QApplication::notify(receiver, event);
        const qint64 ns = clock.nsecsElapsed();
        --depth;
        if (paint) {
            m_paintNs += ns;
        } else if (ns - (m_paintNs - paintBefore) > m_longestNs) {
            m_longestNs = ns - (m_paintNs - paintBefore);
            m_longest = QStringLiteral("%1 to %2").arg(type).arg(QLatin1String(className));
        }
        return handled;
    }
    qint64 paintNanoseconds() const { return m_paintNs; }
    // The longest event delivery other than painting since the last call, as "ms (event type to class)".
    QString takeLongestEvent()
    {
        const QString text =
            QStringLiteral("%1 ms (event %2)").arg(double(m_longestNs) / 1e6, 0, 'f', 1).arg(m_longest);
        m_longestNs = 0;
        m_longest.clear();
        return text;
    }

private:
    int m_depth = 0;
    int m_paintDepth = 0;
    qint64 m_paintNs = 0;
    qint64 m_longestNs = 0;
    QString m_longest;
};

struct Phase {
    const char* name;
    std::function<void()> run;
};

} // namespace

int main(int argc, char** argv)
{
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    QSurfaceFormat::setDefaultFormat(format);
    PaintTimingApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("RigScopeBenchmarks"));
    if (argc != 2) {
        std::fputs("usage: bench_gui_stalls FILE.glb\n", stderr);
        return 2;
    }
    const QString file = QString::fromLocal8Bit(argv[1]);
    ui::MainWindow window(std::make_unique<test::FakeUserInteraction>());
    window.resize(1400, 900);
    window.show();
    runFor(500);

    ui::StallDetector detector;
    window.viewport()->setPaintTimingEnabled(true);
    detector.setExcludedTime([&] { return app.paintNanoseconds(); });
    ui::AnimationController& animation = window.animation();
    const Phase phases[] = {
        {"open",
         [&] {
             if (!window.openFileAndWait(file))
                 std::fprintf(stderr, "bench_gui_stalls: %s did not open\n", argv[1]);
             animation.waitForFrame();
             runFor(300);
         }},
        {"play 3 s",
         [&] {
             animation.setClip(0);
             animation.play();
             runFor(3000);
             animation.pause();
         }},
        {"scrub 2 s",
         [&] { runFor(2000, [&](int i) { animation.setTime(animation.duration() * float(i % 50) / 50.0f); }); }},
        {"switch clips",
         [&] {
             const int clips = int(window.document().character().clips.size());
             for (int round = 0; round < 2; ++round)
                 for (int c = 0; c < clips; ++c) {
                     animation.setClip(c);
                     runFor(150);
                 }
         }},
        {"reduction modes",
         [&] {
             QComboBox* mode = window.optimizePanel()->modeBox();
             for (int round = 0; round < 2; ++round)
                 for (int m = 0; m < mode->count(); ++m) {
                     mode->setCurrentIndex(m);
                     window.optimizePanel()->waitForAnalysis();
                     runFor(100);
                 }
         }},
    };
    std::printf("%-16s %10s %11s %10s %10s %10s %7s\n", "phase", "stall ms", "raw gap ms", "paint ms", "max paint",
                "GL ms", "paints");
    app.takeLongestEvent();
    for (const Phase& phase : phases) {
        const int paintsBefore = window.viewport()->paintCount();
        const qint64 glBefore = window.viewport()->paintNanoseconds();
        detector.start();
        phase.run();
        detector.stop();
        const ui::StallReport& r = detector.report();
        std::printf("%-16s %10.1f %11.1f %10.1f %10.1f %10.1f %7d\n", phase.name, r.longestStallMs, r.longestRawGapMs,
                    r.excludedMs, r.longestExcludedMs, double(window.viewport()->paintNanoseconds() - glBefore) / 1e6,
                    window.viewport()->paintCount() - paintsBefore);
        std::printf("    longest other event: %s\n", qPrintable(app.takeLongestEvent()));
    }
    return 0;
}
