#include "ui/models/clip_list_model.h"

#include "core/common/printable_text.h"
#include "ui/document/character_document.h"

namespace rigscope::ui {

ClipListModel::ClipListModel(CharacterDocument& document, QObject* parent)
    : QAbstractTableModel(parent), m_document(document)
{
    connect(&m_document, &CharacterDocument::characterChanged, this, [this] {
        beginResetModel();
        endResetModel();
    });
}

int ClipListModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(m_document.character().clips.size());
}

int ClipListModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant ClipListModel::data(const QModelIndex& index, int role) const
{
    const auto& clips = m_document.character().clips;
    if (!index.isValid() || index.row() >= static_cast<int>(clips.size()))
        return {};
    const Clip& clip = clips[std::size_t(index.row())];
    if (role == Qt::TextAlignmentRole && index.column() != NameColumn)
        return QVariant::fromValue(Qt::Alignment(Qt::AlignRight | Qt::AlignVCenter));
    if (role != Qt::DisplayRole)
        return {};
    switch (index.column()) {
    case NameColumn:
        return clip.name.empty() ? tr("(clip %1)").arg(index.row()) : printableText(QString::fromStdString(clip.name));
    case DurationColumn: return QString::number(double(clip.duration()), 'f', 2);
    case ChannelsColumn: return static_cast<qulonglong>(clip.channels.size());
    case KeysColumn: {
        qulonglong keys = 0;
        for (const Channel& channel : clip.channels)
            keys += channel.keyCount();
        return keys;
    }
    default: return {};
    }
}

QVariant ClipListModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case NameColumn: return tr("Clip");
    case DurationColumn: return tr("Duration (s)");
    case ChannelsColumn: return tr("Channels");
    case KeysColumn: return tr("Keys");
    default: return {};
    }
}

} // namespace rigscope::ui
