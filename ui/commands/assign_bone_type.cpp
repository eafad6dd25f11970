#include "ui/commands/assign_bone_type.h"

#include "ui/document/character_document.h"

#include <QCoreApplication>

namespace rigscope::ui {

namespace {

BoneAssignment byHand(std::optional<HumanBone> bone)
{
    BoneAssignment after{std::nullopt, bone ? 1.0f : 0.0f, true};
    after.setHuman(bone);
    return after;
}

} // namespace

AssignBoneType::AssignBoneType(CharacterDocument& document, int joint, std::optional<HumanoidBoneType> type,
                               QUndoCommand* parent)
    : AssignBoneType(document, joint, type ? std::optional(toHumanBone(*type)) : std::nullopt, parent, 0)
{
}

AssignBoneType::AssignBoneType(CharacterDocument& document, int joint, HumanBone bone, QUndoCommand* parent)
    : AssignBoneType(document, joint, std::optional(bone), parent, 0)
{
}

AssignBoneType::AssignBoneType(CharacterDocument& document, int joint, std::optional<HumanBone> bone,
                               QUndoCommand* parent, int)
    : QUndoCommand(parent), m_document(document),
      m_change(BoneReassignment::make(document.mapping(), joint, byHand(bone)))
{
    const QString typeText = bone ? QString::fromLatin1(toString(*bone).data(), qsizetype(toString(*bone).size()))
                                  : QCoreApplication::translate("AssignBoneType", "none");
    // A type moving between bones names both, so the Edit menu says what undo will give back.
    if (m_change.displacedJoint >= 0)
        setText(QCoreApplication::translate("AssignBoneType", "Move %1 from %2 to %3")
                    .arg(typeText, document.jointLabel(m_change.displacedJoint), document.jointLabel(joint)));
    else
        setText(
            QCoreApplication::translate("AssignBoneType", "Set %1 to %2").arg(document.jointLabel(joint), typeText));
}

void AssignBoneType::redo()
{
    m_change.redo(m_document);
}

void AssignBoneType::undo()
{
    m_change.undo(m_document);
}

} // namespace rigscope::ui
