#pragma once
// The reduction preview's bar chart (Qt Charts): keys before and after the reduction for the bones with the
// most keys (core largestBonesByKeys, computed with the analysis on its worker), one pair of horizontal bars
// per bone, the largest at the top. Long bone names are elided in the middle, the full name in the tooltip
// of its bars. It only draws what it is given.

#include "core/optimize/keys_per_bone.h"

#include <QChartView>
#include <QStringList>

class QBarCategoryAxis;
class QBarSet;
class QHorizontalBarSeries;
class QValueAxis;

namespace rigscope::ui {

class ReductionChart final : public QChartView {
    Q_OBJECT
public:
    static constexpr int kBones = 12; // bars shown: more do not fit a dock's height readably

    explicit ReductionChart(QWidget* parent = nullptr);

    // Shows `bones` (in the order given, largest first); empty clears the chart.
    void setBones(std::vector<BoneKeyCounts> bones);

    const std::vector<BoneKeyCounts>& bones() const { return m_bones; }
    const QBarSet* beforeSet() const { return m_before; }
    const QBarSet* afterSet() const { return m_after; }
    // The category labels, bottom to top (Qt draws the first category at the bottom).
    QStringList categories() const;

private:
    void showHovered(bool status, int index, QBarSet* set);

    QHorizontalBarSeries* m_series;
    QBarSet* m_before;
    QBarSet* m_after;
    QBarCategoryAxis* m_names;
    QValueAxis* m_keys;
    std::vector<BoneKeyCounts> m_bones;
};

} // namespace rigscope::ui
