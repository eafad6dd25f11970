#pragma once
// Measures how long the GUI thread stops answering: a precise heartbeat timer fires every few
// milliseconds, and the longest gap between two beats beyond the interval is the longest stall. Time the
// thread spends in work that is not ours to blame (painting: under software OpenGL, drawing a 670k-triangle
// mesh is the machine's cost) can be excluded through a counter of nanoseconds, read at every beat and
// subtracted from the gap it falls in; it is reported on its own.
//
// Used by the GUI stall benchmark (tests/benchmarks/gui) and tested in tests/ui.

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <functional>

namespace rigscope::ui {

struct StallReport {
    double longestStallMs = 0.0;    // longest gap beyond the interval, excluded time subtracted
    double longestRawGapMs = 0.0;   // longest gap beyond the interval, nothing subtracted
    double excludedMs = 0.0;        // excluded time (e.g. painting) over the measurement
    double longestExcludedMs = 0.0; // the most excluded time within one gap
    int beats = 0;
};

class StallDetector final : public QObject {
    Q_OBJECT
public:
    explicit StallDetector(QObject* parent = nullptr, int intervalMs = 4);

    // A monotonic counter of nanoseconds to exclude (e.g. ViewportWidget::paintNanoseconds).
    void setExcludedTime(std::function<qint64()> nanoseconds) { m_excluded = std::move(nanoseconds); }

    void start(); // resets the report
    void stop();
    const StallReport& report() const { return m_report; }

private:
    void beat();

    QTimer m_timer;
    QElapsedTimer m_clock;
    std::function<qint64()> m_excluded;
    qint64 m_lastBeatNs = 0;
    qint64 m_lastExcludedNs = 0;
    qint64 m_firstExcludedNs = 0;
    StallReport m_report;
};

} // namespace rigscope::ui
