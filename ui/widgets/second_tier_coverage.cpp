#include "ui/widgets/second_tier_coverage.h"

#include "core/mapping/human_bone.h"
#include "ui/document/character_document.h"
#include "ui/models/bone_mapping_model.h"
#include "ui/models/mapping_review.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QStringList>
#include <QToolButton>
#include <QVBoxLayout>

namespace rigscope::ui {

SecondTierCoverage::SecondTierCoverage(const MappingReview& review, QWidget* parent)
    : QWidget(parent), m_review(review), m_toggle(new QToolButton(this)), m_summary(new QLabel(this)),
      m_details(new QLabel(this))
{
    m_toggle->setText(tr("Show fingers, eyes, jaw"));
    m_toggle->setCheckable(true);
    m_toggle->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    m_toggle->setArrowType(Qt::RightArrow);
    m_toggle->setAutoRaise(true);
    m_details->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_details->setVisible(false);
    auto* row = new QHBoxLayout;
    row->setContentsMargins(0, 0, 0, 0);
    row->addWidget(m_toggle);
    row->addWidget(m_summary, 1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addLayout(row);
    layout->addWidget(m_details);
    connect(m_toggle, &QToolButton::toggled, this, &SecondTierCoverage::setExpanded);
    connect(&m_review, &MappingReview::reviewed, this, &SecondTierCoverage::refresh);
    refresh();
}

bool SecondTierCoverage::isExpanded() const
{
    return m_toggle->isChecked();
}

void SecondTierCoverage::setExpanded(bool expanded)
{
    m_toggle->setChecked(expanded);
    m_toggle->setArrowType(expanded ? Qt::DownArrow : Qt::RightArrow);
    m_details->setVisible(expanded);
}

void SecondTierCoverage::refresh()
{
    const CharacterDocument& document = m_review.document();
    setVisible(document.jointCount() > 0);
    if (document.jointCount() == 0)
        return;
    QStringList lines;
    int mapped = 0;
    for (int index = kHumanoidBoneTypeCount; index < kHumanBoneCount; ++index) {
        const auto bone = static_cast<HumanBone>(index);
        const QString name = QString::fromLatin1(toString(bone).data(), qsizetype(toString(bone).size()));
        const int joint = document.mapping().jointOf(bone);
        if (joint < 0) {
            lines << tr("%1: missing").arg(name);
            continue;
        }
        ++mapped;
        QString line = tr("%1: %2").arg(name, BoneMappingModel::withoutNamespace(document.jointLabel(joint)));
        if (m_review.status(bone) == TypeStatus::LowConfidence)
            line += tr(" (low confidence)");
        lines << line;
    }
    m_summary->setText(tr("Fingers, eyes, jaw: %1 of %2 mapped").arg(mapped).arg(kSecondTierBoneCount));
    m_details->setText(lines.join(QLatin1Char('\n')));
}

} // namespace rigscope::ui
