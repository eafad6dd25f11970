// Name normalisation (tokens, namespaces, full-width, Japanese words, sides) and the vocabulary's evidence,
// including the conventions whose words are traps.

#include "core/mapping/bone_vocabulary.h"
#include "core/mapping/name_normalizer.h"

#include <QtTest>

using namespace rigscope;

Q_DECLARE_METATYPE(rigscope::BodySide)

namespace {

QString joined(const NormalizedName& name)
{
    QStringList tokens;
    for (const std::string& t : name.tokens)
        tokens << QString::fromStdString(t);
    return tokens.join(QLatin1Char(' '));
}

int roleIndex(BoneRole role)
{
    return static_cast<int>(role);
}

// The role the name supports most (ties: the first in role order); -1 when nothing is known.
int strongestRole(const NameEvidence& e)
{
    if (!e.known)
        return -1;
    return int(std::max_element(e.role.begin(), e.role.end()) - e.role.begin());
}

} // namespace

class TestMappingNames : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void normalize_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QString>("tokens");
        QTest::addColumn<BodySide>("side");
        QTest::newRow("mixamo namespace") << "mixamorig:LeftUpLeg"
                                          << "up leg" << BodySide::Left;
        QTest::newRow("mixamorig1 namespace") << "mixamorig1:RightHand"
                                              << "hand" << BodySide::Right;
        QTest::newRow("maya path") << "grp|rig|Hips"
                                   << "hips" << BodySide::Center;
        QTest::newRow("camel acronym") << "LHipJoint"
                                       << "hip joint" << BodySide::Left;
        QTest::newRow("daz glued l") << "lThighBend"
                                     << "thigh bend" << BodySide::Left;
        QTest::newRow("glued lowercase") << "rthigh"
                                         << "thigh" << BodySide::Right;
        QTest::newRow("biped spaces") << "Bip01 L Thigh"
                                      << "bip 01 thigh" << BodySide::Left;
        QTest::newRow("suffix _l") << "upperarm_twist_01_l"
                                   << "upperarm twist 01" << BodySide::Left;
        QTest::newRow("blender .R") << "DEF-forearm.R.001"
                                    << "def forearm 001" << BodySide::Right;
        QTest::newRow("prefix L_") << "L_Shoulder"
                                   << "shoulder" << BodySide::Left;
        QTest::newRow("vroid") << "J_Bip_R_UpperArm"
                               << "j bip upper arm" << BodySide::Right;
        QTest::newRow("digits split") << "Spine01"
                                      << "spine 01" << BodySide::Center;
        QTest::newRow("full-width") << QString::fromUtf8("\xEF\xBC\xAC\xEF\xBD\x85\xEF\xBD\x87") << "leg"
                                    << BodySide::Center;
        QTest::newRow("mmd left arm") << QString::fromUtf8("左腕") << "arm" << BodySide::Left;
        QTest::newRow("mmd right ankle") << QString::fromUtf8("右足首") << "ankle" << BodySide::Right;
        QTest::newRow("mmd twist") << QString::fromUtf8("左手捩") << "hand twist" << BodySide::Left;
        QTest::newRow("mmd full-width IK") << QString::fromUtf8("左つま先ＩＫ") << "toe ik" << BodySide::Left;
        QTest::newRow("mmd upper body 2") << QString::fromUtf8("上半身2") << "upper body 2" << BodySide::Center;
        QTest::newRow("glued lowercase left") << "leftupleg"
                                              << "upleg" << BodySide::Left;
        QTest::newRow("all caps") << "RIGHTFOREARM"
                                  << "forearm" << BodySide::Right;
        QTest::newRow("kinect suffix") << "ShoulderLeft"
                                       << "shoulder" << BodySide::Left;
        QTest::newRow("empty") << ""
                               << "" << BodySide::Center;
        QTest::newRow("symbols only") << "__--..::"
                                      << "" << BodySide::Center;
        QTest::newRow("anonymous") << "Bone.012"
                                   << "bone 012" << BodySide::Center;
    }
    void normalize()
    {
        QFETCH(QString, name);
        QFETCH(QString, tokens);
        QFETCH(BodySide, side);
        const NormalizedName n = normalizeBoneName(name.toStdString());
        QCOMPARE(joined(n), tokens);
        QVERIFY((n.side) == (side));
        QCOMPARE(n.sideFromName, side != BodySide::Center);
        QVERIFY(!n.sideConflict);
    }

    void sideConflict()
    {
        const NormalizedName n = normalizeBoneName("Left_Hand_R");
        QVERIFY(n.sideConflict);
        QVERIFY(!n.sideFromName);
        QVERIFY((n.side) == (BodySide::Center));
    }

    void commonLeadingTokens()
    {
        std::vector<NormalizedName> names = {normalizeBoneName("CC_Base_Hip"), normalizeBoneName("CC_Base_L_Thigh"),
                                             normalizeBoneName("CC_Base_Spine01"), normalizeBoneName("")};
        stripCommonLeadingTokens(names);
        QCOMPARE(joined(names[0]), QStringLiteral("hip"));
        QCOMPARE(joined(names[1]), QStringLiteral("thigh"));
        QCOMPARE(joined(names[2]), QStringLiteral("spine 01"));
        QCOMPARE(joined(names[3]), QString());
        // A single name keeps its last token.
        std::vector<NormalizedName> one = {normalizeBoneName("Bip01 Pelvis")};
        stripCommonLeadingTokens(one);
        QCOMPARE(joined(one[0]), QStringLiteral("pelvis"));
    }

    void evidence_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<bool>("helper");
        QTest::addColumn<int>("strongest"); // role index, -1: nothing known
        const int none = -1;
        QTest::newRow("mixamo upper arm") << "mixamorig:LeftArm" << false << roleIndex(BoneRole::UpperArm);
        QTest::newRow("mixamo shin trap") << "mixamorig:LeftLeg" << false << roleIndex(BoneRole::Shin);
        QTest::newRow("mixamo thigh") << "mixamorig:LeftUpLeg" << false << roleIndex(BoneRole::Thigh);
        QTest::newRow("forearm compound") << "LeftForeArm" << false << roleIndex(BoneRole::Forearm);
        QTest::newRow("ue pelvis is hips") << "pelvis" << false << roleIndex(BoneRole::Hips);
        QTest::newRow("ue ball is toe") << "ball_l" << false << roleIndex(BoneRole::Toe);
        QTest::newRow("daz shldr is upper arm") << "lShldrBend" << false << roleIndex(BoneRole::UpperArm);
        QTest::newRow("collar is shoulder") << "L_Collar" << false << roleIndex(BoneRole::Shoulder);
        QTest::newRow("ankle is foot") << "L_Ankle" << false << roleIndex(BoneRole::Foot);
        QTest::newRow("wrist is hand") << "L_Wrist" << false << roleIndex(BoneRole::Hand);
        QTest::newRow("knee is shin") << "L_Knee" << false << roleIndex(BoneRole::Shin);
        QTest::newRow("mmd elbow") << QString::fromUtf8("左ひじ") << false << roleIndex(BoneRole::Forearm);
        QTest::newRow("cc neck twist is the neck") << "CC_Base_NeckTwist01" << false << roleIndex(BoneRole::Neck);
        QTest::newRow("twist") << "upperarm_twist_01_l" << true << roleIndex(BoneRole::UpperArm);
        QTest::newRow("roll") << "LeftArmRoll" << true << roleIndex(BoneRole::UpperArm);
        QTest::newRow("finger") << "mixamorig:LeftHandIndex1" << true << roleIndex(BoneRole::Hand);
        QTest::newRow("ik") << "ik_foot_l" << true << roleIndex(BoneRole::Foot);
        QTest::newRow("pole") << "PoleTarget.L" << true << none;
        QTest::newRow("nub") << "Bip01 L Toe0Nub" << true << roleIndex(BoneRole::Toe);
        QTest::newRow("end") << "mixamorig:HeadTop_End" << true << roleIndex(BoneRole::Head);
        QTest::newRow("eye") << "LeftEye" << true << none;
        QTest::newRow("spring") << "J_Sec_Hair1_01" << true << none;
        QTest::newRow("prop") << "weapon_r" << true << none;
        QTest::newRow("mmd ik") << QString::fromUtf8("左足ＩＫ") << true << roleIndex(BoneRole::Shin);
        QTest::newRow("glued twist") << "upperarmtwist_l" << true << none;
        QTest::newRow("glued finger") << "lefthandindex1" << true << none;
        QTest::newRow("glued spring") << "Ponytail_02" << true << none;
        QTest::newRow("forearm is not an ear") << "forearm_r" << false << roleIndex(BoneRole::Forearm);
        QTest::newRow("cat arm palm is the hand") << "BaseHumanLArmPalm" << false << roleIndex(BoneRole::Hand);
        QTest::newRow("cat leg digit is a toe") << "BaseHumanLLegDigit11" << false << roleIndex(BoneRole::Toe);
        QTest::newRow("cat arm digit is a finger") << "BaseHumanLArmDigit11" << true << roleIndex(BoneRole::UpperArm);
        QTest::newRow("palm without its limb") << "DEF-palm.01.L" << true << none;
        QTest::newRow("hand palm") << "LeftHandPalm" << true << roleIndex(BoneRole::Hand);
        QTest::newRow("anonymous") << "Bone.001" << false << none;
        QTest::newRow("joint12") << "joint12" << false << none;
    }
    void evidence()
    {
        QFETCH(QString, name);
        QFETCH(bool, helper);
        QFETCH(int, strongest);
        const NameEvidence e = nameEvidence(normalizeBoneName(name.toStdString()));
        QCOMPARE(e.helper, helper);
        QCOMPARE(strongestRole(e), strongest);
        for (float v : e.role)
            QVERIFY(v >= -1.0f && v <= 1.0f);
        if (!e.known) {
            for (float v : e.role)
                QCOMPARE(v, 0.0f);
        }
    }

    void traps()
    {
        // Words that mean two things give evidence for both; the smart mapper lets structure decide.
        const NameEvidence hip = nameEvidence(normalizeBoneName("L_Hip"));
        QVERIFY(hip.role[std::size_t(roleIndex(BoneRole::Thigh))] > 0.0f);
        QVERIFY(hip.role[std::size_t(roleIndex(BoneRole::Hips))] > 0.0f);
        const NameEvidence shoulder = nameEvidence(normalizeBoneName("L_Shoulder"));
        QVERIFY(shoulder.role[std::size_t(roleIndex(BoneRole::UpperArm))] > 0.0f);
        const NameEvidence foot = nameEvidence(normalizeBoneName("L_Foot"));
        QVERIFY(foot.role[std::size_t(roleIndex(BoneRole::Toe))] > 0.0f);
        const NameEvidence leg = nameEvidence(normalizeBoneName("LeftLeg"));
        QVERIFY(leg.role[std::size_t(roleIndex(BoneRole::Thigh))] > 0.0f);
    }

    void roleTypeRoundTrip()
    {
        for (HumanoidBoneType type : allHumanoidBoneTypes())
            QVERIFY((typeOf(roleOf(type), sideOf(type))) == (type));
    }
};

QTEST_GUILESS_MAIN(TestMappingNames)
#include "test_mapping_names.moc"
