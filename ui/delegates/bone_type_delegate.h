#pragma once
// Edits a bone's type with a combo box of "none" and the 21 humanoid types in canonical order. The combo
// stores -1 (none) or toIndex(type) as item data; the choice is committed as soon as it is picked, and
// the model turns it into an undo command.

#include <QStyledItemDelegate>

namespace rigscope::ui {

class BoneTypeDelegate final : public QStyledItemDelegate {
    Q_OBJECT
public:
    using QStyledItemDelegate::QStyledItemDelegate;

    QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem& option, const QModelIndex& index) const override;
    void setEditorData(QWidget* editor, const QModelIndex& index) const override;
    void setModelData(QWidget* editor, QAbstractItemModel* model, const QModelIndex& index) const override;
};

} // namespace rigscope::ui
