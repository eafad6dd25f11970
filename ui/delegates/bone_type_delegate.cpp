#include "ui/delegates/bone_type_delegate.h"

#include "core/mapping/human_bone.h"
#include "ui/document/character_document.h"
#include "ui/models/bone_mapping_model.h"

#include <QComboBox>

namespace rigscope::ui {

BoneTypeDelegate::BoneTypeDelegate(const CharacterDocument& document, QObject* parent)
    : QStyledItemDelegate(parent), m_document(document)
{
}

QString BoneTypeDelegate::itemText(int typeIndex, int joint) const
{
    if (typeIndex < 0 || typeIndex >= kHumanBoneCount)
        return tr("none");
    const auto bone = static_cast<HumanBone>(typeIndex);
    const QString name = QString::fromLatin1(toString(bone).data(), qsizetype(toString(bone).size()));
    const int holder = m_document.mapping().jointOf(bone);
    if (holder < 0 || holder == joint)
        return name;
    return tr("%1 — taken by %2").arg(name, BoneMappingModel::withoutNamespace(m_document.jointLabel(holder)));
}

QWidget* BoneTypeDelegate::createEditor(QWidget* parent, const QStyleOptionViewItem&, const QModelIndex& index) const
{
    const int joint = index.data(BoneMappingModel::JointRole).toInt();
    auto* combo = new QComboBox(parent);
    combo->addItem(itemText(-1, joint), -1);
    // The seed's 21 first, as they always were; then, after a separator, the 34 of the second tier (upper chest,
    // jaw, eyes, fingers) in the full set's order.
    for (int bone = 0; bone < kHumanBoneCount; ++bone) {
        if (bone == kHumanoidBoneTypeCount)
            combo->insertSeparator(combo->count());
        combo->addItem(itemText(bone, joint), bone);
        const int holder = m_document.mapping().jointOf(static_cast<HumanBone>(bone));
        if (holder >= 0 && holder != joint) {
            QFont font = combo->font();
            font.setItalic(true);
            combo->setItemData(combo->count() - 1, font, Qt::FontRole);
        }
        if (bone >= kHumanoidBoneTypeCount)
            combo->setItemData(combo->count() - 1, tr("Second tier: fingers, eyes, jaw, upper chest"), Qt::ToolTipRole);
    }
    combo->setMaxVisibleItems(kHumanoidBoneTypeCount + 2);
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
