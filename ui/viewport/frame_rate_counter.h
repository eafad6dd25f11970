#pragma once
// Counts the frames a view really painted in the last second, from the paint times themselves: no
// estimate from one frame's duration, and nothing when nothing was painted (an idle view has no frame
// rate). Times are milliseconds of one monotonic clock (QElapsedTimer); the caller passes "now".

#include <QString>
#include <QtGlobal>

#include <array>

namespace rigscope::ui {

class FrameRateCounter {
public:
    // A frame finished painting at `nowMs`.
    void framePainted(qint64 nowMs);
    // Frames painted in (nowMs - 1000, nowMs]. Counts up to kCapacity frames (faster is reported as that).
    int framesInLastSecond(qint64 nowMs) const;

    // "60 fps"; "— fps" below two frames in the last second (idle: a single repaint is no rate).
    static QString format(int framesInLastSecond);

    static constexpr int kCapacity = 512;

private:
    std::array<qint64, kCapacity> m_times{}; // a ring of the latest paint times
    int m_next = 0;
    int m_count = 0;
};

} // namespace rigscope::ui
