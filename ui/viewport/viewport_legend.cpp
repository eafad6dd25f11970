#include "ui/viewport/viewport_legend.h"

#include <QCoreApplication>
#include <QFontMetrics>
#include <QLinearGradient>
#include <QPainter>

#include <algorithm>

namespace rigscope::ui {

namespace {

struct LegendLayout {
    int line, swatch, padding = 6, textWidth = 0, rampWidth = 120;
    QString rampLabel, zero = QStringLiteral("0"), one = QStringLiteral("1");
    QSize size;
};

LegendLayout layoutLegend(const QFontMetrics& metrics, const LegendContent& content)
{
    LegendLayout l;
    l.line = metrics.height() + 2;
    l.swatch = metrics.height() - 4;
    l.rampLabel = QCoreApplication::translate("ViewportLegend", "weight of the selected bone");
    for (const LegendEntry& entry : content.entries)
        l.textWidth = std::max(l.textWidth, metrics.horizontalAdvance(entry.label));
    if (content.heatRamp)
        l.textWidth =
            std::max({l.textWidth, metrics.horizontalAdvance(l.rampLabel) - l.swatch - l.padding,
                      l.rampWidth + metrics.horizontalAdvance(l.zero + l.one) + 2 * l.padding - l.swatch - l.padding});
    const int rows = int(content.entries.size()) + (content.heatRamp ? 2 : 0);
    l.size = QSize(l.padding * 3 + l.swatch + l.textWidth, l.padding * 2 + rows * l.line);
    return l;
}

void paintLegendBox(QPainter& painter, const QRect& box, const LegendContent& content, const LegendLayout& l);

} // namespace

QImage renderViewportLegend(const LegendContent& content, const QFont& font, qreal devicePixelRatio)
{
    if (content.entries.isEmpty() && !content.heatRamp)
        return {};
    const LegendLayout layout = layoutLegend(QFontMetrics(font), content);
    QImage image(layout.size * devicePixelRatio, QImage::Format_ARGB32_Premultiplied);
    image.setDevicePixelRatio(devicePixelRatio);
    image.fill(Qt::transparent);
    QPainter painter(&image);
    painter.setFont(font);
    paintLegendBox(painter, QRect(QPoint(0, 0), layout.size), content, layout);
    return image;
}

namespace {

void paintLegendBox(QPainter& painter, const QRect& box, const LegendContent& content, const LegendLayout& l)
{
    const QFontMetrics metrics(painter.font());
    const int line = l.line, swatch = l.swatch, padding = l.padding, textWidth = l.textWidth, rampWidth = l.rampWidth;
    const QString &rampLabel = l.rampLabel, &zero = l.zero, &one = l.one;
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

} // namespace

} // namespace rigscope::ui
