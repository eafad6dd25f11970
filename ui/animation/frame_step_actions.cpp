#include "ui/animation/frame_step_actions.h"

#include "ui/animation/animation_controller.h"

#include <QAction>
#include <QMenu>

namespace rigscope::ui {

void addFrameStepActions(QMenu& menu, AnimationController& controller, QWidget& window)
{
    const struct {
        const char* text;
        Qt::Key key;
        int frames;
    } steps[] = {{QT_TRANSLATE_NOOP("rigscope::ui::AnimationController", "Pre&vious Frame"), Qt::Key_Comma, -1},
                 {QT_TRANSLATE_NOOP("rigscope::ui::AnimationController", "&Next Frame"), Qt::Key_Period, 1}};
    for (const auto& step : steps) {
        auto* action = new QAction(AnimationController::tr(step.text), &window);
        action->setShortcut(step.key);
        action->setEnabled(controller.clip() >= 0);
        const int frames = step.frames;
        QObject::connect(action, &QAction::triggered, &controller,
                         [&controller, frames] { controller.stepFrames(frames); });
        QObject::connect(&controller, &AnimationController::clipChanged, action,
                         [action](int clip) { action->setEnabled(clip >= 0); });
        menu.addAction(action);
        window.addAction(action);
    }
}

} // namespace rigscope::ui
