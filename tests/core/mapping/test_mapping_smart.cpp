// The smart mapper on the benchmark rigs (rigs/*.rig, the same files rigscope-mapping-benchmark reads), named
// and anonymised, as data rows; tree consistency and confidences of every result; the conventions' traps;
// rigs without clavicles, spines of 1..5 segments, side conflicts, quadrupeds and degenerate skeletons.

#include "benchmark_rig.h"

#include "core/mapping/bone_mapping.h"
#include "core/mapping/skeleton_analysis.h"
#include "core/mapping/smart_mapper.h"

#include <QtTest>

using namespace rigscope;
using namespace rigscope::bench;

namespace {

BenchmarkRig loadRig(const QString& key)
{
    return loadCommittedRig(key.toStdString());
}

bool isAncestorNode(const Character& c, int ancestor, int node)
{
    for (int up = c.nodes[std::size_t(node)].parent; up >= 0; up = c.nodes[std::size_t(up)].parent)
        if (up == ancestor)
            return true;
    return false;
}

// Every mapped bone (either tier) lies below the bone of its nearest mapped ancestor in the humanoid tree;
// confidences are in (0, 1] for mapped bones and 0 otherwise; no bone of the 55 is used twice.
QString treeViolation(const Character& c, const BoneMapping& mapping)
{
    const Skin& skin = c.skins[std::size_t(mapping.skin)];
    std::vector<int> used(kHumanBoneCount, 0);
    for (std::size_t j = 0; j < mapping.bones.size(); ++j) {
        const BoneAssignment& bone = mapping.bones[j];
        const std::optional<HumanBone> human = bone.human();
        if (bone.type && bone.secondTier)
            return QStringLiteral("bone %1 has both tiers").arg(j);
        if (!human) {
            if (bone.confidence != 0.0f)
                return QStringLiteral("unassigned bone %1 has confidence").arg(j);
            continue;
        }
        if (!(bone.confidence > 0.0f && bone.confidence <= 1.0f))
            return QStringLiteral("confidence %1 out of range").arg(bone.confidence);
        if (++used[std::size_t(toIndex(*human))] > 1)
            return QStringLiteral("type used twice");
        for (auto up = info(*human).parent; up; up = info(*up).parent) {
            const int above = mapping.jointOf(*up);
            if (above < 0)
                continue;
            if (!isAncestorNode(c, skin.joints[std::size_t(above)], skin.joints[j]))
                return QStringLiteral("%1 is not below %2")
                    .arg(QString::fromUtf8(toString(*human).data()), QString::fromUtf8(toString(*up).data()));
            break;
        }
    }
    return {};
}

} // namespace

