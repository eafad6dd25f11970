#pragma once
// After a reload: the mapping edits of the previous version (hand-set bones and bones that differ from the
// mapper, such as the one an edit took a type from), applied to the fresh mapping by joint
// name (core applyHandEdits) as one undoable step, so that they still count as unsaved edits and Undo shows
// the mapper's own answer for the new file. The text says how many edits were kept.

#include "core/mapping/hand_edit_transfer.h"

#include <QUndoCommand>

namespace rigscope::ui {

class CharacterDocument;

class ReapplyHandEdits final : public QUndoCommand {
public:
    // Computes the result now, from the document's current (fresh) mapping; `document` must outlive it.
    ReapplyHandEdits(CharacterDocument& document, const std::vector<HandEdit>& edits, QUndoCommand* parent = nullptr);

    const HandEditTransfer& transfer() const { return m_transfer; }

    void redo() override;
    void undo() override;

private:
    CharacterDocument& m_document;
    BoneMapping m_before;
    BoneMapping m_after;
    HandEditTransfer m_transfer;
};

} // namespace rigscope::ui
