#pragma once
// Maps the skin again with another algorithm (smart / meep), or with or without the file's own mapping. The
// automatic answer is the one rule of core/session/resolve_mapping.h (the file's declared bones, the mapper for
// the rest). Bones the artist set by hand keep their bone, either tier: a re-map replaces the automatic answer,
// never the artist's work (an automatic bone that had a bone the artist gave to another loses it). Findings are
// the new answer's. Undo restores the mapping exactly as it was.

#include "core/mapping/bone_mapping.h"
#include "core/session/resolve_mapping.h"

#include <QUndoCommand>

namespace rigscope::ui {

class CharacterDocument;

class RemapBones final : public QUndoCommand {
public:
    // Resolves the mapping now, on the calling thread (tests, small rigs); `document` must outlive the command.
    RemapBones(CharacterDocument& document, const MappingRequest& request, QUndoCommand* parent = nullptr);
    // Takes `fresh`, the resolved mapping computed elsewhere (the panel runs it on a worker thread) for the
    // document's current character; hand edits are merged in against the mapping as it is now.
    RemapBones(CharacterDocument& document, BoneMapping fresh, QUndoCommand* parent = nullptr);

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
