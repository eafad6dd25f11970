#include "ui/commands/revert_bone_to_auto.h"

#include "ui/document/character_document.h"

#include <QCoreApplication>

namespace rigscope::ui {

RevertBoneToAuto::RevertBoneToAuto(CharacterDocument& document, int joint, QUndoCommand* parent)
    : QUndoCommand(parent), m_document(document), m_joint(joint)
{
    const BoneMapping& mapping = document.mapping();
    m_before = mapping.bones.at(static_cast<std::size_t>(joint));
    const BoneMapping fresh = mapBones(document.character(), mapping.algorithm, mapping.skin);
    if (static_cast<std::size_t>(joint) < fresh.bones.size())
        m_after = fresh.bones[static_cast<std::size_t>(joint)];
    m_after.setByHand = false;
    if (m_after.type) {
        const int holder = mapping.jointOf(*m_after.type);
        if (holder >= 0 && holder != joint) {
            if (mapping.bones[static_cast<std::size_t>(holder)].setByHand) {
                m_after = BoneAssignment{};
            } else {
                m_displacedJoint = holder;
                m_displacedBefore = mapping.bones[static_cast<std::size_t>(holder)];
            }
        }
    }
    const QString typeText =
        m_after.type ? QString::fromLatin1(toString(*m_after.type).data(), qsizetype(toString(*m_after.type).size()))
                     : QCoreApplication::translate("RevertBoneToAuto", "none");
    setText(QCoreApplication::translate("RevertBoneToAuto", "Revert %1 to auto (%2)")
                .arg(document.jointName(joint), typeText));
}

void RevertBoneToAuto::redo()
{
    if (m_displacedJoint >= 0)
        m_document.setAssignment(m_displacedJoint, BoneAssignment{});
    m_document.setAssignment(m_joint, m_after);
}

void RevertBoneToAuto::undo()
{
    m_document.setAssignment(m_joint, m_before);
    if (m_displacedJoint >= 0)
        m_document.setAssignment(m_displacedJoint, m_displacedBefore);
}

} // namespace rigscope::ui
