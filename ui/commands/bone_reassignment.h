#pragma once
// The state change shared by the commands that give one bone a new assignment: the bone's before and
// after, and the other bone that held the new type (it loses the type; undo gives it back). Not a command
// itself: AssignBoneType and RevertBoneToAuto hold one and add their own rules and texts.

#include "core/mapping/bone_mapping.h"

namespace rigscope::ui {

class CharacterDocument;

struct BoneReassignment {
    int joint = -1;
    BoneAssignment before;
    BoneAssignment after;
    int displacedJoint = -1; // the bone that had after's bone (either tier) and loses it, or -1
    BoneAssignment displacedBefore;

    // `joint` of `mapping` takes `after`; the bone holding after.human() (if another) is recorded as displaced.
    static BoneReassignment make(const BoneMapping& mapping, int joint, const BoneAssignment& after);

    void redo(CharacterDocument& document) const;
    void undo(CharacterDocument& document) const;
};

} // namespace rigscope::ui
