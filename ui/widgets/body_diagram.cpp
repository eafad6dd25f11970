#include "ui/widgets/body_diagram.h"

#include "core/mapping/mapping_candidates.h"
#include "ui/commands/assign_bone_type.h"
#include "ui/document/character_document.h"
#include "ui/models/bone_mapping_model.h"
#include "ui/models/mapping_review.h"

#include <QHelpEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolTip>

#include <array>

namespace rigscope::ui {

namespace {

constexpr double kAspect = 0.62; // figure width / height
constexpr double kDotRadius = 7.0;

// Dot positions in the figure's unit square, in canonical type order (the character faces the viewer).
constexpr std::array<QPointF, kHumanoidBoneTypeCount> kDots = {{
    {0.50, 0.50}, // hips
    {0.50, 0.41}, // spine
    {0.50, 0.31}, // chest
    {0.50, 0.21}, // neck
    {0.50, 0.11}, // head
    {0.59, 0.24}, // shoulder-left
    {0.41, 0.24}, // shoulder-right
    {0.69, 0.27}, // upper-arm-left
    {0.31, 0.27}, // upper-arm-right
    {0.77, 0.39}, // forearm-left
    {0.23, 0.39}, // forearm-right
    {0.84, 0.51}, // hand-left
    {0.16, 0.51}, // hand-right
    {0.57, 0.56}, // thigh-left
    {0.43, 0.56}, // thigh-right
    {0.58, 0.72}, // shin-left
    {0.42, 0.72}, // shin-right
    {0.59, 0.88}, // foot-left
    {0.41, 0.88}, // foot-right
    {0.64, 0.95}, // toe-left
    {0.36, 0.95}, // toe-right
}};

QColor colourOf(TypeStatus status)
{
    switch (status) {
    case TypeStatus::Mapped: return QColor(0x2e, 0x9e, 0x44);
    case TypeStatus::LowConfidence: return QColor(0xe0, 0x90, 0x10);
    case TypeStatus::Violation: return QColor(0xd0, 0x30, 0x30);
    case TypeStatus::Missing: return QColor(0x90, 0x90, 0x90);
    }
    return Qt::gray;
}

QString typeText(HumanoidBoneType type)
{
    return QString::fromLatin1(toString(type).data(), qsizetype(toString(type).size()));
}

} // namespace

BodyDiagram::BodyDiagram(CharacterDocument& document, const MappingReview& review, QWidget* parent)
    : QWidget(parent), m_document(document), m_review(review)
{
    setMouseTracking(false);
    connect(&m_review, &MappingReview::reviewed, this, qOverload<>(&QWidget::update));
    connect(&m_document, &CharacterDocument::selectedJointChanged, this, qOverload<>(&QWidget::update));
}

QSize BodyDiagram::sizeHint() const
{
    return {200, 300};
}

QSize BodyDiagram::minimumSizeHint() const
{
    return {120, 180};
}

QRectF BodyDiagram::figureRect() const
{
    // Keep the aspect, centred, with room for the legend below.
    const QRectF area = QRectF(rect()).adjusted(6, 6, -6, -6 - fontMetrics().height() * 1.5);
    double h = area.height();
    double w = h * kAspect;
    if (w > area.width()) {
        w = area.width();
        h = w / kAspect;
    }
    return {area.center().x() - w / 2, area.top() + (area.height() - h) / 2, w, h};
}

QPointF BodyDiagram::dotCenter(HumanoidBoneType type) const
{
    const QRectF figure = figureRect();
    const QPointF unit = kDots[std::size_t(toIndex(type))];
    return {figure.left() + unit.x() * figure.width(), figure.top() + unit.y() * figure.height()};
}

std::optional<HumanoidBoneType> BodyDiagram::typeAt(const QPointF& position) const
{
    std::optional<HumanoidBoneType> best;
    double bestDistance = (kDotRadius + 3) * (kDotRadius + 3);
    for (HumanoidBoneType type : allHumanoidBoneTypes()) {
        const QPointF d = dotCenter(type) - position;
        const double distance = d.x() * d.x() + d.y() * d.y();
        if (distance <= bestDistance) {
            bestDistance = distance;
            best = type;
        }
    }
    return best;
}

void BodyDiagram::paintEvent(QPaintEvent*)
{
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    const QRectF figure = figureRect();
    auto at = [&](HumanoidBoneType type) { return dotCenter(type); };
    using T = HumanoidBoneType;

    // The silhouette: thick round strokes along the limbs and the spine, a head circle.
    QColor body = palette().color(QPalette::Mid);
    body.setAlpha(110);
    QPen limb(body, figure.width() * 0.09, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
    painter.setPen(limb);
    const std::array<std::array<T, 5>, 4> chains = {{
        {T::Hips, T::ThighLeft, T::ShinLeft, T::FootLeft, T::ToeLeft},
        {T::Hips, T::ThighRight, T::ShinRight, T::FootRight, T::ToeRight},
        {T::Chest, T::ShoulderLeft, T::UpperArmLeft, T::ForearmLeft, T::HandLeft},
        {T::Chest, T::ShoulderRight, T::UpperArmRight, T::ForearmRight, T::HandRight},
    }};
    for (const auto& chain : chains) {
        QPainterPath path(at(chain[0]));
        for (std::size_t i = 1; i < chain.size(); ++i)
            path.lineTo(at(chain[i]));
        painter.drawPath(path);
    }
    QPen torso = limb;
    torso.setWidthF(figure.width() * 0.2);
    painter.setPen(torso);
    painter.drawLine(at(T::Hips), at(T::Neck));
    painter.setPen(Qt::NoPen);
    painter.setBrush(body);
    painter.drawEllipse(at(T::Head), figure.width() * 0.11, figure.width() * 0.11);

    // The dots.
    const int selected = m_document.selectedJoint();
    for (HumanoidBoneType type : allHumanoidBoneTypes()) {
        const TypeStatus status = m_review.status(type);
        const QColor colour = colourOf(status);
        const QPointF centre = at(type);
        if (status == TypeStatus::Missing) {
            painter.setPen(QPen(colour, 2));
            painter.setBrush(palette().color(QPalette::Base));
        } else {
            painter.setPen(QPen(colour.darker(140), 1));
            painter.setBrush(colour);
        }
        painter.drawEllipse(centre, kDotRadius, kDotRadius);
        if (selected >= 0 && m_document.mapping().jointOf(type) == selected) {
            painter.setPen(QPen(palette().color(QPalette::Highlight), 2.5));
            painter.setBrush(Qt::NoBrush);
            painter.drawEllipse(centre, kDotRadius + 4, kDotRadius + 4);
        }
    }

    // The legend.
    const std::array<std::pair<TypeStatus, QString>, 4> legend = {{
        {TypeStatus::Mapped, tr("mapped")},
        {TypeStatus::LowConfidence, tr("low conf.")},
        {TypeStatus::Violation, tr("rule broken")},
        {TypeStatus::Missing, tr("missing")},
    }};
    const double y = height() - fontMetrics().height() * 0.8;
    double x = 6;
    for (const auto& [status, label] : legend) {
        painter.setPen(QPen(colourOf(status), 2));
        painter.setBrush(status == TypeStatus::Missing ? palette().color(QPalette::Base) : colourOf(status));
        painter.drawEllipse(QPointF(x + 4, y), 4, 4);
        painter.setPen(palette().color(QPalette::Text));
        painter.drawText(QPointF(x + 11, y + fontMetrics().ascent() / 2.0 - 1), label);
        x += 18 + fontMetrics().horizontalAdvance(label);
    }
}

QString BodyDiagram::toolTipFor(HumanoidBoneType type) const
{
    const int joint = m_document.mapping().jointOf(type);
    if (joint < 0)
        return tr("%1: missing — click for candidates").arg(typeText(type));
    QString text = tr("%1: %2 (confidence %3)")
                       .arg(typeText(type), m_document.jointLabel(joint),
                            QString::number(double(m_document.mapping().bones[std::size_t(joint)].confidence), 'f', 2));
    const QStringList violations = m_review.violationsOf(joint);
    if (!violations.isEmpty())
        text += QLatin1Char('\n') + violations.join(QLatin1Char('\n'));
    return text;
}

bool BodyDiagram::event(QEvent* event)
{
    if (event->type() == QEvent::ToolTip) {
        auto* help = static_cast<QHelpEvent*>(event);
        if (const std::optional<HumanoidBoneType> type = typeAt(help->pos()))
            QToolTip::showText(help->globalPos(), toolTipFor(*type), this);
        else
            QToolTip::hideText();
        return true;
    }
    return QWidget::event(event);
}

void BodyDiagram::mousePressEvent(QMouseEvent* event)
{
    const std::optional<HumanoidBoneType> type = typeAt(event->position());
    if (!type || event->button() != Qt::LeftButton || m_document.jointCount() == 0) {
        QWidget::mousePressEvent(event);
        return;
    }
    const int joint = m_document.mapping().jointOf(*type);
    if (joint >= 0) {
        m_document.setSelectedJoint(joint);
        return;
    }
    QMenu* menu = buildCandidateMenu(*type, this);
    menu->setAttribute(Qt::WA_DeleteOnClose);
    menu->popup(event->globalPosition().toPoint());
}

QMenu* BodyDiagram::buildCandidateMenu(HumanoidBoneType type, QWidget* parent)
{
    auto* menu = new QMenu(parent);
    menu->setToolTipsVisible(true);
    QAction* title = menu->addAction(tr("Candidates for %1").arg(typeText(type)));
    title->setEnabled(false);
    menu->addSeparator();
    const std::vector<MappingCandidate> candidates =
        m_review.skeleton().size() == m_document.mapping().bones.size()
            ? rankMappingCandidates(m_document.mapping(), m_review.skeleton(), type, 6)
            : std::vector<MappingCandidate>{};
    if (candidates.empty()) {
        menu->addAction(tr("no candidate"))->setEnabled(false);
        return menu;
    }
    for (const MappingCandidate& candidate : candidates) {
        const int joint = candidate.joint;
        QAction* action = menu->addAction(tr("%1  (score %2)")
                                              .arg(BoneMappingModel::withoutNamespace(m_document.jointLabel(joint)),
                                                   QString::number(double(candidate.score), 'f', 2)));
        action->setData(joint);
        action->setToolTip(m_document.jointLabel(joint));
        connect(action, &QAction::triggered, this, [this, joint, type] {
            m_document.undoStack()->push(new AssignBoneType(m_document, joint, type));
            m_document.setSelectedJoint(joint);
        });
    }
    return menu;
}

} // namespace rigscope::ui
