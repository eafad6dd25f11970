#include "ui/panels/bounds_panel.h"

#include "ui/animation/animation_controller.h"
#include "core/evaluation/frame_evaluator.h"
#include "core/session/opened_character.h"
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
    return QObject::tr("box %1 x %2 x %3 m, sphere r %4 m")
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
    m_character = new QLabel(this);
    m_bindFinding = new QLabel(this);
    m_bindFinding->setWordWrap(true);
    m_bindFinding->setStyleSheet(QStringLiteral("color: #e08040"));
    m_bindFinding->setVisible(false);
    m_character->setToolTip(tr("Every skinned mesh and the rigid meshes the skeleton carries: what an engine culls "
                               "as one object"));
    m_screen = new QLabel(this);
    auto* layout = new QFormLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    layout->addRow(m_show);
    layout->addRow(new QLabel(swatch(ViewportWidget::kLiveBoundsColor, tr("Live (this frame)")), this), m_live);
    layout->addRow(new QLabel(swatch(ViewportWidget::kBindBoundsColor, tr("Bind pose")), this), m_bind);
    layout->addRow(m_bindFinding);
    layout->addRow(new QLabel(swatch(ViewportWidget::kCharacterBoundsColor, tr("Whole character")), this), m_character);
    layout->addRow(tr("Outside bind box:"), m_outside);
    layout->addRow(tr("Screen size:"), m_screen);

    connect(m_show, &QCheckBox::toggled, &m_viewport, &ViewportWidget::setBoundsVisible);
    connect(&m_controller, &AnimationController::poseChanged, this, &BoundsPanel::refresh);
    connect(&m_viewport, &ViewportWidget::cameraChanged, this, &BoundsPanel::refresh);
    refresh();
}

void BoundsPanel::refresh()
{
    const EvaluatedFrame* frame = m_controller.frame();
    if (!frame) {
        for (QLabel* label : {m_live, m_bind, m_outside, m_character})
            label->setText(m_controller.evaluation() ? tr("evaluating…") : tr("no character"));
        m_screenSize = ScreenSize{};
        m_screen->setText(QString());
        return;
    }
    const FrameBounds& bounds = frame->frame.bounds;
    const BoundsPair& bind = frame->character->evaluation.bindPose();
    if (!bounds.finite) {
        m_live->setText(tr("not finite: a vertex or joint overflows in this pose"));
        m_character->setText(m_live->text());
    } else {
        m_live->setText(describe(bounds.box, bounds.sphere));
        m_character->setText(describe(bounds.character.box, bounds.character.sphere));
    }
    const BindPoseCheck& check = frame->character->bindPoseCheck;
    m_bind->setText(describe(bind.box, bind.sphere));
    m_bindFinding->setText(check.agrees ? QString() : QString::fromStdString(check.explanation));
    m_bindFinding->setVisible(!check.agrees);
    // Vertices a millionth of the mesh's size outside are float rounding, not a culling problem: said apart.
    const double outside = double(bounds.outsideBindPose) * 100.0;
    if (frame->clip < 0 && check.agrees && outside > 0.0)
        m_outside->setText(tr("0 % (%1 % within %2 m of the box: float noise)")
                               .arg(outside, 0, 'f', 1)
                               .arg(double(check.tolerance), 0, 'g', 2));
    else
        m_outside->setText(tr("%1 % of the vertices").arg(outside, 0, 'f', 1));
    if (bounds.sphere.isEmpty() || !bounds.finite || m_viewport.width() <= 0 || m_viewport.height() <= 0) {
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

QString BoundsPanel::bindFinding() const
{
    return m_bindFinding->text();
}

QString BoundsPanel::summary() const
{
    return tr("Live: %1 | Character: %2 | Bind: %3 | Outside: %4 | %5")
        .arg(m_live->text(), m_character->text(), m_bind->text(), m_outside->text(), m_screen->text());
}

} // namespace rigscope::ui
