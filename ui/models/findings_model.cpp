#include "ui/models/findings_model.h"

#include "core/common/printable_text.h"
#include "ui/document/character_document.h"
#include "ui/models/mapping_review.h"

#include <QApplication>
#include <QStyle>

namespace rigscope::ui {

FindingsModel::FindingsModel(CharacterDocument& document, const MappingReview& review, QObject* parent)
    : QAbstractListModel(parent), m_document(document), m_review(review)
{
    // The lines are recomputed wholesale, so a reset is the honest notification. The review follows every
    // change of the document (a new character included), so its signal is the only one needed.
    connect(&m_review, &MappingReview::reviewed, this, [this] {
        beginResetModel();
        endResetModel();
    });
}

int FindingsModel::rowCount(const QModelIndex& parent) const
{
    if (parent.isValid())
        return 0;
    return static_cast<int>(m_document.character().warnings.size()) + static_cast<int>(m_review.findings().size());
}

FindingsModel::Kind FindingsModel::kindOf(int row) const
{
    const int warnings = static_cast<int>(m_document.character().warnings.size());
    if (row < warnings)
        return Kind::ImportWarning;
    // findingsFor puts the violation lines last.
    const int violationsFrom = rowCount() - static_cast<int>(m_review.violations().size());
    return row >= violationsFrom ? Kind::Violation : Kind::Note;
}

QVariant FindingsModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() < 0 || index.row() >= rowCount())
        return {};
    const int row = index.row();
    const auto& warnings = m_document.character().warnings;
    const Kind kind = kindOf(row);
    switch (role) {
    case Qt::DisplayRole:
    case Qt::ToolTipRole:
        if (kind == Kind::ImportWarning)
            return tr("import: %1").arg(printableText(QString::fromStdString(warnings[std::size_t(row)])));
        return m_review.findings()[row - static_cast<int>(warnings.size())];
    case Qt::DecorationRole:
        if (kind == Kind::Note)
            return QApplication::style()->standardIcon(QStyle::SP_MessageBoxInformation);
        return QApplication::style()->standardIcon(QStyle::SP_MessageBoxWarning);
    case KindRole: return int(kind);
    default: return {};
    }
}

} // namespace rigscope::ui
