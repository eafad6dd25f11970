#include "ui/widgets/key_tick_slider.h"

#include <QPainter>
#include <QStyle>
#include <QStyleOptionSlider>

#include <algorithm>
#include <cmath>

namespace rigscope::ui {

KeyTickSlider::KeyTickSlider(QWidget* parent) : QSlider(Qt::Horizontal, parent)
{
    setMinimumWidth(kMinimumWidth);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

QSize KeyTickSlider::minimumSizeHint() const
{
    const QSize hint = QSlider::minimumSizeHint();
    return {std::max(hint.width(), kMinimumWidth), hint.height() + 4}; // room for the ticks
}

void KeyTickSlider::setKeyFractions(std::vector<float> fractions)
{
    fractions.erase(
        std::remove_if(fractions.begin(), fractions.end(), [](float f) { return !(f >= 0.0f && f <= 1.0f); }),
        fractions.end());
    m_fractions = std::move(fractions);
    update();
}

int KeyTickSlider::positionOfValue(int value) const
{
    QStyleOptionSlider option;
    initStyleOption(&option);
    const QRect groove = style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderGroove, this);
    const QRect handle = style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle, this);
    const int span = std::max(groove.width() - handle.width(), 0);
    return groove.x() + handle.width() / 2 +
           QStyle::sliderPositionFromValue(minimum(), maximum(), value, span, option.upsideDown);
}

void KeyTickSlider::paintEvent(QPaintEvent* event)
{
    QSlider::paintEvent(event);
    if (m_fractions.empty())
        return;
    QPainter painter(this);
    const QColor colour =
        isEnabled() ? QColor(255, 170, 40) : palette().color(QPalette::Disabled, QPalette::WindowText);
    painter.setPen(QPen(colour, 1));
    const int bottom = height() - 1;
    int last = -1;
    for (const float fraction : m_fractions) {
        const int x = positionOfValue(minimum() + int(std::lround(double(fraction) * (maximum() - minimum()))));
        if (x == last)
            continue; // keys closer than a pixel draw once
        painter.drawLine(x, bottom - 4, x, bottom);
        last = x;
    }
}

} // namespace rigscope::ui
