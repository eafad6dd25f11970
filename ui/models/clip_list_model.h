#pragma once
// The character's clips as a table: Name | Duration (s) | Channels | Keys, in file order, read in place
// from the document. Row r is Character::clips[r].

#include <QAbstractTableModel>

namespace rigscope::ui {

class CharacterDocument;

class ClipListModel final : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { NameColumn, DurationColumn, ChannelsColumn, KeysColumn, ColumnCount };

    // `document` must outlive the model.
    explicit ClipListModel(CharacterDocument& document, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    CharacterDocument& m_document;
};

} // namespace rigscope::ui
