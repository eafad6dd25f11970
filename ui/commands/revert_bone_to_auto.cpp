#include "ui/commands/revert_bone_to_auto.h"

#include "ui/document/character_document.h"

#include <QCoreApplication>

namespace rigscope::ui {

namespace {

// The automatic answer for `joint` now (the file's declared bone, else the mapper's), or nothing when an artist's
// bone holds that bone, either tier (their choice wins).
BoneAssignment autoAssignment(const CharacterDocument& document, int joint)
{
    const BoneMapping& mapping = document.mapping();
    const BoneMapping fresh = document.opened()->resolveMapping(MappingRequest::of(mapping));
    BoneAssignment answer;
    if (static_cast<std::size_t>(joint) < fresh.bones.size())
        answer = fresh.bones[static_cast<std::size_t>(joint)];
    answer.setByHand = false;
    if (const std::optional<HumanBone> bone = answer.human()) {
        const int holder = mapping.jointOf(*bone);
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
    const std::optional<HumanBone> bone = m_change.after.human();
    const QString typeText = bone ? QString::fromLatin1(toString(*bone).data(), qsizetype(toString(*bone).size()))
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
