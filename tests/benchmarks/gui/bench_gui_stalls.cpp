// How long the GUI thread stops answering while an artist works: drives a real MainWindow through
// opening a file, playing, scrubbing, switching clips and switching the reduction mode, with a 4 ms
// heartbeat timer (ui/diagnostics/stall_detector.h) measuring the longest gap. Time spent painting the
// viewport (software OpenGL under xvfb: the machine's cost, not ours) is excluded and reported apart.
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
    QApplication app(argc, argv);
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
    detector.setExcludedTime([&] { return window.viewport()->paintNanoseconds(); });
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
    std::printf("%-16s %14s %14s %12s %12s %8s\n", "phase", "stall ms", "raw gap ms", "paint ms", "max paint",
                "paints");
    for (const Phase& phase : phases) {
        const int paintsBefore = window.viewport()->paintCount();
        detector.start();
        phase.run();
        detector.stop();
        const ui::StallReport& r = detector.report();
        std::printf("%-16s %14.1f %14.1f %12.1f %12.1f %8d\n", phase.name, r.longestStallMs, r.longestRawGapMs,
                    r.excludedMs, r.longestExcludedMs, window.viewport()->paintCount() - paintsBefore);
    }
    return 0;
}
