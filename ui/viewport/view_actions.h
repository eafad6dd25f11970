#pragma once
// The viewport's View menu actions: Frame Selection (F), Frame All (Home), the view angles Front (1),
// Side (3), Top (7) and Perspective (0: the default three-quarter view, perspective projection), the
// Orthographic toggle (5), Show Helper Bones and Show Legend. The camera keys are widget shortcuts of the
// viewport (they act while it has the focus: elsewhere F and digits are text), the menu always works.
// Blender's numeric-keypad layout: the keypad's digits work too.

class QMenu;

namespace rigscope::ui {

class ViewportWidget;

// Adds the actions to `menu` (and the keyed ones to `viewport`); both own nothing new but the actions,
// which are children of `viewport`.
void addViewportActions(QMenu& menu, ViewportWidget& viewport);

} // namespace rigscope::ui
