#pragma once
// What applying a mapping profile would do, in words, for the preview the artist confirms before the
// profile is applied (core/profile/profile_apply.h computes it; nothing is applied to build this).

#include "core/profile/profile_apply.h"

#include <QString>
#include <QStringList>

namespace rigscope::ui {

class CharacterDocument;

struct ProfilePreview {
    QString profileName;   // the profile's file name
    bool sameRig = false;  // made on this very rig (same joint count and names)
    QStringList applied;   // "LeftFoot ← foot-left (namespace match)", one per applied entry, profile order
    QStringList unmatched; // profile entries that matched no bone
    QStringList conflicts; // the report's conflict lines
    QStringList uncovered; // joints no profile entry matched: they keep what they have now
};

// The preview of `report` (from applyMappingProfile of `profile` on a copy of the document's mapping).
ProfilePreview describeProfileApply(const ProfileApplyReport& report, const MappingProfile& profile,
                                    const CharacterDocument& document, const QString& profileName);

} // namespace rigscope::ui
