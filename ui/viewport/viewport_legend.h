#pragma once
// The legend painted over the viewport (with QPainter, after the GL drawing): one swatch and name per
// colour in use, and, while a joint is selected, the weight heat map's ramp from 0 to 1. Painting only:
// the viewport says which entries are in use.

#include <QColor>
#include <QList>
#include <QRect>
#include <QString>

class QPainter;

namespace rigscope::ui {

struct LegendEntry {
    QString label;
    QColor color;
};

struct LegendContent {
    QList<LegendEntry> entries;
    bool heatRamp = false; // draw the ramp from rampFrom (weight 0) to rampTo (weight 1)
    QColor rampFrom;
    QColor rampTo;
};

// Paints `content` in a translucent box at the bottom-left corner of `area`. Nothing when it is empty.
void paintViewportLegend(QPainter& painter, const QRect& area, const LegendContent& content);

} // namespace rigscope::ui
