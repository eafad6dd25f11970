// The rule checks on a mapping as it stands (side and hierarchy), the findings built from them, and the
// candidate ranking for a missing type, on a hand-written Mixamo-like joint tree.

#include "core/io/character_import.h"
#include "core/mapping/mapping_candidates.h"
#include "core/mapping/mapping_checks.h"
#include "tests/support/test_support.h"

#include <QObject>
#include <QTest>

#include <utility>

using namespace rigscope;
using T = HumanoidBoneType;

namespace {

// Joint names and parents; the canonical mapping below gives each of the 21 types its obvious bone.
SkeletonView makeView()
{
    const std::pair<const char*, int> joints[] = {
        {"mixamorig:Hips", -1},
        {"mixamorig:Spine", 0},
        {"mixamorig:Spine2", 1},
        {"mixamorig:Neck", 2},
        {"mixamorig:Head", 3},
        {"mixamorig:LeftShoulder", 2},
        {"mixamorig:LeftArm", 5},
        {"mixamorig:LeftForeArm", 6},
        {"mixamorig:LeftHand", 7},
        {"mixamorig:RightShoulder", 2},
        {"mixamorig:RightArm", 9},
        {"mixamorig:RightForeArm", 10},
        {"mixamorig:RightHand", 11},
        {"mixamorig:LeftUpLeg", 0},
        {"mixamorig:LeftLeg", 13},
        {"mixamorig:LeftFoot", 14},
        {"mixamorig:LeftToeBase", 15},
        {"mixamorig:RightUpLeg", 0},
        {"mixamorig:RightLeg", 17},
        {"mixamorig:RightFoot", 18},
        {"mixamorig:RightToeBase", 19},
        {"mixamorig:LeftHandThumb1", 8},
        {"Bone.001", 8},
    };
    SkeletonView view;
    for (const auto& [name, parent] : joints) {
        view.names.emplace_back(name);
        view.parent.push_back(parent);
    }
    view.restWorld.assign(view.names.size(), glm::vec3(0.0f));
    view.weighted.assign(view.names.size(), 1);
    return view;
}

constexpr std::pair<int, T> kCanonical[] = {
    {0, T::Hips},           {1, T::Spine},         {2, T::Chest},       {3, T::Neck},       {4, T::Head},
    {5, T::ShoulderLeft},   {6, T::UpperArmLeft},  {7, T::ForearmLeft}, {8, T::HandLeft},   {9, T::ShoulderRight},
    {10, T::UpperArmRight}, {11, T::ForearmRight}, {12, T::HandRight},  {13, T::ThighLeft}, {14, T::ShinLeft},
    {15, T::FootLeft},      {16, T::ToeLeft},      {17, T::ThighRight}, {18, T::ShinRight}, {19, T::FootRight},
    {20, T::ToeRight},
};

BoneMapping makeMapping()
{
    BoneMapping mapping;
    mapping.bones.resize(makeView().size());
    for (const auto& [joint, type] : kCanonical)
        mapping.bones[std::size_t(joint)] = BoneAssignment{type, 0.9f, false};
    return mapping;
}

// Edits: "joint=bone" sets a bone of either tier (clearing it from any other bone), "joint=" clears the bone.
BoneMapping edited(const QStringList& edits)
{
    BoneMapping mapping = makeMapping();
    for (const QString& edit : edits) {
        const QStringList parts = edit.split(QLatin1Char('='));
        const auto joint = std::size_t(parts[0].toInt());
        const std::optional<HumanBone> bone = parseHumanBone(parts[1].toStdString());
        if (bone) {
            const int holder = mapping.jointOf(*bone);
            if (holder >= 0)
                mapping.bones[std::size_t(holder)] = {};
        }
        mapping.bones[joint] = BoneAssignment{};
        mapping.bones[joint].setHuman(bone);
        mapping.bones[joint].confidence = bone ? 0.5f : 0.0f;
    }
    return mapping;
}

QStringList described(const BoneMapping& mapping, const SkeletonView& view)
{
    QStringList lines;
    for (const MappingViolation& violation : checkMappingRules(mapping, view))
        lines << QString::fromStdString(describeViolation(violation, view));
    return lines;
}

} // namespace

class TestMappingChecks : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void violations_data();
    void violations();
    void violationFields();
    void cyclicParentsTerminate();
    void isJointBelowRejectsBadIndices();
    void mapperViolationsSkipHandEdits();
    void missingTypesLine();
    void secondTierCoverageLine();
    void findingsReplaceTheStaleMissingLine();
    void candidatesForAMissingType();
    void candidatesSkipTheOtherSideAndHandEdits();
    void candidatesOnAnEmptyMapping();
    void realCharacters_data();
    void realCharacters();
};

