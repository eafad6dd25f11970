#include "ui/panels/bounds_panel.h"

#include "core/common/printable_text.h"
#include "core/evaluation/frame_evaluator.h"
#include "core/session/opened_character.h"
#include "ui/animation/animation_controller.h"
#include "ui/animation/clip_analysis.h"
#include "ui/viewport/viewport_widget.h"
#include "ui/widgets/clip_bounds_chart.h"

#include <QCheckBox>
#include <QColor>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QScrollArea>

#include <cmath>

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

QString metres(double value)
{
    return QObject::tr("%1 m").arg(value, 0, 'f', value < 10.0 ? 2 : 1);
}

} // namespace

BoundsPanel::BoundsPanel(AnimationController& controller, ViewportWidget& viewport, QWidget* parent)
    : QWidget(parent), m_controller(controller), m_viewport(viewport), m_clipAnalysis(new ClipAnalysis(this))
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
    m_clipBounds = new QLabel(this);
    m_clipBounds->setToolTip(tr("The union box and the exact sphere of every skinned vertex at every key time of "
                                "the clip, as rigscope-cli bounds gives them"));
    m_clipCharacter = new QLabel(this);
    m_screen = new QLabel(this);
    m_screen->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_screen->setToolTip(tr("The live sphere's outline on screen: its diameter in pixels and its area in square "
                            "pixels. The stop distance is from the camera to the sphere's centre, looking at it."));
    m_lodRule = new QLabel(this);
    m_lodRule->setWordWrap(true);
    m_chart = new ClipBoundsChart(this);
    for (QLabel* label : {m_live, m_bind, m_outside, m_character, m_clipBounds, m_clipCharacter, m_screen})
        label->setWordWrap(true); // a narrow dock wraps the numbers instead of cutting them off
    auto* readout = new QWidget(this);
    auto* form = new QFormLayout(readout);
    form->setContentsMargins(0, 0, 0, 0);
    form->addRow(m_show);
    form->addRow(new QLabel(swatch(ViewportWidget::kLiveBoundsColor, tr("Live (this frame)")), this), m_live);
    form->addRow(new QLabel(swatch(ViewportWidget::kBindBoundsColor, tr("Bind pose")), this), m_bind);
    form->addRow(m_bindFinding);
    form->addRow(new QLabel(swatch(ViewportWidget::kCharacterBoundsColor, tr("Whole character")), this), m_character);
    form->addRow(tr("Outside bind box:"), m_outside);
    form->addRow(tr("Clip (all keys):"), m_clipBounds);
    form->addRow(tr("Clip, whole character:"), m_clipCharacter);
    form->addRow(tr("Screen size:"), m_screen);
    form->addRow(tr("Animation LOD:"), m_lodRule);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    // The rows scroll rather than overlap when the dock is short (the bind-pose finding wraps onto lines).
    auto* scroll = new QScrollArea(this);
    scroll->setWidget(readout);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    layout->addWidget(scroll, 3);
    layout->addWidget(m_chart, 1);

    connect(m_show, &QCheckBox::toggled, &m_viewport, &ViewportWidget::setBoundsVisible);
    connect(&m_viewport, &ViewportWidget::boundsVisibleChanged, m_show, &QCheckBox::setChecked);
    connect(&m_controller, &AnimationController::poseChanged, this, &BoundsPanel::refresh);
    connect(&m_controller, &AnimationController::clipChanged, this, &BoundsPanel::requestClipAnalysis);
    connect(&m_controller, &AnimationController::timeChanged, m_chart, &ClipBoundsChart::setCursorTime);
    connect(m_chart, &ClipBoundsChart::seekRequested, &m_controller, &AnimationController::setTime);
    connect(&m_viewport, &ViewportWidget::cameraChanged, this, &BoundsPanel::refresh);
    connect(m_clipAnalysis, &ClipAnalysis::started, this, &BoundsPanel::showClipAnalysis);
    connect(m_clipAnalysis, &ClipAnalysis::finished, this, &BoundsPanel::showClipAnalysis);
    refresh();
    showClipAnalysis();
}

void BoundsPanel::requestClipAnalysis()
{
    // The frame names the open character as soon as one has been evaluated (it may still be of the previous
    // clip: the character is what matters here); before that, refresh() asks again when it arrives.
    const EvaluatedFrame* frame = m_controller.frame();
    m_clipAnalysis->request(frame ? frame->character : nullptr, m_controller.clip());
}

