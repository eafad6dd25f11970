#include "ui/panels/bounds_panel.h"

#include "ui/animation/animation_controller.h"
#include "ui/viewport/viewport_widget.h"

#include <QCheckBox>
#include <QColor>
#include <QFormLayout>
#include <QLabel>

namespace rigscope::ui {

namespace {

QString swatch(const glm::vec3& color, const QString& text)
{
    const QColor c = QColor::fromRgbF(color.r, color.g, color.b);
    return QStringLiteral("<span style=\"color:%1\">&#9632;</span> %2").arg(c.name(), text);
}

QString describe(const Aabb& box, const Sphere& sphere)
{
    if (box.isEmpty())
        return QObject::tr("none");
    const glm::vec3 size = box.size();
    return QObject::tr("box %1 x %2 x %3, sphere r %4")
        .arg(double(size.x), 0, 'f', 3)
        .arg(double(size.y), 0, 'f', 3)
        .arg(double(size.z), 0, 'f', 3)
        .arg(sphere.isEmpty() ? 0.0 : double(sphere.radius), 0, 'f', 3);
}

} // namespace

BoundsPanel::BoundsPanel(AnimationController& controller, ViewportWidget& viewport, QWidget* parent)
    : QWidget(parent), m_controller(controller), m_viewport(viewport)
{
    m_show = new QCheckBox(tr("Show bounds in the viewport"), this);
    m_show->setChecked(viewport.isBoundsVisible());
    m_live = new QLabel(this);
    m_bind = new QLabel(this);
    m_outside = new QLabel(this);
    m_screen = new QLabel(this);
    auto* layout = new QFormLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    layout->addRow(m_show);
    layout->addRow(new QLabel(swatch(ViewportWidget::kLiveBoundsColor, tr("Live (this frame)")), this), m_live);
    layout->addRow(new QLabel(swatch(ViewportWidget::kBindBoundsColor, tr("Bind pose")), this), m_bind);
    layout->addRow(tr("Outside bind box:"), m_outside);
    layout->addRow(tr("Screen size:"), m_screen);

    connect(m_show, &QCheckBox::toggled, &m_viewport, &ViewportWidget::setBoundsVisible);
    connect(&m_controller, &AnimationController::poseChanged, this, &BoundsPanel::refresh);
    connect(&m_viewport, &ViewportWidget::cameraChanged, this, &BoundsPanel::refresh);
    refresh();
}

void BoundsPanel::refresh()
{
    const PoseBounds& bounds = m_controller.pose().bounds();
    m_live->setText(describe(bounds.box, bounds.sphere));
    m_bind->setText(describe(bounds.bindBox, bounds.bindSphere));
    m_outside->setText(tr("%1 % of the vertices").arg(double(bounds.outsideBindPose) * 100.0, 0, 'f', 1));
    if (bounds.sphere.isEmpty() || m_viewport.width() <= 0 || m_viewport.height() <= 0) {
        m_screenSize = ScreenSize{};
        m_screen->setText(tr("no skinned mesh"));
        return;
    }
    const glm::vec2 pixels(float(m_viewport.width()), float(m_viewport.height()));
    m_screenSize = projectedSphereArea(bounds.sphere, m_viewport.viewMatrix(), m_viewport.projectionMatrix(), pixels,
                                       m_viewport.camera().nearPlane());
    const bool ticking = m_lod.update(m_screenSize);
    const QString area = m_screenSize.reachesBehind ? tr("reaches behind the camera")
                                                    : tr("%1 px").arg(m_screenSize.areaPixels, 0, 'f', 0);
    m_screen->setText(tr("%1 — animation %2 (threshold %3 px)")
                          .arg(area, ticking ? tr("ticked") : tr("NOT ticked"))
                          .arg(m_lod.thresholdPixels, 0, 'f', 0));
}

QString BoundsPanel::summary() const
{
    return tr("Live: %1 | Bind: %2 | Outside: %3 | %4")
        .arg(m_live->text(), m_bind->text(), m_outside->text(), m_screen->text());
}

} // namespace rigscope::ui
