// The 55-bone table (core/mapping/human_bone.h) against the VRM 1.0 humanoid specification's bone list and
// required set, the seed taxonomy, and the Unity and Godot names.

#include "core/mapping/human_bone.h"

#include <QTest>

#include <set>
#include <string>

using namespace rigscope;

namespace {

// The VRMC_vrm-1.0 humanoid bone list, as the specification lists it (torso, head, legs, arms, fingers).
const char* const kVrm1Bones[] = {
    "hips",
    "spine",
    "chest",
    "upperChest",
    "neck",
    "head",
    "leftEye",
    "rightEye",
    "jaw",
    "leftUpperLeg",
    "leftLowerLeg",
    "leftFoot",
    "leftToes",
    "rightUpperLeg",
    "rightLowerLeg",
    "rightFoot",
    "rightToes",
    "leftShoulder",
    "leftUpperArm",
    "leftLowerArm",
    "leftHand",
    "rightShoulder",
    "rightUpperArm",
    "rightLowerArm",
    "rightHand",
    "leftThumbMetacarpal",
    "leftThumbProximal",
    "leftThumbDistal",
    "leftIndexProximal",
    "leftIndexIntermediate",
    "leftIndexDistal",
    "leftMiddleProximal",
    "leftMiddleIntermediate",
    "leftMiddleDistal",
    "leftRingProximal",
    "leftRingIntermediate",
    "leftRingDistal",
    "leftLittleProximal",
    "leftLittleIntermediate",
    "leftLittleDistal",
    "rightThumbMetacarpal",
    "rightThumbProximal",
    "rightThumbDistal",
    "rightIndexProximal",
    "rightIndexIntermediate",
    "rightIndexDistal",
    "rightMiddleProximal",
    "rightMiddleIntermediate",
    "rightMiddleDistal",
    "rightRingProximal",
    "rightRingIntermediate",
    "rightRingDistal",
    "rightLittleProximal",
    "rightLittleIntermediate",
    "rightLittleDistal",
};

// "Required" in the specification's table.
const std::set<std::string> kVrm1Required = {
    "hips",         "spine",         "head",          "leftUpperLeg",  "leftLowerLeg",
    "leftFoot",     "rightUpperLeg", "rightLowerLeg", "rightFoot",     "leftUpperArm",
    "leftLowerArm", "leftHand",      "rightUpperArm", "rightLowerArm", "rightHand",
};

QString q(std::string_view text)
{
    return QString::fromUtf8(text.data(), qsizetype(text.size()));
}

} // namespace

