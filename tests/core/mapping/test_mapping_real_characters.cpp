// The smart and seed-compatible mappers on the real third-party characters (skipped when
// ../shared/assets is absent). What "correct" means for each:
//  - Soldier and Xbot (Mixamo): all 21 types, on the Mixamo bones (Spine = spine, Spine2 = chest: the bone
//    the shoulders and the neck hang from; LeftShoulder = the clavicle; LeftLeg = the shin).
//  - RobotExpressive (Blender .L/.R): its legs hang from `Body`, not from the bone named `Hips` (a sibling
//    of the legs that carries the torso), and its feet are IK-style children of the root, not of the shins;
//    its fingers hang straight from the forearms. The taxonomy is a tree, so: hips = Body (the bone above
//    both the legs and the spine), spine = Abdomen, chest = Torso, neck, head, shoulders, upper arms,
//    forearms (LowerArm), thighs (UpperLeg), shins (LowerLeg) - the 17 types the rig has; no hands, feet or
//    toes, and a finding explains why Foot.L/Foot.R were left out.
//  - Fox (quadruped): not upright, so only the centre chain (b_Hip, b_Spine01, b_Spine02, b_Neck, b_Head);
//    its front legs are named like arms but are legs, and no arm or leg type is assigned at all.

#include "core/io/character_import.h"
#include "core/mapping/bone_mapping.h"

#include "tests/support/test_support.h"

#include <QtTest>

#include <map>

using namespace rigscope;

namespace {

std::map<std::string, std::string> mappedNames(const Character& c, const BoneMapping& mapping)
{
    std::map<std::string, std::string> out; // type -> bone name
    const Skin& skin = c.skins[std::size_t(mapping.skin)];
    for (std::size_t j = 0; j < mapping.bones.size(); ++j) {
        if (mapping.bones[j].type)
            out[std::string(toString(*mapping.bones[j].type))] = c.nodes[std::size_t(skin.joints[j])].name;
    }
    return out;
}

QString dump(const std::map<std::string, std::string>& m)
{
    QStringList parts;
    for (const auto& [type, name] : m)
        parts << QString::fromStdString(type + "=" + name);
    return parts.join(QStringLiteral(", "));
}

void checkMixamo(const QString& path)
{
    const Result<Character> c = loadCharacter(path.toStdString());
    QVERIFY2(c.ok(), c.ok() ? "" : c.error().toString().c_str());
    const BoneMapping mapping = mapBones(c.value());
    const auto got = mappedNames(c.value(), mapping);
    const std::map<std::string, std::string> expected = {{"hips", "Hips"},
                                                         {"spine", "Spine"},
                                                         {"chest", "Spine2"},
                                                         {"neck", "Neck"},
                                                         {"head", "Head"},
                                                         {"shoulder-left", "LeftShoulder"},
                                                         {"shoulder-right", "RightShoulder"},
                                                         {"upper-arm-left", "LeftArm"},
                                                         {"upper-arm-right", "RightArm"},
                                                         {"forearm-left", "LeftForeArm"},
                                                         {"forearm-right", "RightForeArm"},
                                                         {"hand-left", "LeftHand"},
                                                         {"hand-right", "RightHand"},
                                                         {"thigh-left", "LeftUpLeg"},
                                                         {"thigh-right", "RightUpLeg"},
                                                         {"shin-left", "LeftLeg"},
                                                         {"shin-right", "RightLeg"},
                                                         {"foot-left", "LeftFoot"},
                                                         {"foot-right", "RightFoot"},
                                                         {"toe-left", "LeftToeBase"},
                                                         {"toe-right", "RightToeBase"}};
    std::map<std::string, std::string> withNamespace;
    for (const auto& [type, name] : expected)
        withNamespace[type] = "mixamorig:" + name;
    QCOMPARE(dump(got), dump(withNamespace));
    QVERIFY(mapping.missingTypes().empty());
    for (const BoneAssignment& bone : mapping.bones)
        if (bone.type)
            QVERIFY(bone.confidence >= 0.9f);
}

} // namespace

