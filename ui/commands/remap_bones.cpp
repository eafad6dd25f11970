#include "ui/commands/remap_bones.h"

#include "ui/document/character_document.h"

#include <QCoreApplication>

namespace rigscope::ui {

RemapBones::RemapBones(CharacterDocument& document, const MappingRequest& request, QUndoCommand* parent)
    : RemapBones(document, document.opened()->resolveMapping(request), parent)
{
}

RemapBones::RemapBones(CharacterDocument& document, BoneMapping fresh, QUndoCommand* parent)
    : QUndoCommand(parent), m_document(document), m_before(document.mapping())
{
    const bool declarationChanged = fresh.declarationIgnored != m_before.declarationIgnored;
    const QString how = QLatin1String(toString(fresh.algorithm));
    m_after = keepHandEdits(m_before, std::move(fresh));
    if (!declarationChanged)
        setText(QCoreApplication::translate("RemapBones", "Re-map bones (%1)").arg(how));
    else if (m_after.declarationIgnored)
        setText(QCoreApplication::translate("RemapBones", "Ignore the file's mapping (%1)").arg(how));
    else
        setText(QCoreApplication::translate("RemapBones", "Use the file's mapping"));
}

BoneMapping RemapBones::keepHandEdits(const BoneMapping& previous, BoneMapping fresh)
{
    if (fresh.bones.size() != previous.bones.size())
        return fresh;
    for (std::size_t i = 0; i < previous.bones.size(); ++i) {
        const BoneAssignment& kept = previous.bones[i];
        if (!kept.setByHand)
            continue;
        if (const std::optional<HumanBone> bone = kept.human()) {
            for (std::size_t k = 0; k < fresh.bones.size(); ++k)
                if (k != i && fresh.bones[k].human() == bone && !previous.bones[k].setByHand)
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
