#include "ui/commands/mirror_bone_mapping.h"

#include "ui/document/character_document.h"

#include <QCoreApplication>

namespace rigscope::ui {

MirrorBoneMapping::MirrorBoneMapping(CharacterDocument& document, QUndoCommand* parent)
    : QUndoCommand(parent), m_document(document)
{
    const BoneMapping& mapping = document.mapping();
    for (std::size_t j = 0; j < mapping.bones.size(); ++j) {
        const BoneAssignment& bone = mapping.bones[j];
        if (!bone.type || sideOf(*bone.type) == BodySide::Center)
            continue;
        m_joints.push_back(static_cast<int>(j));
        m_before.push_back(bone);
        m_after.push_back(BoneAssignment{mirrored(*bone.type), bone.confidence, true});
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
