#pragma once
// Edits a bone's type with a combo box of "none", the 21 humanoid types in canonical order and, after a separator,
// the 34 second-tier bones (upper chest, jaw, eyes, fingers). The combo stores -1 (none) or toIndex(HumanBone) (the
// 21 keep their seed index) as item data; the choice is committed as soon as it is picked, and
// the model turns it into an undo command. A type another bone has is shown as taken, with that bone's
// name ("foot-left — taken by LeftToeBase", in italics): picking it moves the type, which the undo text
// then says too.

#include <QStyledItemDelegate>

namespace rigscope::ui {

class CharacterDocument;

class BoneTypeDelegate final : public QStyledItemDelegate {
    Q_OBJECT
public:
    // `document` must outlive the delegate. The edited index must give its joint through
    // BoneMappingModel::JointRole (a proxy over that model does).
    explicit BoneTypeDelegate(const CharacterDocument& document, QObject* parent = nullptr);

    QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem& option, const QModelIndex& index) const override;
    void setEditorData(QWidget* editor, const QModelIndex& index) const override;
    void setModelData(QWidget* editor, QAbstractItemModel* model, const QModelIndex& index) const override;

    // The combo's item text for `typeIndex` (-1: none) as seen from `joint`.
    QString itemText(int typeIndex, int joint) const;

private:
    const CharacterDocument& m_document;
};

} // namespace rigscope::ui
