#include "ui/viewport/frame_rate_label.h"

#include "ui/viewport/viewport_widget.h"

namespace rigscope::ui {

FrameRateLabel::FrameRateLabel(const ViewportWidget& viewport, QWidget* parent) : QLabel(parent), m_viewport(viewport)
{
    setToolTip(tr("Frames the viewport painted in the last second; \"—\" while nothing is being redrawn"));
    // A fixed size: a status-bar label that may resize makes the whole window lay out again at every text.
    setFixedSize(fontMetrics().horizontalAdvance(QStringLiteral("000 fps")) + 8, sizeHint().height());
    setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    m_timer.setInterval(500);
    connect(&m_timer, &QTimer::timeout, this, &FrameRateLabel::refresh);
    m_timer.start();
    refresh();
}

void FrameRateLabel::refresh()
{
    setText(FrameRateCounter::format(m_viewport.framesPaintedInLastSecond()));
}

} // namespace rigscope::ui