void TestMappingChecks::violations_data()
{
    QTest::addColumn<QStringList>("edits");
    QTest::addColumn<QStringList>("expected");
    QTest::newRow("canonical") << QStringList{} << QStringList{};
    QTest::newRow("thighs swapped") << QStringList{QStringLiteral("17=thigh-left"), QStringLiteral("13=thigh-right")}
                                    << QStringList{
                                           QStringLiteral("side: 'mixamorig:RightUpLeg' is named right but mapped to "
                                                          "thigh-left"),
                                           QStringLiteral("side: 'mixamorig:LeftUpLeg' is named left but mapped to "
                                                          "thigh-right"),
                                           QStringLiteral("hierarchy: shin-left 'mixamorig:LeftLeg' is not below "
                                                          "thigh-left 'mixamorig:RightUpLeg'"),
                                           QStringLiteral("hierarchy: shin-right 'mixamorig:RightLeg' is not below "
                                                          "thigh-right 'mixamorig:LeftUpLeg'"),
                                       };
    // The absurd edit: a thumb as thigh-right.
    QTest::newRow("thumb as thigh-right")
        << QStringList{QStringLiteral("21=thigh-right")}
        << QStringList{
               QStringLiteral("side: 'mixamorig:LeftHandThumb1' is named left but mapped to thigh-right"),
               QStringLiteral("hierarchy: shin-right 'mixamorig:RightLeg' is not below thigh-right "
                              "'mixamorig:LeftHandThumb1'"),
           };
    QTest::newRow("child above its parent")
        << QStringList{QStringLiteral("14=thigh-left"), QStringLiteral("13=shin-left")}
        << QStringList{QStringLiteral(
               "hierarchy: shin-left 'mixamorig:LeftUpLeg' is not below thigh-left 'mixamorig:LeftLeg'")};
    // The seed mapper's kind of answer on Xbot: a spine bone as shin-right.
    QTest::newRow("spine as shin-right")
        << QStringList{QStringLiteral("1=shin-right")}
        << QStringList{
               QStringLiteral("hierarchy: shin-right 'mixamorig:Spine' is not below thigh-right "
                              "'mixamorig:RightUpLeg'"),
               QStringLiteral("hierarchy: foot-right 'mixamorig:RightFoot' is not below shin-right "
                              "'mixamorig:Spine'"),
           };
    QTest::newRow("unmapped ancestor type skipped") << QStringList{QStringLiteral("14=")} << QStringList{};
    // The second tier has the same rules: a thumb on its own hand is fine, on the other side it breaks both.
    QTest::newRow("thumb on its hand") << QStringList{QStringLiteral("21=thumb-metacarpal-left")} << QStringList{};
    QTest::newRow("thumb of the other hand")
        << QStringList{QStringLiteral("21=thumb-metacarpal-right")}
        << QStringList{
               QStringLiteral("side: 'mixamorig:LeftHandThumb1' is named left but mapped to thumb-metacarpal-right"),
               QStringLiteral("hierarchy: thumb-metacarpal-right 'mixamorig:LeftHandThumb1' is not below hand-right "
                              "'mixamorig:RightHand'"),
           };
    QTest::newRow("finger beside its hand")
        << QStringList{QStringLiteral("21=index-proximal-left"), QStringLiteral("22=hand-left")}
        << QStringList{QStringLiteral(
               "hierarchy: index-proximal-left 'mixamorig:LeftHandThumb1' is not below hand-left 'Bone.001'")};
    QTest::newRow("a name without a side word is no side violation")
        << QStringList{QStringLiteral("22=hand-right"), QStringLiteral("12=")}
        << QStringList{
               QStringLiteral("hierarchy: hand-right 'Bone.001' is not below forearm-right 'mixamorig:RightForeArm'")};
}

void TestMappingChecks::violations()
{
    QFETCH(QStringList, edits);
    QFETCH(QStringList, expected);
    QCOMPARE(described(edited(edits), makeView()), expected);
}

void TestMappingChecks::violationFields()
{
    const std::vector<MappingViolation> found =
        checkMappingRules(edited({QStringLiteral("14=thigh-left"), QStringLiteral("13=shin-left")}), makeView());
    QCOMPARE(found.size(), std::size_t(1));
    QVERIFY(found[0].rule == MappingRule::Hierarchy);
    QCOMPARE(found[0].joint, 13);
    QVERIFY(found[0].bone == HumanBone::ShinLeft);
    QCOMPARE(found[0].ancestorJoint, 14);
    QVERIFY(found[0].ancestorBone == HumanBone::ThighLeft);
    QCOMPARE(QByteArray(toString(MappingRule::Side)), QByteArray("side"));
    QCOMPARE(QByteArray(toString(MappingRule::Hierarchy)), QByteArray("hierarchy"));
}

