#pragma once
// View > Previous Frame (,) and Next Frame (.): one frame of the clip back or forward (pausing playback,
// clamped to the clip), from anywhere in the window (text fields keep the characters: Qt lets a focused
// line edit take printable keys before window shortcuts). Enabled while a clip is chosen.

class QMenu;
class QWidget;

namespace rigscope::ui {

class AnimationController;

// The actions are children of `window` and added to `menu`; `controller` must outlive them.
void addFrameStepActions(QMenu& menu, AnimationController& controller, QWidget& window);

} // namespace rigscope::ui
