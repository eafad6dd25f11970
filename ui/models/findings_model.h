#pragma once
// What the artist should know about the open character, one line per row: first the importer's warnings
// (Character::warnings, e.g. renormalised skin weights, more than 4 influences), then the mapping's
// findings as they stand now (MappingReview: the mapper's or profile's notes, the missing types, each side
// or hierarchy violation). Recomputed after every edit, undo, re-map, profile or new character: a finding
// never outlives what it describes. Warnings and violations carry a warning icon.

#include <QAbstractListModel>

namespace rigscope::ui {

class CharacterDocument;
class MappingReview;

class FindingsModel final : public QAbstractListModel {
    Q_OBJECT
public:
    enum class Kind { ImportWarning, Note, Violation };
    enum Role { KindRole = Qt::UserRole + 1 }; // int(Kind)

    // `document` and `review` must outlive the model.
    FindingsModel(CharacterDocument& document, const MappingReview& review, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;

private:
    Kind kindOf(int row) const;

    CharacterDocument& m_document;
    const MappingReview& m_review;
};

} // namespace rigscope::ui
