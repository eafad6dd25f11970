#include "ui/document/profile_preview.h"

#include "core/common/printable_text.h"
#include "ui/document/character_document.h"

#include <QCoreApplication>

namespace rigscope::ui {

ProfilePreview describeProfileApply(const ProfileApplyReport& report, const MappingProfile& profile,
                                    const CharacterDocument& document, const QString& profileName)
{
    ProfilePreview preview;
    preview.profileName = profileName;
    preview.sameRig = report.sameRig;
    std::vector<bool> covered(std::size_t(std::max(0, document.jointCount())), false);
    for (const ProfileMatch& match : report.applied) {
        const ProfileBone& entry = profile.bones.at(std::size_t(match.entry));
        const QString type =
            entry.type ? QString::fromLatin1(toString(*entry.type).data(), qsizetype(toString(*entry.type).size()))
                       : QCoreApplication::translate("ProfilePreview", "no type");
        preview.applied << QCoreApplication::translate("ProfilePreview", "%1 ← %2 (%3 match)")
                               .arg(document.jointLabel(match.joint), type, QLatin1String(toString(match.kind)));
        if (match.joint >= 0 && std::size_t(match.joint) < covered.size())
            covered[std::size_t(match.joint)] = true;
    }
    for (const std::string& name : report.unmatched)
        preview.unmatched << printableText(QString::fromStdString(name));
    for (const std::string& conflict : report.conflicts)
        preview.conflicts << printableText(QString::fromStdString(conflict));
    for (std::size_t joint = 0; joint < covered.size(); ++joint)
        if (!covered[joint])
            preview.uncovered << document.jointLabel(int(joint));
    return preview;
}

} // namespace rigscope::ui
