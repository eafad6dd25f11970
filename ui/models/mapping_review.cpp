#include "ui/models/mapping_review.h"

#include "core/common/printable_text.h"
#include "ui/document/character_document.h"

namespace rigscope::ui {

MappingReview::MappingReview(CharacterDocument& document, QObject* parent) : QObject(parent), m_document(document)
{
    rebuildSkeleton();
    review();
    connect(&m_document, &CharacterDocument::characterChanged, this, [this] {
        rebuildSkeleton();
        review();
    });
    connect(&m_document, &CharacterDocument::assignmentChanged, this, &MappingReview::review);
    connect(&m_document, &CharacterDocument::mappingReset, this, &MappingReview::review);
}

void MappingReview::rebuildSkeleton()
{
    m_view = m_document.jointCount() > 0 ? buildSkeletonView(m_document.character(), m_document.mapping().skin)
                                         : SkeletonView{};
}

void MappingReview::review()
{
    const BoneMapping& mapping = m_document.mapping();
    m_violations.clear();
    m_violationsOfJoint.assign(mapping.bones.size(), {});
    m_findings.clear();
    // A mapping without bones (no skin) has nothing to review; the panel says so itself.
    if (!mapping.bones.empty() && m_view.size() == mapping.bones.size()) {
        m_violations = checkMappingRules(mapping, m_view);
        for (const MappingViolation& violation : m_violations)
            m_violationsOfJoint[std::size_t(violation.joint)]
                << printableText(QString::fromStdString(describeViolation(violation, m_view)));
        for (const std::string& line : findingsFor(mapping, m_view))
            m_findings << printableText(QString::fromStdString(line));
        // Both tiers' coverage: the second tier's line goes before the violation lines, which stay last.
        m_findings.insert(m_findings.size() - qsizetype(m_violations.size()),
                          QString::fromStdString(secondTierCoverageFinding(mapping)));
    }
    Q_EMIT reviewed();
}

QStringList MappingReview::violationsOf(int joint) const
{
    if (joint < 0 || joint >= static_cast<int>(m_violationsOfJoint.size()))
        return {};
    return m_violationsOfJoint[std::size_t(joint)];
}

TypeStatus MappingReview::status(HumanBone bone) const
{
    const BoneMapping& mapping = m_document.mapping();
    const int joint = mapping.jointOf(bone);
    if (joint < 0)
        return TypeStatus::Missing;
    for (const MappingViolation& violation : m_violations)
        if (violation.bone == bone)
            return TypeStatus::Violation;
    if (mapping.bones[std::size_t(joint)].confidence < kLowMappingConfidence)
        return TypeStatus::LowConfidence;
    return TypeStatus::Mapped;
}

TypeStatus MappingReview::status(HumanoidBoneType type) const
{
    return status(toHumanBone(type));
}

int MappingReview::mapperAnswerCount() const
{
    int count = 0;
    for (const BoneAssignment& bone : m_document.mapping().bones)
        count += bone.type && !bone.setByHand ? 1 : 0; // the seed's 21: what the banner's rules are about
    return count;
}

int MappingReview::mapperViolationCount() const
{
    return countMapperViolations(m_document.mapping(), m_violations);
}

} // namespace rigscope::ui
