#pragma once
// The plot of a clip's bounds over time (Qt Charts): the exact sphere's radius (metres, left axis) and the
// percentage of vertices outside the bind-pose box (right axis) at each sample of a core ClipSeries, with a
// vertical cursor at the current time. Clicking or dragging in the plot asks to seek there (seekRequested);
// the widget itself never changes the time. It only draws what it is given.

#include "core/evaluation/clip_series.h"

#include <QChartView>

class QLineSeries;
class QValueAxis;

namespace rigscope::ui {

class ClipBoundsChart final : public QChartView {
    Q_OBJECT
public:
    explicit ClipBoundsChart(QWidget* parent = nullptr);

    // Shows `series` of a clip of `duration` seconds; null clears the plot. Non-finite frames are left out.
    void setSeries(const ClipSeries* series, float duration);
    // Moves the cursor to `seconds` (clamped to the clip).
    void setCursorTime(float seconds);

    float cursorTime() const { return m_cursorTime; }
    float duration() const { return m_duration; }
    const QLineSeries* radiusLine() const { return m_radius; }
    const QLineSeries* outsideLine() const { return m_outside; }
    // The widget position (in this view's coordinates) of time `seconds` on the time axis, at mid height.
    QPoint positionOfTime(float seconds) const;

Q_SIGNALS:
    void seekRequested(float seconds);

protected:
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;

private:
    void seekTo(const QPointF& position);
    void updateCursor();

    QLineSeries* m_radius;
    QLineSeries* m_outside;
    QLineSeries* m_cursor;
    QValueAxis* m_time;
    QValueAxis* m_metres;
    QValueAxis* m_percent;
    float m_duration = 0.0f;
    float m_cursorTime = 0.0f;
};

} // namespace rigscope::ui
