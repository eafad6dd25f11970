#pragma once
// The artist sets (or clears) the humanoid type of one joint. A type belongs to one bone at most, so a
// bone that had the type before loses it; undo gives it back. The edited bone is marked as set by hand
// with confidence 1. Consecutive commands never merge: each pick in the type combo is one undo step.
// The text names the bone ("Set LeftFoot to foot-left"), or both bones when the type moves from one to the
// other ("Move foot-left from LeftToeBase to LeftFoot").

#include "core/mapping/bone_mapping.h"
#include "ui/commands/bone_reassignment.h"

#include <QUndoCommand>

#include <optional>

namespace rigscope::ui {

class CharacterDocument;

class AssignBoneType final : public QUndoCommand {
public:
    // `document` must outlive the command (it owns the undo stack the command goes on).
    AssignBoneType(CharacterDocument& document, int joint, std::optional<HumanoidBoneType> type,
                   QUndoCommand* parent = nullptr);
    // The same with a bone of either tier (a second-tier bone: fingers, eyes, jaw, upper chest).
    AssignBoneType(CharacterDocument& document, int joint, HumanBone bone, QUndoCommand* parent = nullptr);

    void redo() override;
    void undo() override;

    int joint() const { return m_change.joint; }
    // The bone that had the type before and lost it, or -1.
    int displacedJoint() const { return m_change.displacedJoint; }

private:
    AssignBoneType(CharacterDocument& document, int joint, std::optional<HumanBone> bone, QUndoCommand* parent, int);

    CharacterDocument& m_document;
    BoneReassignment m_change;
};

} // namespace rigscope::ui
