#pragma once
// The artist gives one bone back to the mapper: the bone takes the answer the document's mapping algorithm
// gives for it now (its type and confidence, setByHand false), or no type when the mapper gives it none. If
// that type is held by another bone the mapper did not give it to, the artist's choice wins when that bone
// was set by hand (the reverted bone then stays without a type), else the other bone loses it. Undo
// restores both bones exactly. The text reads "Revert LeftFoot to auto (foot-left)".

#include "core/mapping/bone_mapping.h"
#include "ui/commands/bone_reassignment.h"

#include <QUndoCommand>

namespace rigscope::ui {

class CharacterDocument;

class RevertBoneToAuto final : public QUndoCommand {
public:
    // Runs the mapper now; `document` must outlive the command and `joint` must be a joint of its skin.
    RevertBoneToAuto(CharacterDocument& document, int joint, QUndoCommand* parent = nullptr);

    void redo() override;
    void undo() override;

    const BoneAssignment& result() const { return m_change.after; }
    int displacedJoint() const { return m_change.displacedJoint; } // -1 when no other bone loses its type

private:
    CharacterDocument& m_document;
    BoneReassignment m_change;
};

} // namespace rigscope::ui