class TestMappingHumanBones : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void vrm1BoneListIsExact()
    {
        QCOMPARE(int(std::size(kVrm1Bones)), kHumanBoneCount);
        std::set<std::string> table;
        for (const HumanBoneInfo& row : humanBoneTable())
            table.insert(std::string(nameIn(row.bone, HumanBoneNaming::Vrm1)));
        QCOMPARE(table, std::set<std::string>(std::begin(kVrm1Bones), std::end(kVrm1Bones)));
    }

    void vrm1RequiredSetIsExact()
    {
        std::set<std::string> required;
        for (const HumanBoneInfo& row : humanBoneTable()) {
            if (row.vrmRequired)
                required.insert(std::string(nameIn(row.bone, HumanBoneNaming::Vrm1)));
        }
        QCOMPARE(required, kVrm1Required);
        // VRM 0.x also required chest and neck.
        int vrm0 = 0;
        for (const HumanBoneInfo& row : humanBoneTable())
            vrm0 += row.vrm0Required ? 1 : 0;
        QCOMPARE(vrm0, 17);
        QVERIFY(info(HumanBone::Chest).vrm0Required && info(HumanBone::Neck).vrm0Required);
    }

    void firstTierIsTheSeed()
    {
        for (HumanoidBoneType type : allHumanoidBoneTypes()) {
            const HumanBone bone = toHumanBone(type);
            QCOMPARE(tierOf(bone), 1);
            QCOMPARE(q(toString(bone)), q(toString(type)));
            QVERIFY(seedType(bone) == type);
            QCOMPARE(int(sideOf(bone)), int(sideOf(type)));
        }
        for (int i = kHumanoidBoneTypeCount; i < kHumanBoneCount; ++i) {
            QCOMPARE(tierOf(HumanBone(i)), 2);
            QVERIFY(!seedType(HumanBone(i)));
        }
    }

    void namesRoundTripAndAreUnique_data()
    {
        QTest::addColumn<int>("naming");
        QTest::newRow("rigscope") << int(HumanBoneNaming::RigScope);
        QTest::newRow("vrm1") << int(HumanBoneNaming::Vrm1);
        QTest::newRow("vrm0") << int(HumanBoneNaming::Vrm0);
        QTest::newRow("unity body bones") << int(HumanBoneNaming::UnityBodyBones);
        QTest::newRow("unity trait") << int(HumanBoneNaming::UnityTrait);
        QTest::newRow("godot") << int(HumanBoneNaming::Godot);
    }
    void namesRoundTripAndAreUnique()
    {
        QFETCH(int, naming);
        const auto n = HumanBoneNaming(naming);
        std::set<std::string_view> seen;
        for (const HumanBoneInfo& row : humanBoneTable()) {
            const std::string_view name = nameIn(row.bone, n);
            QVERIFY(!name.empty());
            QVERIFY2(seen.insert(name).second, std::string(name).c_str());
            QVERIFY(parseHumanBone(name, n) == row.bone);
        }
        QVERIFY(!parseHumanBone("Hips ", n));
        QVERIFY(!parseHumanBone("", n));
    }

    void namesOfOtherSchemes_data()
    {
        QTest::addColumn<int>("bone");
        QTest::addColumn<QString>("rigscope");
        QTest::addColumn<QString>("vrm0");
        QTest::addColumn<QString>("unityBodyBones");
        QTest::addColumn<QString>("unityTrait");
        QTest::addColumn<QString>("godot");
        QTest::newRow("hips") << int(HumanBone::Hips) << "hips"
                              << "hips"
                              << "Hips"
                              << "Hips"
                              << "Hips";
        QTest::newRow("toes") << int(HumanBone::ToeRight) << "toe-right"
                              << "rightToes"
                              << "RightToes"
                              << "RightToes"
                              << "RightToes";
        QTest::newRow("shin") << int(HumanBone::ShinLeft) << "shin-left"
                              << "leftLowerLeg"
                              << "LeftLowerLeg"
                              << "LeftLowerLeg"
                              << "LeftLowerLeg";
        QTest::newRow("upper chest") << int(HumanBone::UpperChest) << "upper-chest"
                                     << "upperChest"
                                     << "UpperChest"
                                     << "UpperChest"
                                     << "UpperChest";
        QTest::newRow("eye") << int(HumanBone::EyeLeft) << "eye-left"
                             << "leftEye"
                             << "LeftEye"
                             << "LeftEye"
                             << "LeftEye";
        // VRM 1.0 renamed the thumb: 0.x's (and Unity's) proximal is 1.0's metacarpal.
        QTest::newRow("thumb metacarpal") << int(HumanBone::ThumbMetacarpalLeft) << "thumb-metacarpal-left"
                                          << "leftThumbProximal"
                                          << "LeftThumbProximal"
                                          << "Left Thumb Proximal"
                                          << "LeftThumbMetacarpal";
        QTest::newRow("thumb proximal") << int(HumanBone::ThumbProximalRight) << "thumb-proximal-right"
                                        << "rightThumbIntermediate"
                                        << "RightThumbIntermediate"
                                        << "Right Thumb Intermediate"
                                        << "RightThumbProximal";
        QTest::newRow("index intermediate") << int(HumanBone::IndexIntermediateRight) << "index-intermediate-right"
                                            << "rightIndexIntermediate"
                                            << "RightIndexIntermediate"
                                            << "Right Index Intermediate"
                                            << "RightIndexIntermediate";
        QTest::newRow("little distal") << int(HumanBone::LittleDistalLeft) << "little-distal-left"
                                       << "leftLittleDistal"
                                       << "LeftLittleDistal"
                                       << "Left Little Distal"
                                       << "LeftLittleDistal";
    }
    void namesOfOtherSchemes()
    {
        QFETCH(int, bone);
        QFETCH(QString, rigscope);
        QFETCH(QString, vrm0);
        QFETCH(QString, unityBodyBones);
        QFETCH(QString, unityTrait);
        QFETCH(QString, godot);
        const auto b = HumanBone(bone);
        QCOMPARE(q(nameIn(b, HumanBoneNaming::RigScope)), rigscope);
        QCOMPARE(q(nameIn(b, HumanBoneNaming::Vrm0)), vrm0);
        QCOMPARE(q(nameIn(b, HumanBoneNaming::UnityBodyBones)), unityBodyBones);
        QCOMPARE(q(nameIn(b, HumanBoneNaming::UnityTrait)), unityTrait);
        QCOMPARE(q(nameIn(b, HumanBoneNaming::Godot)), godot);
    }

    void parentsFormTheVrmTree_data()
    {
        QTest::addColumn<int>("bone");
        QTest::addColumn<int>("parent"); // -1: root
        QTest::newRow("hips") << int(HumanBone::Hips) << -1;
        QTest::newRow("upper chest") << int(HumanBone::UpperChest) << int(HumanBone::Chest);
        QTest::newRow("neck") << int(HumanBone::Neck) << int(HumanBone::UpperChest);
        QTest::newRow("shoulder") << int(HumanBone::ShoulderRight) << int(HumanBone::UpperChest);
        QTest::newRow("jaw") << int(HumanBone::Jaw) << int(HumanBone::Head);
        QTest::newRow("eye") << int(HumanBone::EyeRight) << int(HumanBone::Head);
        QTest::newRow("toes") << int(HumanBone::ToeLeft) << int(HumanBone::FootLeft);
        QTest::newRow("thumb metacarpal") << int(HumanBone::ThumbMetacarpalRight) << int(HumanBone::HandRight);
        QTest::newRow("thumb distal") << int(HumanBone::ThumbDistalLeft) << int(HumanBone::ThumbProximalLeft);
        QTest::newRow("index proximal") << int(HumanBone::IndexProximalLeft) << int(HumanBone::HandLeft);
        QTest::newRow("little intermediate")
            << int(HumanBone::LittleIntermediateRight) << int(HumanBone::LittleProximalRight);
    }
    void parentsFormTheVrmTree()
    {
        QFETCH(int, bone);
        QFETCH(int, parent);
        const std::optional<HumanBone> got = info(HumanBone(bone)).parent;
        QCOMPARE(got ? toIndex(*got) : -1, parent);
    }

    void everyBoneReachesTheHips()
    {
        for (const HumanBoneInfo& row : humanBoneTable()) {
            int steps = 0;
            std::optional<HumanBone> at = row.bone;
            while (at && *at != HumanBone::Hips && steps < kHumanBoneCount) {
                at = info(*at).parent;
                ++steps;
            }
            QVERIFY2(at == HumanBone::Hips, std::string(toString(row.bone)).c_str());
            QCOMPARE(sideOf(mirrored(row.bone)) == BodySide::Center, sideOf(row.bone) == BodySide::Center);
            QCOMPARE(toIndex(mirrored(mirrored(row.bone))), toIndex(row.bone));
        }
        QCOMPARE(toIndex(mirrored(HumanBone::IndexDistalLeft)), toIndex(HumanBone::IndexDistalRight));
        QCOMPARE(toIndex(mirrored(HumanBone::Jaw)), toIndex(HumanBone::Jaw));
    }
};

QTEST_GUILESS_MAIN(TestMappingHumanBones)
#include "test_mapping_human_bones.moc"
