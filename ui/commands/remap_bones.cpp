#include "ui/commands/remap_bones.h"

#include "ui/document/character_document.h"

#include <QCoreApplication>

namespace rigscope::ui {

RemapBones::RemapBones(CharacterDocument& document, MappingAlgorithm algorithm, QUndoCommand* parent)
    : RemapBones(document, algorithm, mapBones(document.character(), algorithm, document.mapping().skin), parent)
{
}

RemapBones::RemapBones(CharacterDocument& document, MappingAlgorithm algorithm, BoneMapping fresh, QUndoCommand* parent)
    : QUndoCommand(parent), m_document(document), m_before(document.mapping())
{
    m_after = keepHandEdits(m_before, std::move(fresh));
    setText(QCoreApplication::translate("RemapBones", "Re-map bones (%1)").arg(QLatin1String(toString(algorithm))));
}

BoneMapping RemapBones::keepHandEdits(const BoneMapping& previous, BoneMapping fresh)
{
    if (fresh.bones.size() != previous.bones.size())
        return fresh;
    for (std::size_t i = 0; i < previous.bones.size(); ++i) {
        const BoneAssignment& kept = previous.bones[i];
        if (!kept.setByHand)
            continue;
        if (kept.type) {
            for (std::size_t k = 0; k < fresh.bones.size(); ++k)
                if (k != i && fresh.bones[k].type == kept.type && !previous.bones[k].setByHand)
                    fresh.bones[k] = BoneAssignment{};
        }
        fresh.bones[i] = kept;
    }
    return fresh;
}

void RemapBones::redo()
{
    m_document.setMapping(m_after);
}

void RemapBones::undo()
{
    m_document.setMapping(m_before);
}

} // namespace rigscope::ui
