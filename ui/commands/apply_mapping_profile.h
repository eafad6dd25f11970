#pragma once
// Applies a mapping profile (read from a file by the caller) onto the current mapping, matching entries to
// joints by name as core/profile/profile_apply.h describes. The findings list shows the application's
// report (what applied, what did not match, conflicts). Undo restores the mapping and findings exactly.

#include "core/mapping/bone_mapping.h"
#include "core/profile/profile_apply.h"

#include <QUndoCommand>

namespace rigscope::ui {

class CharacterDocument;

class ApplyMappingProfile final : public QUndoCommand {
public:
    // Computes the result now; `document` must outlive the command. `profileName` names the profile in
    // the undo text (e.g. its file name).
    ApplyMappingProfile(CharacterDocument& document, const MappingProfile& profile, const QString& profileName,
                        QUndoCommand* parent = nullptr);

    void redo() override;
    void undo() override;

    const ProfileApplyReport& report() const { return m_report; }

private:
    CharacterDocument& m_document;
    BoneMapping m_before;
    BoneMapping m_after;
    ProfileApplyReport m_report;
};

} // namespace rigscope::ui
