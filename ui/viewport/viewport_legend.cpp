#include "ui/viewport/viewport_legend.h"

#include <QCoreApplication>
#include <QFontMetrics>
#include <QLinearGradient>
#include <QPainter>

#include <algorithm>

namespace rigscope::ui {

void paintViewportLegend(QPainter& painter, const QRect& area, const LegendContent& content)
{
    if (content.entries.isEmpty() && !content.heatRamp)
        return;
    const QFontMetrics metrics(painter.font());
    const int line = metrics.height() + 2;
    const int swatch = metrics.height() - 4;
    const int padding = 6;
    const QString rampLabel = QCoreApplication::translate("ViewportLegend", "weight of the selected bone");
    const QString zero = QStringLiteral("0"), one = QStringLiteral("1");
    int textWidth = 0;
    for (const LegendEntry& entry : content.entries)
        textWidth = std::max(textWidth, metrics.horizontalAdvance(entry.label));
    const int rampWidth = 120;
    if (content.heatRamp)
        textWidth = std::max({textWidth, metrics.horizontalAdvance(rampLabel) - swatch - padding,
                              rampWidth + metrics.horizontalAdvance(zero + one) + 2 * padding - swatch - padding});
    const int rows = int(content.entries.size()) + (content.heatRamp ? 2 : 0);
    const QSize size(padding * 3 + swatch + textWidth, padding * 2 + rows * line);
    const QRect box(area.left() + 8, area.bottom() - 8 - size.height(), size.width(), size.height());

    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, false);
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(20, 22, 26, 190));
    painter.drawRect(box);
    int y = box.top() + padding;
    for (const LegendEntry& entry : content.entries) {
        painter.fillRect(QRect(box.left() + padding, y + (line - swatch) / 2, swatch, swatch), entry.color);
        painter.setPen(QColor(225, 228, 232));
        painter.drawText(QRect(box.left() + 2 * padding + swatch, y, textWidth, line), Qt::AlignVCenter, entry.label);
        y += line;
    }
    if (content.heatRamp) {
        painter.setPen(QColor(225, 228, 232));
        painter.drawText(QRect(box.left() + padding, y, box.width() - 2 * padding, line), Qt::AlignVCenter, rampLabel);
        y += line;
        const int zeroWidth = metrics.horizontalAdvance(zero);
        painter.drawText(QRect(box.left() + padding, y, zeroWidth, line), Qt::AlignVCenter, zero);
        const QRect ramp(box.left() + 2 * padding + zeroWidth, y + (line - swatch) / 2, rampWidth, swatch);
        QLinearGradient gradient(ramp.topLeft(), ramp.topRight());
        gradient.setColorAt(0.0, content.rampFrom);
        gradient.setColorAt(1.0, content.rampTo);
        painter.fillRect(ramp, gradient);
        painter.drawText(QRect(ramp.right() + padding, y, metrics.horizontalAdvance(one), line), Qt::AlignVCenter, one);
    }
    painter.restore();
}

} // namespace rigscope::ui
