#include "ui/models/bone_filter_model.h"

#include "core/mapping/mapping_checks.h"
#include "ui/models/bone_mapping_model.h"

namespace rigscope::ui {

BoneFilterModel::BoneFilterModel(QObject* parent) : QSortFilterProxyModel(parent)
{
    setRecursiveFilteringEnabled(true);
    // Edits change the status of rows: filter again when the source's data changes.
    setDynamicSortFilter(true);
}

void BoneFilterModel::setText(const QString& text)
{
    if (text == m_text)
        return;
    m_text = text;
    invalidateFilter();
}

void BoneFilterModel::setStatus(Status status)
{
    if (status == m_status)
        return;
    m_status = status;
    invalidateFilter();
}

bool BoneFilterModel::filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const
{
    const QModelIndex index = sourceModel()->index(sourceRow, BoneMappingModel::NameColumn, sourceParent);
    if (!index.isValid())
        return false;
    const int type = index.data(BoneMappingModel::TypeRole).toInt();
    switch (m_status) {
    case Status::All: break;
    case Status::Mapped:
        if (type < 0)
            return false;
        break;
    case Status::Unmapped:
        if (type >= 0)
            return false;
        break;
    case Status::LowConfidence:
        if (type < 0 || index.data(BoneMappingModel::ConfidenceRole).toFloat() >= kLowMappingConfidence)
            return false;
        break;
    case Status::Violation:
        if (!index.data(BoneMappingModel::ViolationRole).toBool())
            return false;
        break;
    }
    if (m_text.isEmpty())
        return true;
    if (index.data(BoneMappingModel::FullNameRole).toString().contains(m_text, Qt::CaseInsensitive))
        return true;
    const QModelIndex typeIndex = index.siblingAtColumn(BoneMappingModel::TypeColumn);
    return type >= 0 && typeIndex.data(Qt::DisplayRole).toString().contains(m_text, Qt::CaseInsensitive);
}

} // namespace rigscope::ui