void TestMappingChecks::cyclicParentsTerminate()
{
    SkeletonView view = makeView();
    view.parent[0] = 16;                 // hips under its own toe: 0 -> 16 -> 15 -> 14 -> 13 -> 0 -> ...
    QVERIFY(!isJointBelow(view, 4, 13)); // the walk ends after size() steps instead of circling
    QVERIFY(isJointBelow(view, 0, 13));
    QVERIFY(described(makeMapping(), view).isEmpty()); // every parent link of the mapping still holds
    view.parent[13] = 99;                              // an out-of-range parent ends the walk
    QVERIFY(!isJointBelow(view, 0, 13));
    QCOMPARE(described(makeMapping(), view),
             QStringList{QStringLiteral("hierarchy: thigh-left 'mixamorig:LeftUpLeg' is not below hips "
                                        "'mixamorig:Hips'")});
}

void TestMappingChecks::isJointBelowRejectsBadIndices()
{
    const SkeletonView view = makeView();
    QVERIFY(isJointBelow(view, 0, 16));
    QVERIFY(!isJointBelow(view, 16, 0));
    QVERIFY(!isJointBelow(view, 5, 5));
    QVERIFY(!isJointBelow(view, 0, -1));
    QVERIFY(!isJointBelow(view, 0, 1000));
}

void TestMappingChecks::mapperViolationsSkipHandEdits()
{
    BoneMapping mapping = edited({QStringLiteral("17=thigh-left"), QStringLiteral("13=thigh-right")});
    const SkeletonView view = makeView();
    // Four violations on four bones (13, 14, 17, 18); the two thighs count once each.
    QCOMPARE(countMapperViolations(mapping, checkMappingRules(mapping, view)), 4);
    mapping.bones[17].setByHand = true;
    QCOMPARE(countMapperViolations(mapping, checkMappingRules(mapping, view)), 3);
    QCOMPARE(countMapperViolations(makeMapping(), checkMappingRules(makeMapping(), view)), 0);
}

void TestMappingChecks::missingTypesLine()
{
    QCOMPARE(missingTypesFinding(makeMapping()), std::string());
    QCOMPARE(missingTypesFinding(edited({QStringLiteral("15="), QStringLiteral("20=")})),
             std::string("missing types: foot-left toe-right"));
    QCOMPARE(missingTypesFinding(std::vector<T>{}), std::string());
}

void TestMappingChecks::secondTierCoverageLine()
{
    BoneMapping mapping = makeMapping();
    QCOMPARE(secondTierCoverageFinding(mapping),
             std::string("second tier: none mapped (fingers, eyes, jaw, upper chest)"));
    // Every second-tier bone but two, on bones of their own (the 21 stay where they are).
    mapping.bones.resize(mapping.bones.size() + kSecondTierBoneCount);
    for (int k = 0; k < kSecondTierBoneCount; ++k) {
        const auto bone = static_cast<HumanBone>(kHumanoidBoneTypeCount + k);
        if (bone != HumanBone::Jaw && bone != HumanBone::LittleDistalRight)
            mapping.bones[mapping.bones.size() - kSecondTierBoneCount + std::size_t(k)].setHuman(bone);
    }
    QCOMPARE(secondTierCoverageFinding(mapping),
             std::string("second tier: 32 of 34 mapped; missing: jaw little-distal-right"));
    mapping.bones.back().setHuman(HumanBone::LittleDistalRight);
    mapping.bones[mapping.bones.size() - kSecondTierBoneCount + 1].setHuman(HumanBone::Jaw);
    QCOMPARE(secondTierCoverageFinding(mapping), std::string("second tier: all 34 mapped"));
    QCOMPARE(secondTierCoverageFinding(BoneMapping{}),
             std::string("second tier: none mapped (fingers, eyes, jaw, upper chest)"));
}

