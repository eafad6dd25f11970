#pragma once
// The live bounds readout beside the viewport overlay: a colour legend, this frame's box and exact
// minimal sphere against the bind-pose ones, the fraction of vertices outside the bind-pose box, and the
// live sphere's projected area in pixels with the animation-LOD decision (core/lod: not ticked below the
// threshold, with hysteresis). Refreshed when the pose or the camera changes.

#include "core/lod/screen_size.h"

#include <QWidget>

class QCheckBox;
class QLabel;

namespace rigscope::ui {

class AnimationController;
class ViewportWidget;

class BoundsPanel final : public QWidget {
    Q_OBJECT
public:
    // `controller` and `viewport` must outlive the panel.
    BoundsPanel(AnimationController& controller, ViewportWidget& viewport, QWidget* parent = nullptr);

    const AnimationLod& lod() const { return m_lod; }
    const ScreenSize& screenSize() const { return m_screenSize; }
    // The readout as shown (for tests and the status bar).
    QString summary() const;
    // The bind-pose finding as shown (empty when the bind box holds the mesh).
    QString bindFinding() const;

public Q_SLOTS:
    void refresh();

private:
    AnimationController& m_controller;
    ViewportWidget& m_viewport;
    AnimationLod m_lod;
    ScreenSize m_screenSize;
    QCheckBox* m_show;
    QLabel* m_live;
    QLabel* m_bind;
    QLabel* m_outside;
    QLabel* m_character;
    QLabel* m_bindFinding; // why the bind box does not hold the mesh, in words (hidden when it does)
    QLabel* m_screen;
};

} // namespace rigscope::ui
