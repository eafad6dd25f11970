// The stall detector used by the GUI benchmark: it sees a blocked GUI thread, and it subtracts the time
// it is told to exclude. (The GUI's own stalls are measured by tests/benchmarks/gui, never here.)

#include "ui/diagnostics/stall_detector.h"

#include <QElapsedTimer>
#include <QTest>

#include <thread>

using namespace rigscope::ui;

namespace {

void blockFor(int milliseconds)
{
    QElapsedTimer clock;
    clock.start();
    while (clock.elapsed() < milliseconds)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

} // namespace

class TestStallDetector : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void seesABlockedThread()
    {
        StallDetector detector;
        detector.start();
        QTest::qWait(50);
        blockFor(250);
        QTest::qWait(50);
        detector.stop();
        QVERIFY2(detector.report().longestStallMs >= 200.0,
                 qPrintable(QString::number(detector.report().longestStallMs)));
        QVERIFY(detector.report().beats > 2);
    }

    void subtractsExcludedTime()
    {
        qint64 excluded = 0;
        StallDetector detector;
        detector.setExcludedTime([&] { return excluded; });
        detector.start();
        QTest::qWait(30);
        // 300 ms of blocking, all of it declared as excluded work (as painting is).
        QElapsedTimer clock;
        clock.start();
        blockFor(300);
        excluded += clock.nsecsElapsed();
        QTest::qWait(30);
        detector.stop();
        const StallReport& report = detector.report();
        QVERIFY(report.longestRawGapMs >= 250.0);
        QVERIFY2(report.longestStallMs <= report.longestRawGapMs - 250.0,
                 qPrintable(QStringLiteral("%1 vs raw %2").arg(report.longestStallMs).arg(report.longestRawGapMs)));
        QVERIFY(report.excludedMs >= 300.0 && report.longestExcludedMs >= 300.0);
    }
};

QTEST_MAIN(TestStallDetector)
#include "test_stall_detector.moc"
