#include "ui/diagnostics/stall_detector.h"

#include <algorithm>

namespace rigscope::ui {

StallDetector::StallDetector(QObject* parent, int intervalMs) : QObject(parent)
{
    m_timer.setInterval(intervalMs);
    m_timer.setTimerType(Qt::PreciseTimer);
    connect(&m_timer, &QTimer::timeout, this, &StallDetector::beat);
}

void StallDetector::start()
{
    m_report = StallReport{};
    m_clock.start();
    m_lastBeatNs = 0;
    m_firstExcludedNs = m_lastExcludedNs = m_excluded ? m_excluded() : 0;
    m_timer.start();
}

void StallDetector::stop()
{
    beat();
    m_timer.stop();
}

void StallDetector::beat()
{
    const qint64 now = m_clock.nsecsElapsed();
    const qint64 excludedNow = m_excluded ? m_excluded() : 0;
    const double gapMs = double(now - m_lastBeatNs) / 1e6 - double(m_timer.interval());
    const double excludedMs = double(excludedNow - m_lastExcludedNs) / 1e6;
    m_report.longestRawGapMs = std::max(m_report.longestRawGapMs, gapMs);
    m_report.longestStallMs = std::max(m_report.longestStallMs, gapMs - excludedMs);
    m_report.longestExcludedMs = std::max(m_report.longestExcludedMs, excludedMs);
    m_report.excludedMs = double(excludedNow - m_firstExcludedNs) / 1e6;
    ++m_report.beats;
    m_lastBeatNs = now;
    m_lastExcludedNs = excludedNow;
}

} // namespace rigscope::ui
