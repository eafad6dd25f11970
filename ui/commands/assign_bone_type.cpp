#include "ui/commands/assign_bone_type.h"

#include "ui/document/character_document.h"

#include <QCoreApplication>

namespace rigscope::ui {

AssignBoneType::AssignBoneType(CharacterDocument& document, int joint, std::optional<HumanoidBoneType> type,
                               QUndoCommand* parent)
    : QUndoCommand(parent), m_document(document), m_joint(joint)
{
    const BoneMapping& mapping = document.mapping();
    m_before = mapping.bones.at(static_cast<std::size_t>(joint));
    m_after = BoneAssignment{type, type ? 1.0f : 0.0f, true};
    if (type) {
        const int holder = mapping.jointOf(*type);
        if (holder >= 0 && holder != joint) {
            m_displacedJoint = holder;
            m_displacedBefore = mapping.bones.at(static_cast<std::size_t>(holder));
        }
    }
    const QString typeText = type ? QString::fromLatin1(toString(*type).data(), qsizetype(toString(*type).size()))
                                  : QCoreApplication::translate("AssignBoneType", "none");
    // A type moving between bones names both, so the Edit menu says what undo will give back.
    if (m_displacedJoint >= 0)
        setText(QCoreApplication::translate("AssignBoneType", "Move %1 from %2 to %3")
                    .arg(typeText, document.jointName(m_displacedJoint), document.jointName(joint)));
    else
        setText(QCoreApplication::translate("AssignBoneType", "Set %1 to %2").arg(document.jointName(joint), typeText));
}

void AssignBoneType::redo()
{
    if (m_displacedJoint >= 0)
        m_document.setAssignment(m_displacedJoint, BoneAssignment{});
    m_document.setAssignment(m_joint, m_after);
}

void AssignBoneType::undo()
{
    m_document.setAssignment(m_joint, m_before);
    if (m_displacedJoint >= 0)
        m_document.setAssignment(m_displacedJoint, m_displacedBefore);
}

} // namespace rigscope::ui