class TestMappingRealCharacters : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void soldier()
    {
        RIGSCOPE_REQUIRE_ASSET(path, "Soldier.glb");
        checkMixamo(path);
    }

    void xbot()
    {
        RIGSCOPE_REQUIRE_ASSET(path, "Xbot.glb");
        checkMixamo(path);
    }

    void robotExpressive()
    {
        RIGSCOPE_REQUIRE_ASSET(path, "RobotExpressive.glb");
        const Result<Character> c = loadCharacter(path.toStdString());
        QVERIFY2(c.ok(), c.ok() ? "" : c.error().toString().c_str());
        const BoneMapping mapping = mapBones(c.value());
        const std::map<std::string, std::string> expected = {{"hips", "Body"},
                                                             {"spine", "Abdomen"},
                                                             {"chest", "Torso"},
                                                             {"neck", "Neck"},
                                                             {"head", "Head"},
                                                             {"shoulder-left", "Shoulder.L"},
                                                             {"shoulder-right", "Shoulder.R"},
                                                             {"upper-arm-left", "UpperArm.L"},
                                                             {"upper-arm-right", "UpperArm.R"},
                                                             {"forearm-left", "LowerArm.L"},
                                                             {"forearm-right", "LowerArm.R"},
                                                             {"thigh-left", "UpperLeg.L"},
                                                             {"thigh-right", "UpperLeg.R"},
                                                             {"shin-left", "LowerLeg.L"},
                                                             {"shin-right", "LowerLeg.R"}};
        for (const std::string& finding : mapping.findings)
            qInfo("finding: %s", finding.c_str());
        QCOMPARE(dump(mappedNames(c.value(), mapping)), dump(expected));
    }

    void fox()
    {
        RIGSCOPE_REQUIRE_ASSET(path, "Fox.glb");
        const Result<Character> c = loadCharacter(path.toStdString());
        QVERIFY2(c.ok(), c.ok() ? "" : c.error().toString().c_str());
        const BoneMapping mapping = mapBones(c.value());
        const std::map<std::string, std::string> expected = {
            {"hips", "b_Hip"}, {"spine", "b_Spine01"}, {"chest", "b_Spine02"}, {"neck", "b_Neck"}, {"head", "b_Head"}};
        QCOMPARE(dump(mappedNames(c.value(), mapping)), dump(expected));
        QVERIFY(std::any_of(mapping.findings.begin(), mapping.findings.end(),
                            [](const std::string& f) { return f.find("not upright") != std::string::npos; }));
    }

    void meepOnMixamo()
    {
        // The seed's mapper on Soldier: after stripping "mixamorig:" the names one edit away from a type
        // (Hips, Spine, Neck, Head) take it first, and the greedy fills all 21 types (49 names > 21).
        RIGSCOPE_REQUIRE_ASSET(path, "Soldier.glb");
        const Result<Character> c = loadCharacter(path.toStdString());
        QVERIFY(c.ok());
        const BoneMapping mapping = mapBones(c.value(), MappingAlgorithm::Meep);
        const auto got = mappedNames(c.value(), mapping);
        QCOMPARE(QString::fromStdString(got.at("hips")), QStringLiteral("mixamorig:Hips"));
        QCOMPARE(QString::fromStdString(got.at("spine")), QStringLiteral("mixamorig:Spine"));
        QCOMPARE(QString::fromStdString(got.at("neck")), QStringLiteral("mixamorig:Neck"));
        QCOMPARE(QString::fromStdString(got.at("head")), QStringLiteral("mixamorig:Head"));
        QCOMPARE(int(got.size()), kHumanoidBoneTypeCount);
    }
};

QTEST_GUILESS_MAIN(TestMappingRealCharacters)
#include "test_mapping_real_characters.moc"
