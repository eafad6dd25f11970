#include "ui/models/findings_model.h"

#include "ui/document/character_document.h"

namespace rigscope::ui {

FindingsModel::FindingsModel(CharacterDocument& document, QObject* parent)
    : QAbstractListModel(parent), m_document(document)
{
    // The findings vector is replaced wholesale, so a reset is the honest notification.
    auto reset = [this] {
        beginResetModel();
        endResetModel();
    };
    connect(&m_document, &CharacterDocument::characterChanged, this, reset);
    connect(&m_document, &CharacterDocument::mappingReset, this, reset);
}

int FindingsModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(m_document.mapping().findings.size());
}

QVariant FindingsModel::data(const QModelIndex& index, int role) const
{
    const auto& findings = m_document.mapping().findings;
    if (!index.isValid() || index.row() < 0 || index.row() >= static_cast<int>(findings.size()))
        return {};
    if (role == Qt::DisplayRole || role == Qt::ToolTipRole)
        return QString::fromStdString(findings[std::size_t(index.row())]);
    return {};
}

} // namespace rigscope::ui
