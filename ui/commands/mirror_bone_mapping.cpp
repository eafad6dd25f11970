#include "ui/commands/mirror_bone_mapping.h"

#include "core/mapping/mapping_mirror.h"
#include "ui/document/character_document.h"

#include <QCoreApplication>

namespace rigscope::ui {

MirrorBoneMapping::MirrorBoneMapping(CharacterDocument& document, QUndoCommand* parent)
    : QUndoCommand(parent), m_document(document)
{
    const BoneMapping& mapping = document.mapping();
    for (const MirroredBone& swapped : mirrorSides(mapping)) {
        m_joints.push_back(swapped.joint);
        m_before.push_back(mapping.bones[std::size_t(swapped.joint)]);
        m_after.push_back(swapped.after);
    }
    setObsolete(m_joints.empty());
    setText(QCoreApplication::translate("MirrorBoneMapping", "Mirror left/right (%n bones)", nullptr, swappedCount()));
}

void MirrorBoneMapping::apply(bool forward)
{
    // Each type is unique in the mapping before and after (the swap is a bijection on sided types), so
    // setting bones one by one never leaves a type on two bones for longer than the loop.
    const std::vector<BoneAssignment>& values = forward ? m_after : m_before;
    for (std::size_t i = 0; i < m_joints.size(); ++i)
        m_document.setAssignment(m_joints[i], values[i]);
}

void MirrorBoneMapping::redo()
{
    apply(true);
}

void MirrorBoneMapping::undo()
{
    apply(false);
}

} // namespace rigscope::ui
