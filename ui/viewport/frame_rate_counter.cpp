#include "ui/viewport/frame_rate_counter.h"

#include <QCoreApplication>

namespace rigscope::ui {

void FrameRateCounter::framePainted(qint64 nowMs)
{
    m_times[std::size_t(m_next)] = nowMs;
    m_next = (m_next + 1) % kCapacity;
    if (m_count < kCapacity)
        ++m_count;
}

int FrameRateCounter::framesInLastSecond(qint64 nowMs) const
{
    // Newest first: stop at the first paint older than a second.
    int frames = 0;
    for (int i = 0; i < m_count; ++i) {
        const qint64 t = m_times[std::size_t((m_next - 1 - i + kCapacity) % kCapacity)];
        if (t <= nowMs - 1000 || t > nowMs)
            break;
        ++frames;
    }
    return frames;
}

QString FrameRateCounter::format(int framesInLastSecond)
{
    if (framesInLastSecond < 2)
        return QCoreApplication::translate("FrameRateCounter", "— fps");
    return QCoreApplication::translate("FrameRateCounter", "%1 fps").arg(framesInLastSecond);
}

} // namespace rigscope::ui
