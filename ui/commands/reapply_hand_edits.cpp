#include "ui/commands/reapply_hand_edits.h"

#include "ui/document/character_document.h"

#include <QCoreApplication>

namespace rigscope::ui {

ReapplyHandEdits::ReapplyHandEdits(CharacterDocument& document, const std::vector<HandEdit>& edits,
                                   QUndoCommand* parent)
    : QUndoCommand(parent), m_document(document), m_before(document.mapping()), m_after(document.mapping())
{
    m_transfer = applyHandEdits(document.character(), m_after, edits);
    setText(QCoreApplication::translate("ReapplyHandEdits", "Keep the mapping edits of %n bone(s) after reload",
                                        nullptr, int(m_transfer.kept.size())));
}

void ReapplyHandEdits::redo()
{
    m_document.setMapping(m_after);
}

void ReapplyHandEdits::undo()
{
    m_document.setMapping(m_before);
}

} // namespace rigscope::ui