void BoundsPanel::showClipAnalysis()
{
    const ClipAnalysisResult* result = m_clipAnalysis->result();
    if (m_clipAnalysis->isBusy()) {
        m_clipBounds->setText(tr("computing…"));
        m_clipCharacter->setText(tr("computing…"));
    } else if (!result) {
        const QString none = m_controller.clip() < 0 ? tr("rest pose: pick a clip") : tr("no clip bounds");
        m_clipBounds->setText(none);
        m_clipCharacter->setText(none);
    } else if (!result->bounds.finite) {
        m_clipBounds->setText(tr("not finite: a vertex or joint overflows in some frame"));
        m_clipCharacter->setText(m_clipBounds->text());
    } else {
        m_clipBounds->setText(tr("%1 (%2 samples)")
                                  .arg(describe(result->bounds.box, result->bounds.sphere))
                                  .arg(result->bounds.frames.size()));
        m_clipCharacter->setText(describe(result->bounds.character.box, result->bounds.character.sphere));
    }
    if (result) {
        const Clip& clip = result->character->character.clips[std::size_t(result->clip)];
        m_chart->setSeries(&result->series, clip.duration());
        m_chart->setCursorTime(m_controller.time());
    } else {
        m_chart->setSeries(nullptr, 0.0f);
    }
}

void BoundsPanel::refresh()
{
    const EvaluatedFrame* frame = m_controller.frame();
    if (frame && (frame->character != m_clipAnalysis->requestedCharacter() ||
                  m_controller.clip() != m_clipAnalysis->requestedClip()))
        requestClipAnalysis();
    if (!frame) {
        for (QLabel* label : {m_live, m_bind, m_outside, m_character})
            label->setText(m_controller.evaluation() ? tr("evaluating…") : tr("no character"));
        m_screenSize = ScreenSize{};
        m_stopDistance = 0.0;
        m_screen->setText(QString());
        m_lodRule->setText(QString());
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
    m_bindFinding->setText(check.agrees ? QString() : printableText(QString::fromStdString(check.explanation)));
    m_bindFinding->setVisible(!check.agrees);
    // Vertices a millionth of the mesh's size outside are float rounding, not a culling problem: said apart.
    const double outside = double(bounds.outsideBindPose) * 100.0;
    if (frame->clip < 0 && check.agrees && outside > 0.0)
        m_outside->setText(tr("0 % (%1 % within %2 m of the box: float noise)")
                               .arg(outside, 0, 'f', 1)
                               .arg(double(check.tolerance), 0, 'g', 2));
    else
        m_outside->setText(tr("%1 % of the vertices").arg(outside, 0, 'f', 1));
    refreshScreenSize(bounds);
}

void BoundsPanel::refreshScreenSize(const FrameBounds& bounds)
{
    m_lodRule->setText(tr("not ticked below %1 px across; restarts at %2 px (%3 % hysteresis)")
                           .arg(m_lod.thresholdPixels, 0, 'f', 0)
                           .arg(m_lod.restartPixels(), 0, 'f', 0)
                           .arg(m_lod.hysteresis * 100.0, 0, 'f', 0));
    if (bounds.sphere.isEmpty() || !bounds.finite || m_viewport.width() <= 0 || m_viewport.height() <= 0) {
        m_screenSize = ScreenSize{};
        m_stopDistance = 0.0;
        m_screen->setText(tr("no skinned mesh"));
        return;
    }
    const glm::vec2 pixels(float(m_viewport.width()), float(m_viewport.height()));
    m_screenSize = projectedSphereArea(bounds.sphere, m_viewport.viewMatrix(), m_viewport.projectionMatrix(), pixels,
                                       m_viewport.camera().nearPlane());
    const bool ticking = m_lod.update(m_screenSize);
    m_stopDistance = m_lod.stopDistance(double(bounds.sphere.radius), double(m_viewport.camera().fovY()),
                                        double(m_viewport.height()));
    const QString size = m_screenSize.reachesBehind ? tr("reaches behind the camera")
                                                    : tr("%1 px across, %2 px² area")
                                                          .arg(m_screenSize.diameterPixels, 0, 'f', 0)
                                                          .arg(m_screenSize.areaPixels, 0, 'f', 0);
    const double now = glm::length(m_viewport.camera().eye() - bounds.sphere.center);
    m_screen->setText(tr("%1 — animation %2; stops beyond %3 from the camera (now %4)")
                          .arg(size, ticking ? tr("ticked") : tr("NOT ticked"), metres(m_stopDistance), metres(now)));
}

QString BoundsPanel::bindFinding() const
{
    return m_bindFinding->text();
}

QString BoundsPanel::clipSummary() const
{
    return tr("Clip: %1 | Clip character: %2").arg(m_clipBounds->text(), m_clipCharacter->text());
}

QString BoundsPanel::summary() const
{
    return tr("Live: %1 | Character: %2 | Bind: %3 | Outside: %4 | %5 | %6")
        .arg(m_live->text(), m_character->text(), m_bind->text(), m_outside->text(), m_screen->text(),
             m_lodRule->text());
}

} // namespace rigscope::ui
