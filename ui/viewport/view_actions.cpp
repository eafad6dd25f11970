#include "ui/viewport/view_actions.h"

#include "ui/viewport/viewport_widget.h"

#include <QAction>
#include <QMenu>

namespace rigscope::ui {

namespace {

QAction* addKeyed(QMenu& menu, ViewportWidget& viewport, const QString& text, Qt::Key key)
{
    auto* action = new QAction(text, &viewport);
    action->setShortcut(key);
    action->setShortcutContext(Qt::WidgetShortcut);
    viewport.addAction(action);
    menu.addAction(action);
    return action;
}

QAction* addToggle(QMenu& menu, ViewportWidget& viewport, const QString& text, bool checked)
{
    auto* action = new QAction(text, &viewport);
    action->setCheckable(true);
    action->setChecked(checked);
    menu.addAction(action);
    return action;
}

} // namespace

void addViewportActions(QMenu& menu, ViewportWidget& viewport)
{
    QAction* selection = addKeyed(menu, viewport, ViewportWidget::tr("Frame &Selection"), Qt::Key_F);
    selection->setStatusTip(
        ViewportWidget::tr("Frame the selected bone and the mesh it moves (the character when none is selected)"));
    QObject::connect(selection, &QAction::triggered, &viewport, &ViewportWidget::frameSelection);
    QAction* all = addKeyed(menu, viewport, ViewportWidget::tr("&Frame All"), Qt::Key_Home);
    QObject::connect(all, &QAction::triggered, &viewport, &ViewportWidget::frameAll);
    menu.addSeparator();

    using Angle = OrbitCamera::ViewAngle;
    const struct {
        const char* text;
        Qt::Key key;
        Angle angle;
    } views[] = {{QT_TRANSLATE_NOOP("rigscope::ui::ViewportWidget", "F&ront View"), Qt::Key_1, Angle::Front},
                 {QT_TRANSLATE_NOOP("rigscope::ui::ViewportWidget", "S&ide View"), Qt::Key_3, Angle::Side},
                 {QT_TRANSLATE_NOOP("rigscope::ui::ViewportWidget", "&Top View"), Qt::Key_7, Angle::Top}};
    for (const auto& view : views) {
        QAction* action = addKeyed(menu, viewport, ViewportWidget::tr(view.text), view.key);
        const Angle angle = view.angle;
        QObject::connect(action, &QAction::triggered, &viewport, [&viewport, angle] { viewport.setViewAngle(angle); });
    }
    QAction* orthographic = addToggle(menu, viewport, ViewportWidget::tr("&Orthographic"), viewport.isOrthographic());
    orthographic->setShortcut(Qt::Key_5);
    orthographic->setShortcutContext(Qt::WidgetShortcut);
    viewport.addAction(orthographic);
    QObject::connect(orthographic, &QAction::toggled, &viewport, &ViewportWidget::setOrthographic);
    QAction* perspective = addKeyed(menu, viewport, ViewportWidget::tr("&Perspective View"), Qt::Key_0);
    perspective->setStatusTip(ViewportWidget::tr("The default three-quarter view, in perspective"));
    QObject::connect(perspective, &QAction::triggered, &viewport, [&viewport, orthographic] {
        viewport.setViewAngle(Angle::ThreeQuarter);
        orthographic->setChecked(false); // toggled() switches the projection
    });
    menu.addSeparator();

    QAction* helpers =
        addToggle(menu, viewport, ViewportWidget::tr("Show &Helper Bones"), viewport.areHelperBonesVisible());
    helpers->setStatusTip(
        ViewportWidget::tr("Unskinned bones far from their parents (IK targets, poles), drawn dimmed"));
    QObject::connect(helpers, &QAction::toggled, &viewport, &ViewportWidget::setHelperBonesVisible);
    QAction* legend = addToggle(menu, viewport, ViewportWidget::tr("Show &Legend"), viewport.isLegendVisible());
    QObject::connect(legend, &QAction::toggled, &viewport, &ViewportWidget::setLegendVisible);
}

} // namespace rigscope::ui
