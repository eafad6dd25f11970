#pragma once
// The legend painted over the viewport (with QPainter, after the GL drawing): one swatch and name per
// colour in use, and, while a joint is selected, the weight heat map's ramp from 0 to 1. Painting only:
// the viewport says which entries are in use.

#include <QColor>
#include <QFont>
#include <QImage>
#include <QList>
#include <QRect>
#include <QString>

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

// `content` drawn in a translucent box by the raster engine, as an image of exactly the box's size (null
// when there is nothing to show). The viewport puts it on its GL frame: text drawn directly on a GL paint
// device leaves GL glyph caches in the shared font engines, which Qt Charts' statics later destroy after
// the GL context is gone, crashing at exit.
QImage renderViewportLegend(const LegendContent& content, const QFont& font, qreal devicePixelRatio);

} // namespace rigscope::ui
