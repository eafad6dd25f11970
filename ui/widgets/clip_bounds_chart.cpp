#include "ui/widgets/clip_bounds_chart.h"

#include <QChart>
#include <QLegend>
#include <QLineSeries>
#include <QMouseEvent>
#include <QPen>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace rigscope::ui {

ClipBoundsChart::ClipBoundsChart(QWidget* parent)
    : QChartView(new QChart, parent), m_radius(new QLineSeries), m_outside(new QLineSeries), m_cursor(new QLineSeries),
      m_time(new QValueAxis), m_metres(new QValueAxis), m_percent(new QValueAxis)
{
    // The chart goes to the constructor: setChart() would release (not delete) QChartView's default chart.
    QChart* chart = this->chart();
    chart->setMargins(QMargins(2, 2, 2, 2));
    // The axis titles name both lines and their units; a legend would take the little height a dock has.
    chart->legend()->hide();
    m_radius->setName(tr("sphere radius (m)"));
    m_outside->setName(tr("outside bind box (%)"));
    m_cursor->setName(tr("now"));
    m_radius->setColor(QColor(0x20, 0x9f, 0xdf));
    m_outside->setColor(QColor(0x99, 0xca, 0x53));
    m_cursor->setPen(QPen(QColor(0x90, 0x90, 0x90), 1.0, Qt::DashLine));
    for (QLineSeries* line : {m_radius, m_outside, m_cursor})
        chart->addSeries(line);
    m_time->setTitleText(tr("time (s)"));
    m_time->setLabelFormat(QStringLiteral("%.2f"));
    m_metres->setTitleText(tr("sphere radius (m)"));
    m_metres->setLabelFormat(QStringLiteral("%.3f"));
    m_percent->setTitleText(tr("outside bind box (%)"));
    m_percent->setLabelFormat(QStringLiteral("%.0f"));
    m_percent->setRange(0.0, 100.0);
    QFont small = m_time->titleFont();
    small.setPointSizeF(small.pointSizeF() * 0.85);
    for (QValueAxis* axis : {m_time, m_metres, m_percent}) {
        axis->setTitleFont(small);
        axis->setLabelsFont(small);
        axis->setTickCount(5);
    }
    m_metres->setTitleBrush(QColor(0x20, 0x9f, 0xdf));
    m_percent->setTitleBrush(QColor(0x99, 0xca, 0x53));
    chart->addAxis(m_time, Qt::AlignBottom);
    chart->addAxis(m_metres, Qt::AlignLeft);
    chart->addAxis(m_percent, Qt::AlignRight);
    for (QLineSeries* line : {m_radius, m_cursor}) {
        line->attachAxis(m_time);
        line->attachAxis(m_metres);
    }
    m_outside->attachAxis(m_time);
    m_outside->attachAxis(m_percent);
    setRenderHint(QPainter::Antialiasing);
    setMinimumSize(320, 150);
    setToolTip(tr("Click or drag to seek"));
    setSeries(nullptr, 0.0f);
}

void ClipBoundsChart::setSeries(const ClipSeries* series, float duration)
{
    QList<QPointF> radius, outside;
    double low = 0.0, high = 0.0;
    bool any = false;
    if (series) {
        radius.reserve(qsizetype(series->size()));
        outside.reserve(qsizetype(series->size()));
        for (std::size_t i = 0; i < series->size(); ++i) {
            const double r = series->sphereRadius[i];
            if (!std::isfinite(r))
                continue;
            radius.append(QPointF(series->times[i], r));
            outside.append(QPointF(series->times[i], 100.0 * double(series->outsideBindPose[i])));
            low = any ? std::min(low, r) : r;
            high = any ? std::max(high, r) : r;
            any = true;
        }
    }
    m_radius->replace(radius);
    m_outside->replace(outside);
    m_duration = series ? std::max(duration, 0.0f) : 0.0f;
    m_time->setRange(0.0, m_duration > 0.0f ? double(m_duration) : 1.0);
    // A little room above and below, so a constant radius is a visible line, not the frame's edge.
    const double pad = any ? std::max(0.05 * (high - low), 1e-3 * std::max(high, 1e-3)) : 0.5;
    m_metres->setRange(any ? std::max(0.0, low - pad) : 0.0, any ? high + pad : 1.0);
    m_metres->applyNiceNumbers(); // round tick values: readable labels
    updateCursor();
}

void ClipBoundsChart::setCursorTime(float seconds)
{
    m_cursorTime = std::clamp(std::isfinite(seconds) ? seconds : 0.0f, 0.0f, m_duration);
    updateCursor();
}

void ClipBoundsChart::updateCursor()
{
    m_cursorTime = std::clamp(m_cursorTime, 0.0f, m_duration);
    if (m_radius->count() == 0) {
        m_cursor->clear();
        return;
    }
    m_cursor->replace(QList<QPointF>{QPointF(m_cursorTime, m_metres->min()), QPointF(m_cursorTime, m_metres->max())});
}

QPoint ClipBoundsChart::positionOfTime(float seconds) const
{
    const double middle = 0.5 * (m_metres->min() + m_metres->max());
    const QPointF scene = chart()->mapToPosition(QPointF(seconds, middle), m_radius);
    return mapFromScene(scene);
}

void ClipBoundsChart::seekTo(const QPointF& position)
{
    if (m_radius->count() == 0)
        return;
    const QPointF value = chart()->mapToValue(mapToScene(position.toPoint()), m_radius);
    Q_EMIT seekRequested(std::clamp(float(value.x()), 0.0f, m_duration));
}

void ClipBoundsChart::mousePressEvent(QMouseEvent* event)
{
    if (event->button() == Qt::LeftButton) {
        seekTo(event->position());
        event->accept();
        return;
    }
    QChartView::mousePressEvent(event);
}

void ClipBoundsChart::mouseMoveEvent(QMouseEvent* event)
{
    if (event->buttons() & Qt::LeftButton) {
        seekTo(event->position());
        event->accept();
        return;
    }
    QChartView::mouseMoveEvent(event);
}

} // namespace rigscope::ui
