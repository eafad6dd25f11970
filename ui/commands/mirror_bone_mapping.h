#pragma once
// Swaps the sides of the whole mapping in one undoable step (core/mapping/mapping_mirror.h): every left bone of
// either tier becomes its right twin and every right bone its left twin (shoulder-left <-> shoulder-right, eyes,
// every finger bone); centre bones stay. This is the fix for a mapper that read the rig's left and right the wrong way
// round (a rest pose facing -Z, names without side words). Swapped bones count as set by hand; their confidence stays.
// The text reads "Mirror left/right (N bones)". A mapping without sided types gives an empty command
// (isObsolete(), so the undo stack drops it).

#include "core/mapping/bone_mapping.h"

#include <QUndoCommand>

namespace rigscope::ui {

class CharacterDocument;

class MirrorBoneMapping final : public QUndoCommand {
public:
    // `document` must outlive the command.
    explicit MirrorBoneMapping(CharacterDocument& document, QUndoCommand* parent = nullptr);

    void redo() override;
    void undo() override;

    int swappedCount() const { return static_cast<int>(m_joints.size()); }

private:
    void apply(bool forward);

    CharacterDocument& m_document;
    std::vector<int> m_joints; // bones with a sided type
    std::vector<BoneAssignment> m_before;
    std::vector<BoneAssignment> m_after;
};

} // namespace rigscope::ui
