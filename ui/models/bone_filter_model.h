#pragma once
// Filters the mapping table: a text (matched, case-insensitively, against the bone's full name and its
// type) and a status (all, mapped, unmapped, low confidence, breaking a rule). A bone that does not match
// is still shown when one of its descendants does (recursive filtering), so a match keeps its place in
// the tree. Reads the roles of BoneMappingModel; sorting is not used (the tree keeps the skin's order).

#include <QSortFilterProxyModel>

namespace rigscope::ui {

class BoneFilterModel final : public QSortFilterProxyModel {
    Q_OBJECT
public:
    enum class Status { All, Mapped, Unmapped, LowConfidence, Violation };

    explicit BoneFilterModel(QObject* parent = nullptr);

    QString text() const { return m_text; }
    void setText(const QString& text);
    Status status() const { return m_status; }
    void setStatus(Status status);

protected:
    bool filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const override;

private:
    QString m_text;
    Status m_status = Status::All;
};

} // namespace rigscope::ui
