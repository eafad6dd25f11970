#include "ui/commands/bone_reassignment.h"

#include "ui/document/character_document.h"

namespace rigscope::ui {

BoneReassignment BoneReassignment::make(const BoneMapping& mapping, int joint, const BoneAssignment& after)
{
    BoneReassignment change;
    change.joint = joint;
    change.before = mapping.bones.at(static_cast<std::size_t>(joint));
    change.after = after;
    if (const std::optional<HumanBone> bone = after.human()) {
        const int holder = mapping.jointOf(*bone);
        if (holder >= 0 && holder != joint) {
            change.displacedJoint = holder;
            change.displacedBefore = mapping.bones.at(static_cast<std::size_t>(holder));
        }
    }
    return change;
}

void BoneReassignment::redo(CharacterDocument& document) const
{
    if (displacedJoint >= 0)
        document.setAssignment(displacedJoint, BoneAssignment{});
    document.setAssignment(joint, after);
}

void BoneReassignment::undo(CharacterDocument& document) const
{
    document.setAssignment(joint, before);
    if (displacedJoint >= 0)
        document.setAssignment(displacedJoint, displacedBefore);
}

} // namespace rigscope::ui