void TestMappingChecks::findingsReplaceTheStaleMissingLine()
{
    BoneMapping mapping = makeMapping();
    mapping.findings = {"ambiguous: another reading of the limbs scores almost as well",
                        "missing types: foot-left"}; // stale: foot-left is mapped now
    const std::vector<std::string> expected = {"ambiguous: another reading of the limbs scores almost as well"};
    QCOMPARE(findingsFor(mapping, makeView()), expected);
    mapping.bones[20] = {};
    const std::vector<std::string> withMissing = {"ambiguous: another reading of the limbs scores almost as well",
                                                  "missing types: toe-right"};
    QCOMPARE(findingsFor(mapping, makeView()), withMissing);
    mapping.bones[17] = {T::ThighLeft, 1.0f, true};
    mapping.bones[13] = {};
    const std::vector<std::string> lines = findingsFor(mapping, makeView());
    QCOMPARE(lines.size(), std::size_t(4));
    QCOMPARE(lines[1], std::string("missing types: thigh-right toe-right"));
    QVERIFY(lines[2].rfind("side: 'mixamorig:RightUpLeg'", 0) == 0);
}

void TestMappingChecks::candidatesForAMissingType()
{
    const SkeletonView view = makeView();
    BoneMapping mapping = edited({QStringLiteral("15=")});
    const std::vector<MappingCandidate> ranked = rankMappingCandidates(mapping, view, T::FootLeft, 3);
    QVERIFY(!ranked.empty());
    QVERIFY(ranked.size() <= 3);
    QCOMPARE(ranked.front().joint, 15);
    for (std::size_t i = 1; i < ranked.size(); ++i)
        QVERIFY(ranked[i - 1].score >= ranked[i].score);
    // The right foot is never offered for the left one.
    for (const MappingCandidate& candidate : rankMappingCandidates(mapping, view, T::FootLeft, 100))
        QVERIFY(candidate.joint != 19);
}

void TestMappingChecks::candidatesSkipTheOtherSideAndHandEdits()
{
    const SkeletonView view = makeView();
    BoneMapping mapping = edited({QStringLiteral("8=")});
    mapping.bones[7].setByHand = true; // forearm-left, by hand: never offered
    for (const MappingCandidate& candidate : rankMappingCandidates(mapping, view, T::HandLeft, 100)) {
        QVERIFY(candidate.joint != 7);
        QVERIFY(candidate.joint != 12);
    }
    QCOMPARE(rankMappingCandidates(mapping, view, T::HandLeft, 1).front().joint, 8);
    QCOMPARE(rankMappingCandidates(mapping, view, T::HandLeft, 0).size(), std::size_t(0));
}

void TestMappingChecks::candidatesOnAnEmptyMapping()
{
    QVERIFY(rankMappingCandidates(BoneMapping{}, SkeletonView{}, T::Hips).empty());
    QVERIFY(checkMappingRules(BoneMapping{}, SkeletonView{}).empty());
    QVERIFY(findingsFor(BoneMapping{}, SkeletonView{}).size() == 1); // everything is missing
}

void TestMappingChecks::realCharacters_data()
{
    QTest::addColumn<QString>("file");
    QTest::newRow("Xbot") << QStringLiteral("Xbot.glb");
    QTest::newRow("Soldier") << QStringLiteral("Soldier.glb");
    QTest::newRow("RobotExpressive") << QStringLiteral("RobotExpressive.glb");
    QTest::newRow("Fox") << QStringLiteral("Fox.glb");
}

void TestMappingChecks::realCharacters()
{
    QFETCH(QString, file);
    const QString path = test::assetPath(file);
    if (path.isEmpty())
        QSKIP("the shared characters are not available");
    const Result<Character> loaded = loadCharacter(path.toStdString());
    QVERIFY2(loaded.ok(), loaded.ok() ? "" : loaded.error().toString().c_str());
    const SkeletonView view = buildSkeletonView(loaded.value(), 0);
    // The smart mapper enforces the hierarchy and follows side names: its answer breaks no rule.
    const BoneMapping smart = mapBones(loaded.value(), MappingAlgorithm::Smart, 0);
    QVERIFY(checkMappingRules(smart, view).empty());
    // The seed's name-only greedy gives all 21 types away and many of them break a rule (on Xbot, the
    // issue's example: Spine1 as shin-right).
    const BoneMapping meep = mapBones(loaded.value(), MappingAlgorithm::Meep, 0);
    const std::vector<MappingViolation> violations = checkMappingRules(meep, view);
    QVERIFY(countMapperViolations(meep, violations) >= 10);
    if (file == QLatin1String("Xbot.glb")) {
        bool spine = false;
        for (const MappingViolation& violation : violations)
            spine = spine || describeViolation(violation, view) ==
                                 "hierarchy: shin-right 'mixamorig:Spine1' is not below thigh-right "
                                 "'mixamorig:RightLeg'";
        QVERIFY(spine);
    }
}

QTEST_APPLESS_MAIN(TestMappingChecks)
#include "test_mapping_checks.moc"
