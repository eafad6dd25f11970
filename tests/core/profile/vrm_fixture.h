#pragma once
// Small VRM characters for the VRM rewrite tests (CLI and GUI): a skinned rig of 45 humanoid joints (the 21
// first-tier bones and the thumb, index, middle and ring fingers of both hands), a "hair" joint that is no
// humanoid bone, and, for VRM 1.0, a jaw on a node outside the skin. The VRM blocks hold one of everything
// the rewrite must keep: VRM 1.0 `VRMC_vrm` (meta with every licence field, humanoid, firstPerson, lookAt,
// expressions), `VRMC_springBone`, `VRMC_node_constraint` on a node, `VRMC_materials_mtoon` on the material;
// VRM 0.x `VRM` (meta, humanoid with muscle settings and per-bone limits, firstPerson, blendShapeMaster,
// secondaryAnimation, materialProperties). Both carry root extras. Include <tiny_gltf.h> before this header.

#include "core/mapping/human_bone.h"
#include "tests/core/profile/skinned_fixture.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtEndian>

#include <algorithm>

// moc reads included headers and cannot follow the raw JSON strings below.
#ifndef Q_MOC_RUN
namespace rigscope::test {

// The 45 humanoid bones of the fixture, parents before children.
inline std::vector<HumanBone> vrmFixtureBones()
{
    std::vector<HumanBone> bones;
    for (const HumanBoneInfo& row : humanBoneTable()) {
        const std::string_view name = nameIn(row.bone, HumanBoneNaming::Vrm1);
        const bool finger =
            name.find("Thumb") != std::string_view::npos || name.find("Index") != std::string_view::npos ||
            name.find("Middle") != std::string_view::npos || name.find("Ring") != std::string_view::npos;
        if (tierOf(row.bone) == 1 || finger)
            bones.push_back(row.bone);
    }
    return bones;
}

inline std::string vrmFixtureNodeName(HumanBone bone)
{
    return "bone_" + std::string(nameIn(bone, HumanBoneNaming::Vrm1));
}

struct VrmFixtureModel {
    QJsonObject json;        // the glTF JSON
    QByteArray bin;          // the BIN chunk
    std::vector<int> nodeOf; // node of each HumanBone (by toIndex), -1 when the fixture has none
    int hairNode = -1;
    int headNode = -1;
    int meshNode = -1;
    int jawNode = -1; // VRM 1.0 only: outside the skin

