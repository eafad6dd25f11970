#include "ui/widgets/reduction_chart.h"

#include "core/common/printable_text.h"

#include <QBarCategoryAxis>
#include <QBarSet>
#include <QChart>
#include <QFontMetrics>
#include <QHorizontalBarSeries>
#include <QLegend>
#include <QToolTip>
#include <QValueAxis>

#include <algorithm>

namespace rigscope::ui {

namespace {

constexpr int kNameWidth = 110; // pixels of a bone name label before it is elided

} // namespace

ReductionChart::ReductionChart(QWidget* parent)
    : QChartView(new QChart, parent), m_series(new QHorizontalBarSeries), m_before(new QBarSet(tr("keys before"))),
      m_after(new QBarSet(tr("keys after"))), m_names(new QBarCategoryAxis), m_keys(new QValueAxis)
{
    // The chart goes to the constructor: setChart() would release (not delete) QChartView's default chart,
    // which LeakSanitizer reported with its titles and text documents.
    QChart* chart = this->chart();
    chart->setMargins(QMargins(2, 2, 2, 2));
    chart->legend()->setAlignment(Qt::AlignTop);
    m_before->setColor(QColor(0xb0, 0xb0, 0xb0));
    m_after->setColor(QColor(0x20, 0x9f, 0xdf));
    m_series->append(m_before);
    m_series->append(m_after);
    m_series->setBarWidth(0.8);
    chart->addSeries(m_series);
    m_keys->setTitleText(tr("keys (all clips)"));
    m_keys->setLabelFormat(QStringLiteral("%.0f"));
    QFont small = m_keys->titleFont();
    small.setPointSizeF(small.pointSizeF() * 0.85);
    m_keys->setTitleFont(small);
    m_keys->setLabelsFont(small);
    m_names->setLabelsFont(small);
    m_names->setTruncateLabels(false); // names are elided here, in the middle, where they differ
    chart->addAxis(m_names, Qt::AlignLeft);
    chart->addAxis(m_keys, Qt::AlignBottom);
    m_series->attachAxis(m_names);
    m_series->attachAxis(m_keys);
    setRenderHint(QPainter::Antialiasing);
    setMinimumSize(340, 200);
    connect(m_series, &QHorizontalBarSeries::hovered, this, &ReductionChart::showHovered);
    setBones({});
}

void ReductionChart::setBones(std::vector<BoneKeyCounts> bones)
{
    m_bones = std::move(bones);
    m_before->remove(0, m_before->count());
    m_after->remove(0, m_after->count());
    m_names->clear();
    const QFontMetrics metrics(m_names->labelsFont());
    QStringList names;
    std::uint64_t most = 0;
    // Bottom to top: the largest bone last, so that it is drawn at the top.
    for (auto bone = m_bones.rbegin(); bone != m_bones.rend(); ++bone) {
        m_before->append(double(bone->keysBefore));
        m_after->append(double(bone->keysAfter));
        QString name = bone->name.empty() ? tr("node %1").arg(bone->node) : QString::fromStdString(bone->name);
        name = metrics.elidedText(name, Qt::ElideMiddle, kNameWidth);
        // Categories must be unique: two bones elided alike get their node index.
        if (names.contains(name))
            name += QStringLiteral(" #%1").arg(bone->node);
        names.append(name);
        most = std::max(most, bone->keysBefore);
    }
    m_names->append(names);
    m_keys->setRange(0.0, most > 0 ? double(most) * 1.05 : 1.0);
    m_keys->applyNiceNumbers();
}

QStringList ReductionChart::categories() const
{
    return m_names->categories();
}

void ReductionChart::showHovered(bool status, int index, QBarSet* set)
{
    if (!status || index < 0 || std::size_t(index) >= m_bones.size()) {
        QToolTip::hideText();
        return;
    }
    const BoneKeyCounts& bone = m_bones[m_bones.size() - 1 - std::size_t(index)];
    Q_UNUSED(set);
    QString text = tr("%1: %2 → %3 keys over %4 tracks")
                       .arg(printableText(QString::fromStdString(bone.name)), QString::number(bone.keysBefore),
                            QString::number(bone.keysAfter), QString::number(bone.tracks));
    if (bone.fileKeysAfter != bone.keysAfter)
        text += tr("; the file stores %1 (fewer bytes than the reduced keys)").arg(bone.fileKeysAfter);
    QToolTip::showText(QCursor::pos(), text);
}

} // namespace rigscope::ui
