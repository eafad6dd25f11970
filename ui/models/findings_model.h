#pragma once
// The mapper's findings (missing types, ambiguous choices, side conflicts) as a list, one line per
// finding, read in place from the document's BoneMapping. Follows re-maps and newly opened characters.

#include <QAbstractListModel>

namespace rigscope::ui {

class CharacterDocument;

class FindingsModel final : public QAbstractListModel {
    Q_OBJECT
public:
    // `document` must outlive the model.
    explicit FindingsModel(CharacterDocument& document, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;

private:
    CharacterDocument& m_document;
};

} // namespace rigscope::ui
