// Applying a mapping profile onto another rig: the four matching stages, what is applied and what is kept,
// and every kind of conflict. Rigs and mappings are built by hand, so no mapper's choices are involved.

#include "core/profile/profile_apply.h"
#include "tests/core/profile/rig_fixture.h"
#include "tests/support/test_support.h"

using namespace rigscope;
using rigscope::test::characterWithJoints;
using rigscope::test::mappingWithTypes;
using Type = HumanoidBoneType;

Q_DECLARE_METATYPE(std::vector<std::string>)

namespace {

MappingProfile profileOf(const std::vector<ProfileBone>& bones)
{
    MappingProfile profile;
    profile.bones = bones;
    std::vector<std::string> names;
    for (const ProfileBone& bone : bones)
        names.push_back(bone.name);
    profile.rig.jointCount = int(names.size());
    profile.rig.jointNamesHash = jointNamesHash(names);
    return profile;
}

std::vector<std::optional<Type>> typesOf(const BoneMapping& mapping)
{
    std::vector<std::optional<Type>> types;
    for (const BoneAssignment& bone : mapping.bones)
        types.push_back(bone.type);
    return types;
}

} // namespace

class TestProfileApply : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void stripNamespaces_data()
    {
        QTest::addColumn<std::vector<std::string>>("names");
        QTest::addColumn<std::vector<std::string>>("expected");
        using V = std::vector<std::string>;
        QTest::newRow("mixamo") << V{"mixamorig:Hips", "mixamorig1:Spine"} << V{"Hips", "Spine"};
        QTest::newRow("nested namespaces") << V{"a:b:Hips"} << V{"Hips"};
        QTest::newRow("dag path") << V{"Group|Rig|Hips"} << V{"Hips"};
        QTest::newRow("no namespace") << V{"Hips", "thigh.L"} << V{"Hips", "thigh.L"};
        QTest::newRow("namespace only") << V{"rig:"} << V{""};
    }
    void stripNamespaces()
    {
        QFETCH(std::vector<std::string>, names);
        QFETCH(std::vector<std::string>, expected);
        QCOMPARE(rigscope::stripNamespaces(names), expected);
    }

    void stripCommonPrefixes_data()
    {
        QTest::addColumn<std::vector<std::string>>("names");
        QTest::addColumn<std::vector<std::string>>("expected");
        using V = std::vector<std::string>;
        QTest::newRow("Armature_") << V{"Armature_Hips", "Armature_Spine", "Armature_Head"}
                                   << V{"Hips", "Spine", "Head"};
        QTest::newRow("Bip01 with its root bone") << V{"Bip01", "Bip01 Pelvis", "Bip01 L Thigh", "Bip01 R Thigh"}
                                                  << V{"Bip01", "Pelvis", "L Thigh", "R Thigh"};
        QTest::newRow("two segments") << V{"CC_Base_Hip", "CC_Base_Waist", "CC_Base_L_Thigh"}
                                      << V{"Hip", "Waist", "L_Thigh"};
        QTest::newRow("DEF- majority") << V{"DEF-spine", "DEF-thigh.L", "ORG-face"}
                                       << V{"spine", "thigh.L", "ORG-face"};
        QTest::newRow("half is not a majority")
            << V{"L_Arm", "L_Leg", "R_Arm", "R_Leg"} << V{"L_Arm", "L_Leg", "R_Arm", "R_Leg"};
        QTest::newRow("no separators") << V{"Hips", "Spine"} << V{"Hips", "Spine"};
        QTest::newRow("a single name keeps its prefix") << V{"Armature_Hips"} << V{"Armature_Hips"};
    }
    void stripCommonPrefixes()
    {
        QFETCH(std::vector<std::string>, names);
        QFETCH(std::vector<std::string>, expected);
        QCOMPARE(rigscope::stripCommonPrefixes(names), expected);
    }

    void exactNamesOnTheSameRig()
    {
        const Character character = characterWithJoints({"Hips", "Spine", "Tail"});
        BoneMapping mapping = mappingWithTypes({Type::Spine, Type::Hips, Type::Chest}); // a wrong mapping
        const MappingProfile profile =
            profileOf({{"Hips", Type::Hips, false}, {"Spine", Type::Spine, true}, {"Tail", std::nullopt, true}});
        const ProfileApplyReport report = applyMappingProfile(profile, character, mapping);
        QVERIFY(report.sameRig);
        QCOMPARE(report.applied.size(), std::size_t(3));
        for (const ProfileMatch& match : report.applied)
            QCOMPARE(match.kind, ProfileMatchKind::Exact);
        QVERIFY(report.unmatched.empty());
        QVERIFY(report.conflicts.empty());
        QCOMPARE(typesOf(mapping), (std::vector<std::optional<Type>>{Type::Hips, Type::Spine, std::nullopt}));
        QCOMPARE(mapping.bones[0].confidence, 1.0f);
        QCOMPARE(mapping.bones[2].confidence, 0.0f);
        QVERIFY(!mapping.bones[0].setByHand);
        QVERIFY(mapping.bones[1].setByHand);
        QVERIFY(mapping.bones[2].setByHand); // "not a humanoid bone", chosen by hand, stays that way
    }

    void namespaceChange()
    {
        // A profile made on Mixamo's 'mixamorig:' rig, applied to a re-download named 'mixamorig1:'.
        const Character character =
            characterWithJoints({"mixamorig1:Hips", "mixamorig1:Spine", "mixamorig1:LeftArm", "mixamorig1:Extra"});
        BoneMapping mapping = mappingWithTypes({std::nullopt, std::nullopt, std::nullopt, Type::Head});
        const MappingProfile profile = profileOf({{"mixamorig:Hips", Type::Hips, false},
                                                  {"mixamorig:Spine", Type::Spine, false},
                                                  {"mixamorig:LeftArm", Type::UpperArmLeft, true},
                                                  {"mixamorig:RightArm", Type::UpperArmRight, false}});
        const ProfileApplyReport report = applyMappingProfile(profile, character, mapping);
        QVERIFY(!report.sameRig);
        QCOMPARE(report.applied.size(), std::size_t(3));
        QCOMPARE(report.applied[2].kind, ProfileMatchKind::Namespace);
        QCOMPARE(report.applied[2].entry, 2);
        QCOMPARE(report.applied[2].joint, 2);
        QCOMPARE(report.unmatched, std::vector<std::string>{"mixamorig:RightArm"});
        QVERIFY(report.conflicts.empty());
        // The unmatched joint keeps the mapper's type.
        QCOMPARE(typesOf(mapping),
                 (std::vector<std::optional<Type>>{Type::Hips, Type::Spine, Type::UpperArmLeft, Type::Head}));
        QVERIFY(mapping.bones[2].setByHand);
        QCOMPARE(mapping.bones[3].confidence, 0.5f);
    }

    void stagesInOrder_data()
    {
        QTest::addColumn<std::vector<std::string>>("profileNames");
        QTest::addColumn<std::vector<std::string>>("jointNames");
        QTest::addColumn<int>("kind");
        using V = std::vector<std::string>;
        QTest::newRow("exact") << V{"Hips", "Spine"} << V{"Hips", "Spine"} << int(ProfileMatchKind::Exact);
        QTest::newRow("namespace") << V{"rig:Hips", "rig:Spine"} << V{"Hips", "Spine"}
                                   << int(ProfileMatchKind::Namespace);
        QTest::newRow("prefix on the profile side")
            << V{"Armature_Hips", "Armature_Spine"} << V{"Hips", "Spine"} << int(ProfileMatchKind::Prefix);
        QTest::newRow("prefix on both sides after a namespace")
            << V{"a:Bip01 Hips", "a:Bip01 Spine"} << V{"Bip001 Hips", "Bip001 Spine"} << int(ProfileMatchKind::Prefix);
        QTest::newRow("case-insensitive")
            << V{"HIPS", "SPINE"} << V{"hips", "spine"} << int(ProfileMatchKind::CaseInsensitive);
        QTest::newRow("case-insensitive after prefix")
            << V{"DEF-HIPS", "DEF-SPINE"} << V{"ORG-hips", "ORG-spine"} << int(ProfileMatchKind::CaseInsensitive);
    }
    void stagesInOrder()
    {
        QFETCH(std::vector<std::string>, profileNames);
        QFETCH(std::vector<std::string>, jointNames);
        QFETCH(int, kind);
        const Character character = characterWithJoints(jointNames);
        BoneMapping mapping = mappingWithTypes({std::nullopt, std::nullopt});
        const ProfileApplyReport report = applyMappingProfile(
            profileOf({{profileNames[0], Type::Hips, false}, {profileNames[1], Type::Spine, false}}), character,
            mapping);
        QCOMPARE(report.applied.size(), std::size_t(2));
        QCOMPARE(int(report.applied[0].kind), kind);
        QCOMPARE(report.applied[0].joint, 0);
        QCOMPARE(report.applied[1].joint, 1);
        QCOMPARE(typesOf(mapping), (std::vector<std::optional<Type>>{Type::Hips, Type::Spine}));
    }

    void exactBeatsLooserStages()
    {
        // 'Hips' must go to the joint named exactly 'Hips', not the namespaced one, and 'b:Hips' then finds
        // the remaining joint only through its namespace.
        const Character character = characterWithJoints({"a:Hips", "Hips"});
        BoneMapping mapping = mappingWithTypes({std::nullopt, std::nullopt});
        const ProfileApplyReport report = applyMappingProfile(
            profileOf({{"b:Hips", Type::Spine, false}, {"Hips", Type::Hips, false}}), character, mapping);
        QCOMPARE(report.applied.size(), std::size_t(2));
        QVERIFY(report.conflicts.empty());
        QCOMPARE(typesOf(mapping), (std::vector<std::optional<Type>>{Type::Spine, Type::Hips}));
    }

    void entryMatchingSeveralBonesIsAConflict()
    {
        const Character character = characterWithJoints({"left:Hand", "right:Hand", "Spine"});
        BoneMapping mapping = mappingWithTypes({Type::HandLeft, Type::HandRight, Type::Spine});
        const ProfileApplyReport report =
            applyMappingProfile(profileOf({{"Hand", Type::HandLeft, true}}), character, mapping);
        QVERIFY(report.applied.empty());
        QVERIFY(report.unmatched.empty()); // it did match, ambiguously: reported as a conflict instead
        QCOMPARE(report.conflicts.size(), std::size_t(1));
        QVERIFY2(report.conflicts[0].find("'Hand' matches several bones") != std::string::npos,
                 report.conflicts[0].c_str());
        QVERIFY(report.conflicts[0].find("'left:Hand', 'right:Hand'") != std::string::npos);
        QCOMPARE(typesOf(mapping), (std::vector<std::optional<Type>>{Type::HandLeft, Type::HandRight, Type::Spine}));
    }

    void boneClaimedTwiceIsAConflict()
    {
        const Character character = characterWithJoints({"Hips", "Spine"});
        BoneMapping mapping = mappingWithTypes({Type::Hips, Type::Spine});
        const ProfileApplyReport report = applyMappingProfile(
            profileOf({{"a:Spine", Type::Chest, false}, {"b:Spine", Type::Neck, false}, {"Hips", Type::Hips, true}}),
            character, mapping);
        QCOMPARE(report.applied.size(), std::size_t(1));
        QCOMPARE(report.conflicts.size(), std::size_t(1));
        QVERIFY2(report.conflicts[0].find("bone 'Spine' is claimed by several profile entries") != std::string::npos,
                 report.conflicts[0].c_str());
        QVERIFY(report.unmatched.empty());
        QCOMPARE(typesOf(mapping), (std::vector<std::optional<Type>>{Type::Hips, Type::Spine}));
        QVERIFY(mapping.bones[0].setByHand);
    }

    void typeTakenFromTheMapperIsAConflict()
    {
        // The mapper gave 'hips' to 'Root'; the profile gives it to 'Pelvis'. Types are unique, so 'Root'
        // loses it and the report says so.
        const Character character = characterWithJoints({"Root", "Pelvis", "Spine"});
        BoneMapping mapping = mappingWithTypes({Type::Hips, std::nullopt, Type::Spine});
        const ProfileApplyReport report =
            applyMappingProfile(profileOf({{"Pelvis", Type::Hips, true}}), character, mapping);
        QCOMPARE(report.applied.size(), std::size_t(1));
        QCOMPARE(report.clearedJoints, std::vector<int>{0});
        QCOMPARE(report.conflicts.size(), std::size_t(1));
        QVERIFY2(report.conflicts[0].find("type 'hips' is given by the profile to 'Pelvis'; cleared it from 'Root'") !=
                     std::string::npos,
                 report.conflicts[0].c_str());
        QCOMPARE(typesOf(mapping), (std::vector<std::optional<Type>>{std::nullopt, Type::Hips, Type::Spine}));
        QCOMPARE(mapping.bones[0].confidence, 0.0f);
    }

    void nothingMatches()
    {
        const Character character = characterWithJoints({"joint1", "joint2"});
        BoneMapping mapping = mappingWithTypes({Type::Hips, Type::Spine});
        const BoneMapping before = mapping;
        const ProfileApplyReport report = applyMappingProfile(
            profileOf({{"Hips", Type::Hips, false}, {"Spine", Type::Spine, false}}), character, mapping);
        QVERIFY(report.applied.empty());
        QCOMPARE(report.unmatched, (std::vector<std::string>{"Hips", "Spine"}));
        QCOMPARE(typesOf(mapping), typesOf(before));
        const std::vector<std::string> findings = report.findings();
        QCOMPARE(findings.size(), std::size_t(2));
        QCOMPARE(findings[0], std::string("profile: 0 entries applied, 2 matched no bone, 0 conflicts "
                                          "(profile made on a different rig)"));
        QCOMPARE(findings[1], std::string("profile entries that matched no bone: 'Hips', 'Spine'"));
    }

    void emptyProfileChangesNothing()
    {
        const Character character = characterWithJoints({"Hips"});
        BoneMapping mapping = mappingWithTypes({Type::Hips});
        const ProfileApplyReport report = applyMappingProfile(profileOf({}), character, mapping);
        QVERIFY(report.applied.empty() && report.unmatched.empty() && report.conflicts.empty());
        QCOMPARE(mapping.bones[0].type, std::optional(Type::Hips));
        QCOMPARE(mapping.bones[0].confidence, 0.5f);
    }

    void findingsListConflicts()
    {
        const Character character = characterWithJoints({"Root", "Pelvis"});
        BoneMapping mapping = mappingWithTypes({Type::Hips, std::nullopt});
        const ProfileApplyReport report =
            applyMappingProfile(profileOf({{"Pelvis", Type::Hips, false}}), character, mapping);
        const std::vector<std::string> findings = report.findings();
        QCOMPARE(findings.size(), std::size_t(2));
        QVERIFY(findings[1].rfind("profile conflict: type 'hips'", 0) == 0);
    }
};

QTEST_GUILESS_MAIN(TestProfileApply)
#include "test_profile_apply.moc"
