#include "ui/commands/apply_mapping_profile.h"

#include "ui/document/character_document.h"

#include <QCoreApplication>

namespace rigscope::ui {

ApplyMappingProfile::ApplyMappingProfile(CharacterDocument& document, const MappingProfile& profile,
                                         const QString& profileName, QUndoCommand* parent)
    : QUndoCommand(parent), m_document(document), m_before(document.mapping()), m_after(document.mapping())
{
    m_report = applyMappingProfile(profile, document.character(), m_after);
    m_after.findings = m_report.findings();
    setText(QCoreApplication::translate("ApplyMappingProfile", "Apply profile %1").arg(profileName));
}

void ApplyMappingProfile::redo()
{
    m_document.setMapping(m_after);
}

void ApplyMappingProfile::undo()
{
    m_document.setMapping(m_before);
}

} // namespace rigscope::ui
