#pragma once
// Maps the skin again with another algorithm (smart / meep). Bones the artist set by hand keep their
// type: a re-map replaces the mapper's guesses, never the artist's work (a mapper's bone that had a type
// the artist gave to another bone loses it). Findings are the new mapper's. Undo restores the mapping
// exactly as it was.

#include "core/mapping/bone_mapping.h"

#include <QUndoCommand>

namespace rigscope::ui {

class CharacterDocument;

class RemapBones final : public QUndoCommand {
public:
    // Runs the mapper now, on the calling thread (tests, small rigs); `document` must outlive the command.
    RemapBones(CharacterDocument& document, MappingAlgorithm algorithm, QUndoCommand* parent = nullptr);
    // Takes `fresh`, the mapper's result computed elsewhere (the panel runs it on a worker thread) for the
    // document's current character; hand edits are merged in against the mapping as it is now.
    RemapBones(CharacterDocument& document, MappingAlgorithm algorithm, BoneMapping fresh,
               QUndoCommand* parent = nullptr);

    void redo() override;
    void undo() override;

    const BoneMapping& result() const { return m_after; }

    // The merge rule on its own, for tests: `fresh` with every hand-set bone of `previous` kept.
    static BoneMapping keepHandEdits(const BoneMapping& previous, BoneMapping fresh);

private:
    CharacterDocument& m_document;
    BoneMapping m_before;
    BoneMapping m_after;
};

} // namespace rigscope::ui