    QByteArray glb() const { return makeGlb(QJsonDocument(json).toJson(QJsonDocument::Compact), bin); }
};

// The JSON and BIN chunks of a GLB written by FixtureBuilder.
inline std::pair<QJsonObject, QByteArray> splitGlb(const QByteArray& glb)
{
    if (glb.size() < 20)
        return {};
    const auto word = [&](qsizetype at) { return qFromLittleEndian<quint32>(glb.constData() + at); };
    const qsizetype jsonLength = qsizetype(word(12));
    const QJsonObject json = QJsonDocument::fromJson(glb.mid(20, jsonLength)).object();
    const qsizetype binAt = 20 + jsonLength;
    const QByteArray bin = glb.size() >= binAt + 8 ? glb.mid(binAt + 8, qsizetype(word(binAt))) : QByteArray();
    return {json, bin};
}

inline QJsonObject parsedObject(const char* json)
{
    return QJsonDocument::fromJson(QByteArray(json)).object();
}

// The VRM fixture; `licence` is VRM 1.0's meta.modification (empty: absent) or VRM 0.x's meta.licenseName.
inline VrmFixtureModel buildVrmFixture(bool vrm1, const QString& licence)
{
    const std::vector<HumanBone> bones = vrmFixtureBones();
    std::vector<FixtureJoint> joints;
    std::vector<int> jointOf(std::size_t(kHumanBoneCount), -1);
    for (HumanBone bone : bones) {
        int parent = -1;
        for (std::optional<HumanBone> up = info(bone).parent; up && parent < 0; up = info(*up).parent)
            parent = jointOf[std::size_t(toIndex(*up))];
        const std::string_view name = nameIn(bone, HumanBoneNaming::Vrm1);
        const float side = name.find("left") == 0 ? 1.0f : name.find("right") == 0 ? -1.0f : 0.0f;
        jointOf[std::size_t(toIndex(bone))] = int(joints.size());
        joints.push_back({vrmFixtureNodeName(bone), parent, {0.05f * side, parent < 0 ? 1.0f : 0.05f, 0.0f}});
    }
    joints.push_back({"hair", jointOf[std::size_t(toIndex(HumanBone::Head))], {0.0f, 0.1f, -0.05f}});

    FixtureBuilder builder;
    const SkinnedFixture skinned = buildSkinnedFixture(builder, joints);
    VrmFixtureModel out;
    out.nodeOf.assign(std::size_t(kHumanBoneCount), -1);
    for (HumanBone bone : bones)
        out.nodeOf[std::size_t(toIndex(bone))] = skinned.jointNodes[std::size_t(jointOf[std::size_t(toIndex(bone))])];
    out.hairNode = skinned.jointNodes.back();
    out.headNode = out.nodeOf[std::size_t(toIndex(HumanBone::Head))];
    out.meshNode = skinned.meshNode;
    if (vrm1) {
        out.jawNode = builder.addNode("jaw", out.headNode, {0.0, -0.05, 0.05});
        out.nodeOf[std::size_t(toIndex(HumanBone::Jaw))] = out.jawNode;
    }
    std::tie(out.json, out.bin) = splitGlb(builder.toGlb());

    QJsonObject& root = out.json;
    root[QStringLiteral("extras")] = parsedObject(R"({"studio": "fixture works", "revision": 7})");
    QJsonArray meshes = root[QStringLiteral("meshes")].toArray();
    QJsonObject mesh = meshes[0].toObject();
    QJsonArray primitives = mesh[QStringLiteral("primitives")].toArray();
    QJsonObject primitive = primitives[0].toObject();
    primitive[QStringLiteral("material")] = 0;
    primitives[0] = primitive;
    mesh[QStringLiteral("primitives")] = primitives;
    meshes[0] = mesh;
    root[QStringLiteral("meshes")] = meshes;
    QJsonObject material =
        parsedObject(R"({"name": "body", "pbrMetallicRoughness": {"baseColorFactor": [1, 0.8, 0.7, 1]}})");
    QJsonArray used;
    QJsonObject extensions;
    if (vrm1) {
        material[QStringLiteral("extensions")] = parsedObject(
            R"({"VRMC_materials_mtoon": {"specVersion": "1.0", "shadeColorFactor": [0.5, 0.25, 0.25],
                "shadingToonyFactor": 0.75, "outlineWidthMode": "none"}})");
        QJsonObject vrm = parsedObject(R"({
            "specVersion": "1.0",
            "meta": {"name": "Fixture Girl", "version": "2.1", "authors": ["Ann Artist", "Bob Rigger"],
                     "copyrightInformation": "(c) fixture works", "contactInformation": "ann@example.org",
                     "references": ["https://example.org/original"], "thirdPartyLicenses": "none",
                     "licenseUrl": "https://vrm.dev/licenses/1.0/", "avatarPermission": "everyone",
                     "allowExcessivelyViolentUsage": false, "allowExcessivelySexualUsage": false,
                     "commercialUsage": "personalProfit", "allowPoliticalOrReligiousUsage": false,
                     "allowAntisocialOrHateUsage": false, "creditNotation": "required",
                     "allowRedistribution": true, "otherLicenseUrl": "https://example.org/terms"},
            "lookAt": {"offsetFromHeadBone": [0, 0.06, 0.02], "type": "bone",
                       "rangeMapHorizontalInner": {"inputMaxValue": 90, "outputScale": 10},
                       "rangeMapHorizontalOuter": {"inputMaxValue": 90, "outputScale": 10},
                       "rangeMapVerticalDown": {"inputMaxValue": 90, "outputScale": 10},
                       "rangeMapVerticalUp": {"inputMaxValue": 90, "outputScale": 10}},
            "expressions": {"preset": {"happy": {"isBinary": false, "overrideBlink": "block",
                                                 "materialColorBinds": [{"material": 0, "type": "color",
                                                                         "targetValue": [1, 0.5, 0.5, 1]}]}},
                            "custom": {"wink": {"isBinary": true}}}
        })");
        QJsonObject meta = vrm[QStringLiteral("meta")].toObject();
        if (!licence.isEmpty())
            meta[QStringLiteral("modification")] = licence;
        vrm[QStringLiteral("meta")] = meta;
        QJsonObject humanBones;
        for (HumanBone bone : bones)
            humanBones[QString::fromLatin1(nameIn(bone, HumanBoneNaming::Vrm1))] =
                QJsonObject{{QStringLiteral("node"), out.nodeOf[std::size_t(toIndex(bone))]}};
        humanBones[QStringLiteral("jaw")] = QJsonObject{{QStringLiteral("node"), out.jawNode}};
        vrm[QStringLiteral("humanoid")] = QJsonObject{{QStringLiteral("humanBones"), humanBones}};
        vrm[QStringLiteral("firstPerson")] = QJsonObject{
            {QStringLiteral("meshAnnotations"),
             QJsonArray{QJsonObject{{QStringLiteral("node"), out.meshNode}, {QStringLiteral("type"), "auto"}}}}};
        extensions[QStringLiteral("VRMC_vrm")] = vrm;
        QJsonObject spring = parsedObject(R"({"specVersion": "1.0",
            "colliders": [{"node": 0, "shape": {"sphere": {"offset": [0, 0.05, 0], "radius": 0.125}}}],
            "colliderGroups": [{"name": "head", "colliders": [0]}],
            "springs": [{"name": "hair", "colliderGroups": [0],
                         "joints": [{"node": 0, "hitRadius": 0.02, "stiffness": 1, "gravityPower": 0,
                                     "gravityDir": [0, -1, 0], "dragForce": 0.4}]}]})");
        QJsonArray colliders = spring[QStringLiteral("colliders")].toArray();
        QJsonObject collider = colliders[0].toObject();
        collider[QStringLiteral("node")] = out.headNode;
        colliders[0] = collider;
        spring[QStringLiteral("colliders")] = colliders;
        QJsonArray springs = spring[QStringLiteral("springs")].toArray();
        QJsonObject hair = springs[0].toObject();
        QJsonArray springJoints = hair[QStringLiteral("joints")].toArray();
        QJsonObject springJoint = springJoints[0].toObject();
        springJoint[QStringLiteral("node")] = out.hairNode;
        springJoints[0] = springJoint;
        hair[QStringLiteral("joints")] = springJoints;
        springs[0] = hair;
        spring[QStringLiteral("springs")] = springs;
        extensions[QStringLiteral("VRMC_springBone")] = spring;
        QJsonArray nodes = root[QStringLiteral("nodes")].toArray();
        QJsonObject hairNode = nodes[out.hairNode].toObject();
        hairNode[QStringLiteral("extensions")] = QJsonObject{
            {QStringLiteral("VRMC_node_constraint"),
             QJsonObject{{QStringLiteral("specVersion"), "1.0"},
                         {QStringLiteral("constraint"),
                          QJsonObject{{QStringLiteral("roll"), QJsonObject{{QStringLiteral("source"), out.headNode},
                                                                           {QStringLiteral("rollAxis"), "Y"},
                                                                           {QStringLiteral("weight"), 0.5}}}}}}}};
        nodes[out.hairNode] = hairNode;
        root[QStringLiteral("nodes")] = nodes;
        used = {"VRMC_vrm", "VRMC_springBone", "VRMC_node_constraint", "VRMC_materials_mtoon"};
    } else {
        QJsonObject vrm = parsedObject(R"({
            "exporterVersion": "UniVRM-0.99.1", "specVersion": "0.0",
            "meta": {"title": "Fixture Boy", "version": "1.3", "author": "Carla Modeller",
                     "contactInformation": "carla@example.org", "reference": "https://example.org/ref",
                     "allowedUserName": "Everyone", "violentUssageName": "Disallow", "sexualUssageName": "Disallow",
                     "commercialUssageName": "Allow", "otherPermissionUrl": "https://example.org/permissions",
                     "otherLicenseUrl": ""},
            "blendShapeMaster": {"blendShapeGroups": [{"name": "Joy", "presetName": "joy", "isBinary": false,
                                 "binds": [{"mesh": 0, "index": 0, "weight": 100}], "materialValues": []}]},
            "secondaryAnimation": {"boneGroups": [{"comment": "hair", "stiffiness": 1, "gravityPower": 0,
                                                   "gravityDir": {"x": 0, "y": -1, "z": 0}, "dragForce": 0.4,
                                                   "center": -1, "hitRadius": 0.02, "bones": [0],
                                                   "colliderGroups": [0]}],
                                   "colliderGroups": [{"node": 0, "colliders": [{"offset": {"x": 0, "y": 0.05, "z": 0},
                                                                                 "radius": 0.125}]}]},
            "materialProperties": [{"name": "body", "shader": "VRM/MToon", "renderQueue": 2000,
                                    "floatProperties": {"_ShadeToony": 0.75}, "keywordMap": {}, "tagMap": {},
                                    "textureProperties": {}, "vectorProperties": {"_Color": [1, 0.8, 0.7, 1]}}]
        })");
        QJsonObject meta = vrm[QStringLiteral("meta")].toObject();
        meta[QStringLiteral("licenseName")] = licence;
        vrm[QStringLiteral("meta")] = meta;
        QJsonObject secondary = vrm[QStringLiteral("secondaryAnimation")].toObject();
        QJsonArray groups = secondary[QStringLiteral("boneGroups")].toArray();
        QJsonObject group = groups[0].toObject();
        group[QStringLiteral("bones")] = QJsonArray{out.hairNode};
        groups[0] = group;
        secondary[QStringLiteral("boneGroups")] = groups;
        QJsonArray colliderGroups = secondary[QStringLiteral("colliderGroups")].toArray();
        QJsonObject colliderGroup = colliderGroups[0].toObject();
        colliderGroup[QStringLiteral("node")] = out.headNode;
        colliderGroups[0] = colliderGroup;
        secondary[QStringLiteral("colliderGroups")] = colliderGroups;
        vrm[QStringLiteral("secondaryAnimation")] = secondary;
        QJsonArray humanBones;
        for (HumanBone bone : bones) {
            QJsonObject entry{{QStringLiteral("bone"), QString::fromLatin1(nameIn(bone, HumanBoneNaming::Vrm0))},
                              {QStringLiteral("node"), out.nodeOf[std::size_t(toIndex(bone))]},
                              {QStringLiteral("useDefaultValues"), true}};
            if (bone == HumanBone::UpperArmLeft || bone == HumanBone::ThighRight) {
                // Limits written by an exporter: kept as they are for a bone the mapping leaves alone.
                entry[QStringLiteral("useDefaultValues")] = false;
                entry[QStringLiteral("min")] = parsedObject(R"({"x": -0.5, "y": -0.25, "z": 0})");
                entry[QStringLiteral("max")] = parsedObject(R"({"x": 0.5, "y": 0.25, "z": 0})");
                entry[QStringLiteral("center")] = parsedObject(R"({"x": 0, "y": 0, "z": 0})");
                entry[QStringLiteral("axisLength")] = 0.125;
            }
            humanBones.append(entry);
        }
        vrm[QStringLiteral("humanoid")] = QJsonObject{{QStringLiteral("humanBones"), humanBones},
                                                      {QStringLiteral("armStretch"), 0.05},
                                                      {QStringLiteral("legStretch"), 0.05},
                                                      {QStringLiteral("upperArmTwist"), 0.5},
                                                      {QStringLiteral("hasTranslationDoF"), false}};
        vrm[QStringLiteral("firstPerson")] = QJsonObject{
            {QStringLiteral("firstPersonBone"), out.headNode},
            {QStringLiteral("firstPersonBoneOffset"), parsedObject(R"({"x": 0, "y": 0.06, "z": 0})")},
            {QStringLiteral("meshAnnotations"),
             QJsonArray{QJsonObject{{QStringLiteral("mesh"), 0}, {QStringLiteral("firstPersonFlag"), "Auto"}}}},
            {QStringLiteral("lookAtTypeName"), "Bone"}};
        extensions[QStringLiteral("VRM")] = vrm;
        used = {"VRM"};
    }
    root[QStringLiteral("materials")] = QJsonArray{material};
    root[QStringLiteral("extensions")] = extensions;
    root[QStringLiteral("extensionsUsed")] = used;
    return out;
}

} // namespace rigscope::test
#endif // Q_MOC_RUN
