#include "ui/delegates/bone_type_delegate.h"

#include "core/mapping/humanoid_bone_type.h"

#include <QComboBox>

namespace rigscope::ui {

QWidget* BoneTypeDelegate::createEditor(QWidget* parent, const QStyleOptionViewItem&, const QModelIndex&) const
{
    auto* combo = new QComboBox(parent);
    combo->addItem(tr("none"), -1);
    for (HumanoidBoneType type : allHumanoidBoneTypes()) {
        const std::string_view text = toString(type);
        combo->addItem(QString::fromLatin1(text.data(), qsizetype(text.size())), toIndex(type));
    }
    // Commit on pick rather than on focus-out, so one pick is one undo step and the view updates at once.
    connect(combo, &QComboBox::activated, this, [this, combo] {
        auto* self = const_cast<BoneTypeDelegate*>(this);
        Q_EMIT self->commitData(combo);
        Q_EMIT self->closeEditor(combo);
    });
    return combo;
}

void BoneTypeDelegate::setEditorData(QWidget* editor, const QModelIndex& index) const
{
    auto* combo = static_cast<QComboBox*>(editor);
    const int found = combo->findData(index.data(Qt::EditRole).toInt());
    combo->setCurrentIndex(found < 0 ? 0 : found);
}

void BoneTypeDelegate::setModelData(QWidget* editor, QAbstractItemModel* model, const QModelIndex& index) const
{
    const auto* combo = static_cast<const QComboBox*>(editor);
    model->setData(index, combo->currentData(), Qt::EditRole);
}

} // namespace rigscope::ui
