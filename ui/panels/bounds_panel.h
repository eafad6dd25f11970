#pragma once
// The bounds readout beside the viewport overlay: a colour legend, this frame's box and exact minimal
// sphere against the bind-pose ones, the fraction of vertices outside the bind-pose box, the clip-wide
// bounds of the current clip (the union box and exact clip sphere, of the skinned meshes and of the whole
// character, as `rigscope-cli bounds` gives them) with a plot of the sphere radius and the % outside over the
// clip (clicking it seeks), and the animation-LOD readout: the live sphere's projected diameter (px) and
// area (px^2), the threshold and restart diameters, and the camera distance at which the animation stops
// being ticked. Refreshed when the pose or the camera changes; the clip bounds are computed on a worker
// (ClipAnalysis) whenever the clip changes, the readout saying "computing…" meanwhile.

#include "core/lod/screen_size.h"

#include <QWidget>

class QCheckBox;
class QLabel;

namespace rigscope {
struct FrameBounds;
}

namespace rigscope::ui {

class AnimationController;
class ClipAnalysis;
class ClipBoundsChart;
class ViewportWidget;

class BoundsPanel final : public QWidget {
    Q_OBJECT
public:
    // `controller` and `viewport` must outlive the panel.
    BoundsPanel(AnimationController& controller, ViewportWidget& viewport, QWidget* parent = nullptr);

    const AnimationLod& lod() const { return m_lod; }
    const ScreenSize& screenSize() const { return m_screenSize; }
    // The camera distance (world units) at which the live sphere would stop being ticked; 0 when unknown.
    double stopDistance() const { return m_stopDistance; }
    // The readout as shown (for tests and the status bar).
    QString summary() const;
    // The clip-wide rows as shown ("computing…" while the worker runs).
    QString clipSummary() const;
    // The bind-pose finding as shown (empty when the bind box holds the mesh).
    QString bindFinding() const;
    ClipAnalysis* clipAnalysis() const { return m_clipAnalysis; }
    ClipBoundsChart* chart() const { return m_chart; }

public Q_SLOTS:
    void refresh();

private:
    void requestClipAnalysis();
    void showClipAnalysis();
    void refreshScreenSize(const FrameBounds& bounds);

    AnimationController& m_controller;
    ViewportWidget& m_viewport;
    AnimationLod m_lod;
    ScreenSize m_screenSize;
    double m_stopDistance = 0.0;
    ClipAnalysis* m_clipAnalysis;
    QCheckBox* m_show;
    QLabel* m_live;
    QLabel* m_bind;
    QLabel* m_outside;
    QLabel* m_character;
    QLabel* m_bindFinding; // why the bind box does not hold the mesh, in words (hidden when it does)
    QLabel* m_clipBounds;
    QLabel* m_clipCharacter;
    QLabel* m_screen;
    QLabel* m_lodRule;
    ClipBoundsChart* m_chart;
};

} // namespace rigscope::ui
