#pragma once
// The mapping as it stands, checked: after every change of the document's mapping (an edit, its undo, a
// re-map, a profile, a new character) the rule violations and the findings are recomputed with the core
// checks (core/mapping/mapping_checks.h), and reviewed() is emitted. The mapping table, the findings list,
// the body diagram and the seed-mapper banner all read this one review, so they never disagree.
//
// The joint tree and names (a SkeletonView) are built once per character. Recomputing is linear in the
// joints (21 types, each one parent walk): cheap enough to run synchronously on every edit.

#include "core/mapping/mapping_checks.h"
#include "core/mapping/skeleton_analysis.h"

#include <QObject>
#include <QString>
#include <QStringList>

#include <vector>

namespace rigscope::ui {

class CharacterDocument;

// What the body diagram shows for one humanoid type.
enum class TypeStatus : std::uint8_t {
    Mapped,        // one bone has it, with a good confidence and no rule broken
    Missing,       // no bone has it
    Violation,     // its bone breaks a side or hierarchy rule
    LowConfidence, // its bone has it with confidence below kLowMappingConfidence
};

class MappingReview final : public QObject {
    Q_OBJECT
public:
    // `document` must outlive the review.
    explicit MappingReview(CharacterDocument& document, QObject* parent = nullptr);

    const CharacterDocument& document() const { return m_document; }
    // Names and joint tree of the mapped skin (empty without a skin).
    const SkeletonView& skeleton() const { return m_view; }
    const std::vector<MappingViolation>& violations() const { return m_violations; }
    // findingsFor(mapping): the mapper's or profile's notes, current missing types, the second tier's coverage
    // (secondTierCoverageFinding), one line per violation (last).
    const QStringList& findings() const { return m_findings; }
    // The violation lines of one joint (empty when it breaks no rule or is out of range).
    QStringList violationsOf(int joint) const;
    TypeStatus status(HumanoidBoneType type) const;
    // Either tier (the rules cover both).
    TypeStatus status(HumanBone bone) const;
    // Bones the mapper (not the artist) assigned, and how many of those break a rule.
    int mapperAnswerCount() const;
    int mapperViolationCount() const;

Q_SIGNALS:
    void reviewed(); // violations and findings are current again

private:
    void rebuildSkeleton();
    void review();

    CharacterDocument& m_document;
    SkeletonView m_view;
    std::vector<MappingViolation> m_violations;
    std::vector<QStringList> m_violationsOfJoint;
    QStringList m_findings;
};

} // namespace rigscope::ui
