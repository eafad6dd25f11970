#pragma once
// The second tier's coverage under the first tier's (the Findings tab of the bone mapping panel): one line
// ("Fingers, eyes, jaw: 30 of 34 mapped") on a toggle, "Show fingers, eyes, jaw", that unfolds the 34 bones, each
// with the joint that has it or "missing", amber below kLowMappingConfidence. Collapsed by default: most rigs are
// checked on the 21 first. Reads the MappingReview (which reads the document); refreshed on every review.

#include <QWidget>

class QLabel;
class QToolButton;

namespace rigscope::ui {

class MappingReview;

class SecondTierCoverage final : public QWidget {
    Q_OBJECT
public:
    // `review` must outlive the widget.
    explicit SecondTierCoverage(const MappingReview& review, QWidget* parent = nullptr);

    QToolButton* toggle() const { return m_toggle; }
    // The unfolded list (hidden while collapsed); its text is plain, one bone per line.
    QLabel* details() const { return m_details; }
    bool isExpanded() const;
    void setExpanded(bool expanded);

private:
    void refresh();

    const MappingReview& m_review;
    QToolButton* m_toggle;
    QLabel* m_summary;
    QLabel* m_details;
};

} // namespace rigscope::ui
