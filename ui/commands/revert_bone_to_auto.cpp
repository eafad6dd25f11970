#include "ui/commands/revert_bone_to_auto.h"

#include "ui/document/character_document.h"

#include <QCoreApplication>

namespace rigscope::ui {

namespace {

// The mapper's answer for `joint` now, or nothing when an artist's bone holds that type (their choice wins).
BoneAssignment autoAssignment(const CharacterDocument& document, int joint)
{
    const BoneMapping& mapping = document.mapping();
    const BoneMapping fresh = mapBones(document.character(), mapping.algorithm, mapping.skin);
    BoneAssignment answer;
    if (static_cast<std::size_t>(joint) < fresh.bones.size())
        answer = fresh.bones[static_cast<std::size_t>(joint)];
    answer.setByHand = false;
    if (answer.type) {
        const int holder = mapping.jointOf(*answer.type);
        if (holder >= 0 && holder != joint && mapping.bones[static_cast<std::size_t>(holder)].setByHand)
            return BoneAssignment{};
    }
    return answer;
}

} // namespace

RevertBoneToAuto::RevertBoneToAuto(CharacterDocument& document, int joint, QUndoCommand* parent)
    : QUndoCommand(parent), m_document(document),
      m_change(BoneReassignment::make(document.mapping(), joint, autoAssignment(document, joint)))
{
    const std::optional<HumanoidBoneType>& type = m_change.after.type;
    const QString typeText = type ? QString::fromLatin1(toString(*type).data(), qsizetype(toString(*type).size()))
                                  : QCoreApplication::translate("RevertBoneToAuto", "none");
    setText(QCoreApplication::translate("RevertBoneToAuto", "Revert %1 to auto (%2)")
                .arg(document.jointLabel(joint), typeText));
}

void RevertBoneToAuto::redo()
{
    m_change.redo(m_document);
}

void RevertBoneToAuto::undo()
{
    m_change.undo(m_document);
}

} // namespace rigscope::ui