class TestMappingSmart : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void benchmarkRigs_data()
    {
        QTest::addColumn<QString>("path");
        QTest::addColumn<int>("variant"); // 0 named, 1 and 2 anonymised with that seed
        const std::vector<std::string> paths = rigPaths();
        QVERIFY2(paths.size() >= 12, "the benchmark needs at least 12 conventions");
        for (const std::string& path : paths) {
            const QString key = QFileInfo(QString::fromStdString(path)).completeBaseName();
            for (int variant : {0, 1, 2})
                QTest::newRow(qPrintable(key + (variant ? QStringLiteral("/anon%1").arg(variant) : QString())))
                    << QString::fromStdString(path) << variant;
        }
    }
    void benchmarkRigs()
    {
        QFETCH(QString, path);
        QFETCH(int, variant);
        Result<BenchmarkRig> loaded = loadBenchmarkRig(path.toStdString());
        QVERIFY2(loaded.ok(), loaded.ok() ? "" : loaded.error().toString().c_str());
        const BenchmarkRig rig = variant ? anonymised(loaded.value(), unsigned(variant)) : loaded.value();
        const BoneMapping mapping = mapBones(rig.character);
        QVERIFY((mapping.algorithm) == (MappingAlgorithm::Smart));
        QCOMPARE(mapping.bones.size(), rig.truth.size());
        const QString violation = treeViolation(rig.character, mapping);
        QVERIFY2(violation.isEmpty(), qPrintable(violation));
        const std::vector<std::string> errors = mappingErrors(mapping, rig);
        QString text;
        for (const std::string& e : errors)
            text += QString::fromStdString(e) + QLatin1String("; ");
        QVERIFY2(errors.empty(), qPrintable(text));
        // Missing types are reported.
        if (!mapping.missingTypes().empty()) {
            QVERIFY(std::any_of(mapping.findings.begin(), mapping.findings.end(),
                                [](const std::string& f) { return f.starts_with("missing types:"); }));
        }
    }

    void traps_data()
    {
        QTest::addColumn<QString>("rig");
        QTest::addColumn<QString>("bone");
        QTest::addColumn<QString>("type"); // empty: unmapped
        QTest::newRow("SMPL Hip is the thigh") << "smpl"
                                               << "L_Hip"
                                               << "thigh-left";
        QTest::newRow("SMPL Shoulder is the upper arm") << "smpl"
                                                        << "R_Shoulder"
                                                        << "upper-arm-right";
        QTest::newRow("SMPL Foot is the toe") << "smpl"
                                              << "L_Foot"
                                              << "toe-left";
        QTest::newRow("SMPL Ankle is the foot") << "smpl"
                                                << "L_Ankle"
                                                << "foot-left";
        QTest::newRow("SMPL Hand is past the wrist") << "smpl"
                                                     << "L_Hand"
                                                     << "";
        QTest::newRow("Mixamo Leg is the shin") << "mixamo"
                                                << "mixamorig:LeftLeg"
                                                << "shin-left";
        QTest::newRow("Mixamo Shoulder is the clavicle") << "mixamo"
                                                         << "mixamorig:LeftShoulder"
                                                         << "shoulder-left";
        QTest::newRow("UE pelvis is the hips") << "ue4_mannequin"
                                               << "pelvis"
                                               << "hips";
        QTest::newRow("UE ball is the toe") << "ue4_mannequin"
                                            << "ball_r"
                                            << "toe-right";
        QTest::newRow("UE twist leaf") << "ue5_manny"
                                       << "upperarm_twist_02_l"
                                       << "";
        QTest::newRow("weighted head_leaf is not the head") << "ue_leaf_tips"
                                                            << "head_leaf"
                                                            << "";
        QTest::newRow("head below head_leaf's place") << "ue_leaf_tips"
                                                      << "head"
                                                      << "head";
        QTest::newRow("Daz pelvis helper") << "daz_genesis8"
                                           << "pelvis"
                                           << "";
        QTest::newRow("Daz hip") << "daz_genesis8"
                                 << "hip"
                                 << "hips";
        QTest::newRow("Daz ShldrBend") << "daz_genesis8"
                                       << "lShldrBend"
                                       << "upper-arm-left";
        QTest::newRow("Daz in-chain twist") << "daz_genesis8"
                                            << "lShldrTwist"
                                            << "";
        QTest::newRow("CC Pelvis under Hip") << "cc4"
                                             << "CC_Base_Pelvis"
                                             << "";
        QTest::newRow("CC NeckTwist01 is the neck") << "cc4"
                                                    << "CC_Base_NeckTwist01"
                                                    << "neck";
        QTest::newRow("Rigify sided pelvis") << "rigify"
                                             << "DEF-pelvis.L"
                                             << "";
        QTest::newRow("Rigify spine.006 is the head") << "rigify"
                                                      << "DEF-spine.006"
                                                      << "head";
        QTest::newRow("Biped pelvis above Spine") << "max_biped"
                                                  << "Bip01 Pelvis"
                                                  << "hips";
        QTest::newRow("Biped neck carries clavicles") << "max_biped"
                                                      << "Bip01 Neck"
                                                      << "neck";
        QTest::newRow("Biped prop") << "max_biped"
                                    << "Bip01 Prop1"
                                    << "";
        QTest::newRow("CMU hip joint helper") << "cmu_bvh"
                                              << "LHipJoint"
                                              << "";
        QTest::newRow("MakeHuman shoulder01 helper") << "makehuman"
                                                     << "shoulder01.L"
                                                     << "";
        QTest::newRow("MakeHuman wrist is the hand") << "makehuman"
                                                     << "wrist.R"
                                                     << "hand-right";
        QTest::newRow("MMD leg is the thigh") << "mmd" << QString::fromUtf8("左足") << "thigh-left";
        QTest::newRow("MMD knee is the shin") << "mmd" << QString::fromUtf8("右ひざ") << "shin-right";
        QTest::newRow("MMD waist cancel") << "mmd" << QString::fromUtf8("腰キャンセル左") << "";
        QTest::newRow("MMD IK") << "mmd" << QString::fromUtf8("左足ＩＫ") << "";
        QTest::newRow("VRoid spring") << "vroid"
                                      << "J_Sec_Skirt0_01"
                                      << "";
        QTest::newRow("VRoid bust") << "vroid"
                                    << "J_Sec_L_Bust1"
                                    << "";
        QTest::newRow("weighted sword") << "simple_no_clavicle"
                                        << "Sword"
                                        << "";
        QTest::newRow("CAT palm is the hand") << "max_cat"
                                              << "BaseHumanLArmPalm"
                                              << "hand-left";
        QTest::newRow("CAT leg digit is the toe") << "max_cat"
                                                  << "BaseHumanRLegDigit11"
                                                  << "toe-right";
        QTest::newRow("SL offset helper is not the spine") << "second_life_bento"
                                                           << "mSpine1"
                                                           << "";
        QTest::newRow("SL mTorso is the spine") << "second_life_bento"
                                                << "mTorso"
                                                << "spine";
        QTest::newRow("SL mFoot is the toe") << "second_life_bento"
                                             << "mFootLeft"
                                             << "toe-left";
        QTest::newRow("SL hind limb") << "second_life_bento"
                                      << "mHindLimb1Left"
                                      << "";
        QTest::newRow("OpenXR subtalar is not the toe") << "openxr_meta_body"
                                                        << "LeftFootSubtalar"
                                                        << "";
        QTest::newRow("OpenXR foot ball is the toe") << "openxr_meta_body"
                                                     << "RightFootBall"
                                                     << "toe-right";
        QTest::newRow("pole") << "simple_no_clavicle"
                              << "Pole_Knee.L"
                              << "";
    }
    void traps()
    {
        QFETCH(QString, rig);
        QFETCH(QString, bone);
        QFETCH(QString, type);
        const BenchmarkRig r = loadRig(rig);
        const int joint = jointNamed(r, bone.toStdString());
        QVERIFY(joint >= 0);
        for (const BenchmarkRig& variant : {r, anonymised(r, 3)}) {
            const BoneMapping mapping = mapBones(variant.character);
            const int j = variant.anonymous ? jointNamed(variant, bone.toStdString()) : joint;
            const auto& got = mapping.bones[std::size_t(j)].type;
            QCOMPARE(got ? QString::fromUtf8(toString(*got).data(), qsizetype(toString(*got).size())) : QString(),
                     type);
        }
    }

    void noClaviclesNoShoulders()
    {
        const BenchmarkRig rig = loadRig(QStringLiteral("simple_no_clavicle"));
        for (const BenchmarkRig& variant : {rig, anonymised(rig, 1)}) {
            const BoneMapping mapping = mapBones(variant.character);
            QCOMPARE(mapping.jointOf(HumanoidBoneType::ShoulderLeft), -1);
            QCOMPARE(mapping.jointOf(HumanoidBoneType::ShoulderRight), -1);
            // One spine bone carrying the arms and the neck: spine, and no chest.
            QVERIFY(mapping.jointOf(HumanoidBoneType::Spine) >= 0);
            QCOMPARE(mapping.jointOf(HumanoidBoneType::Chest), -1);
            const auto missing = mapping.missingTypes();
            QCOMPARE(missing.size(), std::size_t(5)); // chest, both shoulders, both toes
            bool reported = false;
            for (const std::string& f : mapping.findings)
                reported =
                    reported || (f.starts_with("missing types:") && f.find("shoulder-left") != std::string::npos);
            QVERIFY(reported);
        }
    }

    void spineSegments_data()
    {
        QTest::addColumn<QString>("rig");
        QTest::addColumn<QString>("spine");
        QTest::addColumn<QString>("chest");
        QTest::newRow("1 segment") << "simple_no_clavicle"
                                   << "Spine"
                                   << "";
        QTest::newRow("2 segments") << "unity_starter"
                                    << "Spine"
                                    << "Chest";
        QTest::newRow("3 segments") << "mixamo"
                                    << "mixamorig:Spine"
                                    << "mixamorig:Spine2";
        QTest::newRow("4 segments") << "maya_humanik"
                                    << "Character1_Spine"
                                    << "Character1_Spine3";
        QTest::newRow("5 segments") << "ue5_manny"
                                    << "spine_01"
                                    << "spine_05";
    }
    void spineSegments()
    {
        QFETCH(QString, rig);
        QFETCH(QString, spine);
        QFETCH(QString, chest);
        const BenchmarkRig r = loadRig(rig);
        const BoneMapping mapping = mapBones(r.character);
        auto nameOf = [&](HumanoidBoneType t) {
            const int j = mapping.jointOf(t);
            return j < 0 ? QString() : QString::fromStdString(r.originalNames[std::size_t(j)]);
        };
        QCOMPARE(nameOf(HumanoidBoneType::Spine), spine);
        QCOMPARE(nameOf(HumanoidBoneType::Chest), chest);
    }

    void sideConflictIsReported()
    {
        // Mirror the Mixamo rig: the names still say Left where the rest pose now has the right side.
        BenchmarkRig rig = loadRig(QStringLiteral("mixamo"));
        for (Node& node : rig.character.nodes)
            node.rest.translation.x = -node.rest.translation.x;
        const BoneMapping mapping = mapBones(rig.character);
        QVERIFY(mappingErrors(mapping, rig).empty()); // the names are followed
        const bool reported = std::any_of(mapping.findings.begin(), mapping.findings.end(),
                                          [](const std::string& f) { return f.starts_with("side conflict"); });
        QVERIFY(reported);
        const int hand = mapping.jointOf(HumanoidBoneType::HandLeft);
        QVERIFY(mapping.bones[std::size_t(hand)].confidence < 0.9f);
    }

    void rotatedArmature()
    {
        // A non-joint armature node rotating the whole rig (Blender's axis conversion) changes nothing.
        BenchmarkRig rig = loadRig(QStringLiteral("rigify"));
        rig.character.nodes[0].rest.rotation = glm::angleAxis(glm::radians(-90.0f), glm::vec3(1, 0, 0));
        rig.character.nodes[0].rest.scale = glm::vec3(0.01f);
        QVERIFY(mappingErrors(mapBones(rig.character), rig).empty());
    }

    void quadrupedGetsCentreOnly()
    {
        const BenchmarkRig rig = loadRig(QStringLiteral("quadruped"));
        for (const BenchmarkRig& variant : {rig, anonymised(rig, 1), anonymised(rig, 2)}) {
            const BoneMapping mapping = mapBones(variant.character);
            for (HumanoidBoneType type : allHumanoidBoneTypes())
                if (sideOf(type) != BodySide::Center)
                    QCOMPARE(mapping.jointOf(type), -1);
            QVERIFY(mappingErrors(mapping, variant).empty());
            QVERIFY(std::any_of(mapping.findings.begin(), mapping.findings.end(),
                                [](const std::string& f) { return f.find("not upright") != std::string::npos; }));
        }
    }

    void namesOnlyFallback()
    {
        // A chain with no limbs: mapped from names, and only where the tree allows.
        SkeletonView view;
        view.names = {"Hips", "Spine", "Head", "LeftHand"};
        view.parent = {-1, 0, 1, 0};
        view.restWorld = {glm::vec3(0, 1, 0), glm::vec3(0, 1.2f, 0), glm::vec3(0, 1.6f, 0), glm::vec3(0.5f, 1.4f, 0)};
        view.weighted = {1, 1, 1, 1};
        const SmartMappingResult result = mapSkeletonSmart(view);
        QVERIFY((result.bones[0].type) == (std::optional(HumanoidBoneType::Hips)));
        QVERIFY((result.bones[1].type) == (std::optional(HumanoidBoneType::Spine)));
        QVERIFY((result.bones[2].type) == (std::optional(HumanoidBoneType::Head)));
        QVERIFY(!result.bones[3].type); // hand-left without forearm... is allowed by the tree, but the hand
                                        // must descend from the chest/spine chain it is not below
        QVERIFY(std::any_of(result.findings.begin(), result.findings.end(),
                            [](const std::string& f) { return f.find("names only") != std::string::npos; }));
    }

    void degenerateSkeletons()
    {
        SkeletonView empty;
        QVERIFY(mapSkeletonSmart(empty).bones.empty());

        SkeletonView one;
        one.names = {"Bone"};
        one.parent = {-1};
        one.restWorld = {glm::vec3(0)};
        one.weighted = {1};
        const SmartMappingResult single = mapSkeletonSmart(one);
        QCOMPARE(single.bones.size(), std::size_t(1));
        QVERIFY(!single.bones[0].type);

        // All joints at one point, no weights anywhere: nothing to measure, nothing invented.
        SkeletonView point;
        for (int i = 0; i < 12; ++i) {
            point.names.push_back("joint" + std::to_string(i));
            point.parent.push_back(i == 0 ? -1 : (i - 1) / 2);
            point.restWorld.emplace_back(0.0f);
            point.weighted.push_back(0);
        }
        point.hasWeights = true;
        const SmartMappingResult none = mapSkeletonSmart(point);
        for (const BoneAssignment& bone : none.bones)
            QVERIFY(!bone.type);
        QVERIFY(!none.findings.empty());
    }

    void skinWithoutMeshUsesAllJoints()
    {
        BenchmarkRig rig = loadRig(QStringLiteral("mixamo"));
        rig.character.meshes.clear();
        rig.character.nodes.back().mesh = -1;
        const SkeletonView view = buildSkeletonView(rig.character, 0);
        QVERIFY(!view.hasWeights);
        QVERIFY(std::all_of(view.weighted.begin(), view.weighted.end(), [](auto w) { return w == 1; }));
        QVERIFY(mappingErrors(mapBones(rig.character), rig).empty());
    }

    void skeletonViewFollowsJointAncestors()
    {
        // A non-joint node between two joints: the lower joint's parent is the upper joint, positions compose.
        Character c;
        c.nodes.resize(3);
        c.nodes[0].name = "a";
        c.nodes[0].rest.translation = glm::vec3(0, 1, 0);
        c.nodes[1].name = "helper";
        c.nodes[1].parent = 0;
        c.nodes[1].rest.translation = glm::vec3(0, 1, 0);
        c.nodes[2].name = "b";
        c.nodes[2].parent = 1;
        c.nodes[2].rest.translation = glm::vec3(1, 0, 0);
        c.nodes[0].children = {1};
        c.nodes[1].children = {2};
        Skin skin;
        skin.joints = {2, 0};
        c.skins.push_back(skin);
        const SkeletonView view = buildSkeletonView(c, 0);
        QCOMPARE(view.parent[0], 1);
        QCOMPARE(view.parent[1], -1);
        QVERIFY(view.restWorld[0] == glm::vec3(1, 2, 0));
        QCOMPARE(view.names[0], std::string("b"));
    }

    void rigFileErrors_data()
    {
        QTest::addColumn<QByteArray>("content");
        QTest::addColumn<QString>("message");
        QTest::newRow("no bones") << QByteArray("convention x\n") << "no bones";
        QTest::newRow("bad fields") << QByteArray("bone\ta\t-\n") << "expected 'bone";
        QTest::newRow("unknown parent") << QByteArray("bone\ta\tb\t0 0 0\t-\tw\n") << "unknown parent 'b'";
        QTest::newRow("bad coordinates") << QByteArray("bone\ta\t-\t0 x 0\t-\tw\n") << "bad coordinates";
        QTest::newRow("two coordinates") << QByteArray("bone\ta\t-\t0 0\t-\tw\n") << "three coordinates";
        QTest::newRow("unknown type") << QByteArray("bone\ta\t-\t0 0 0\tpelvis\tw\n") << "unknown type 'pelvis'";
        QTest::newRow("bad flag") << QByteArray("bone\ta\t-\t0 0 0\t-\tx\n") << "weight flag";
        QTest::newRow("repeated name") << QByteArray("bone\ta\t-\t0 0 0\t-\tw\nbone\ta\t-\t0 0 0\t-\tw\n")
                                       << "repeated";
    }
    void rigFileErrors()
    {
        QFETCH(QByteArray, content);
        QFETCH(QString, message);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("bad.rig"));
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(content);
        file.close();
        const Result<BenchmarkRig> rig = loadBenchmarkRig(path.toStdString());
        QVERIFY(!rig.ok());
        QVERIFY2(QString::fromStdString(rig.error().toString()).contains(message), rig.error().toString().c_str());
        QVERIFY(!loadBenchmarkRig(dir.filePath(QStringLiteral("missing.rig")).toStdString()).ok());
    }
};

QTEST_GUILESS_MAIN(TestMappingSmart)
#include "test_mapping_smart.moc"
