// The mapping written into a copy of a glTF as node extras, then read back through core/io: the bone types
// must come back, and everything else in the file must be as it was.

#include <tiny_gltf.h>

#include "core/io/character_import.h"
#include "core/io/gltf_document.h"
#include "core/profile/mapping_extras.h"
#include "tests/core/profile/rig_fixture.h"
#include "tests/core/profile/skinned_fixture.h"
#include "tests/support/test_support.h"

#include <QDir>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>

using namespace rigscope;
using namespace rigscope::test;
using Type = HumanoidBoneType;

namespace {

const std::vector<FixtureJoint> kJoints = {
    {"rig:Hips", -1, {0.0f, 1.0f, 0.0f}},
    {"rig:Spine", 0, {0.0f, 0.2f, 0.0f}},
    {"rig:Head", 1, {0.0f, 0.4f, 0.0f}},
    {"rig:Tail", 0, {0.0f, 0.0f, -0.3f}},
};

// The fixture, with extras a mapping export must keep: an object on a joint, a stale boneType on a joint
// that will have no type, a string on a non-joint node, and file-level extras.
GltfDocument fixtureDocument(const QString& folder, bool nonObjectJointExtras = false)
{
    FixtureBuilder builder;
    const SkinnedFixture fixture = buildSkinnedFixture(builder, kJoints);
    tinygltf::Model& model = builder.model();
    tinygltf::Value::Object hipsExtras;
    hipsExtras["author"] = tinygltf::Value(std::string("rigger"));
    hipsExtras["weight"] = tinygltf::Value(3);
    model.nodes[std::size_t(fixture.jointNodes[0])].extras = tinygltf::Value(hipsExtras);
    tinygltf::Value::Object tailExtras;
    tailExtras["boneType"] = tinygltf::Value(std::string("head"));
    model.nodes[std::size_t(fixture.jointNodes[3])].extras = tinygltf::Value(tailExtras);
    model.nodes[std::size_t(fixture.meshNode)].extras = tinygltf::Value(std::string("a string"));
    if (nonObjectJointExtras)
        model.nodes[std::size_t(fixture.jointNodes[1])].extras =
            tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(1)});
    tinygltf::Value::Object assetExtras;
    assetExtras["title"] = tinygltf::Value(std::string("fixture"));
    model.asset.extras = tinygltf::Value(assetExtras);
    const QString path = QDir(folder).filePath(QStringLiteral("rig.glb"));
    if (!builder.writeGlb(path))
        qFatal("cannot write the fixture");
    Result<GltfDocument> document = readGltfDocument(path.toStdString());
    if (!document)
        qFatal("fixture does not read: %s", document.error().toString().c_str());
    return std::move(*document);
}

BoneMapping fixtureMapping()
{
    BoneMapping mapping = mappingWithTypes({Type::Hips, Type::Spine, Type::Head, std::nullopt});
    mapping.skin = 0;
    return mapping;
}

} // namespace

class TestMappingExtras : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void writeThenReadBack_data()
    {
        QTest::addColumn<QString>("fileName");
        QTest::newRow("glb") << QStringLiteral("out.glb");
        QTest::newRow("gltf") << QStringLiteral("out.gltf");
    }
    void writeThenReadBack()
    {
        QFETCH(QString, fileName);
        QTemporaryDir dir;
        const GltfDocument original = fixtureDocument(dir.path());
        const std::string out = QDir(dir.path()).filePath(fileName).toStdString();
        const Result<void> written = writeMappingExtras(original, fixtureMapping(), out);
        QVERIFY2(written.ok(), written.ok() ? "" : written.error().toString().c_str());

        // The source document is untouched.
        QVERIFY(!original.model->nodes[1].extras.Has("boneType"));

        const Result<GltfDocument> reread = readGltfDocument(out);
        QVERIFY2(reread.ok(), reread.ok() ? "" : reread.error().toString().c_str());
        const tinygltf::Model& a = *original.model;
        const tinygltf::Model& b = *reread->model;

        const Result<std::vector<std::optional<Type>>> types = readMappingExtras(*reread, 0);
        QVERIFY2(types.ok(), types.ok() ? "" : types.error().toString().c_str());
        QCOMPARE(*types, (std::vector<std::optional<Type>>{Type::Hips, Type::Spine, Type::Head, std::nullopt}));

        // Merged into existing extras, stale key removed, non-joint extras untouched.
        QCOMPARE(b.nodes[0].extras.Get("author").Get<std::string>(), std::string("rigger"));
        QCOMPARE(b.nodes[0].extras.Get("weight").GetNumberAsInt(), 3);
        QCOMPARE(b.nodes[0].extras.Get("boneType").Get<std::string>(), std::string("hips"));
        QCOMPARE(b.nodes[3].extras.Type(), char(tinygltf::NULL_TYPE)); // {"boneType": "head"} emptied, dropped
        QVERIFY(b.nodes[4].extras.IsString());
        QCOMPARE(b.nodes[4].extras.Get<std::string>(), std::string("a string"));
        QCOMPARE(b.asset.extras.Get("title").Get<std::string>(), std::string("fixture"));

        // Everything else is kept.
        QCOMPARE(b.nodes.size(), a.nodes.size());
        for (std::size_t i = 0; i < a.nodes.size(); ++i) {
            QCOMPARE(b.nodes[i].name, a.nodes[i].name);
            QCOMPARE(b.nodes[i].children, a.nodes[i].children);
            QCOMPARE(b.nodes[i].translation, a.nodes[i].translation);
            QCOMPARE(b.nodes[i].mesh, a.nodes[i].mesh);
            QCOMPARE(b.nodes[i].skin, a.nodes[i].skin);
        }
        QCOMPARE(b.meshes.size(), a.meshes.size());
        QCOMPARE(b.meshes[0].primitives.size(), a.meshes[0].primitives.size());
        QCOMPARE(b.meshes[0].primitives[0].attributes, a.meshes[0].primitives[0].attributes);
        QCOMPARE(b.accessors.size(), a.accessors.size());
        QCOMPARE(b.skins.size(), a.skins.size());
        QCOMPARE(b.skins[0].joints, a.skins[0].joints);
        QCOMPARE(b.animations.size(), a.animations.size());
        QCOMPARE(b.animations[0].name, a.animations[0].name);
        QCOMPARE(b.animations[0].channels.size(), a.animations[0].channels.size());
        QCOMPARE(b.scenes.size(), a.scenes.size());
        QCOMPARE(b.scenes[0].nodes, a.scenes[0].nodes);

        // And the rig imports to the same character.
        const Result<Character> before = importCharacter(original);
        const Result<Character> after = importCharacter(*reread);
        QVERIFY(before.ok() && after.ok());
        QCOMPARE(after->nodes.size(), before->nodes.size());
        QCOMPARE(after->meshes[0].primitives[0].positions.size(), before->meshes[0].primitives[0].positions.size());
        QCOMPARE(after->meshes[0].primitives[0].positions, before->meshes[0].primitives[0].positions);
        QCOMPARE(after->skins[0].joints, before->skins[0].joints);
        QCOMPARE(after->clips.size(), before->clips.size());
        QCOMPARE(after->clips[0].channels[0].values, before->clips[0].channels[0].values);
    }

    void writtenFilePassesTheValidator()
    {
        const QString validator = qEnvironmentVariable("RIGSCOPE_GLTF_VALIDATOR");
        if (validator.isEmpty())
            QSKIP("RIGSCOPE_GLTF_VALIDATOR not set (packaging/test.sh sets it)");
        QTemporaryDir dir;
        const GltfDocument original = fixtureDocument(dir.path());
        const QString out = QDir(dir.path()).filePath(QStringLiteral("out.glb"));
        QVERIFY(writeMappingExtras(original, fixtureMapping(), out.toStdString()).ok());
        QProcess node;
        node.start(QStringLiteral("node"), {validator, out});
        QVERIFY(node.waitForFinished(120000));
        QVERIFY2(node.exitCode() == 0, node.readAllStandardOutput().constData());
    }

    void nonObjectExtrasOnAJointAreRefused()
    {
        QTemporaryDir dir;
        GltfDocument document = fixtureDocument(dir.path(), /*nonObjectJointExtras=*/true);
        const tinygltf::Model before = *document.model;
        const Result<void> added = addMappingExtras(document, fixtureMapping());
        QVERIFY(!added.ok());
        QCOMPARE(added.error().place, std::string("nodes[1].extras"));
        QCOMPARE(added.error().message, std::string("is an array, not an object; cannot add \"boneType\" to it"));
        QVERIFY(*document.model == before); // nothing changed
        const std::string out = QDir(dir.path()).filePath(QStringLiteral("out.glb")).toStdString();
        QVERIFY(!writeMappingExtras(document, fixtureMapping(), out).ok());
        QVERIFY(!QFileInfo::exists(QString::fromStdString(out)));
    }

    void mappingOfAnotherShapeIsRefused_data()
    {
        QTest::addColumn<int>("skin");
        QTest::addColumn<int>("bones");
        QTest::addColumn<QString>("place");
        QTest::newRow("no such skin") << 1 << 4 << QStringLiteral("skins");
        QTest::newRow("too few bones") << 0 << 3 << QStringLiteral("skins[0].joints");
        QTest::newRow("too many bones") << 0 << 5 << QStringLiteral("skins[0].joints");
    }
    void mappingOfAnotherShapeIsRefused()
    {
        QFETCH(int, skin);
        QFETCH(int, bones);
        QFETCH(QString, place);
        QTemporaryDir dir;
        GltfDocument document = fixtureDocument(dir.path());
        BoneMapping mapping;
        mapping.skin = skin;
        mapping.bones.resize(std::size_t(bones));
        const Result<void> added = addMappingExtras(document, mapping);
        QVERIFY(!added.ok());
        QCOMPARE(QString::fromStdString(added.error().place), place);
        QCOMPARE(added.error().file, document.path);
    }

    void writeToAnUnwritablePlaceFails()
    {
        QTemporaryDir dir;
        const GltfDocument document = fixtureDocument(dir.path());
        const std::string out = QDir(dir.path()).filePath(QStringLiteral("missing/folder/out.glb")).toStdString();
        const Result<void> written = writeMappingExtras(document, fixtureMapping(), out);
        QVERIFY(!written.ok());
        QVERIFY2(written.error().toString().find(out) != std::string::npos, written.error().toString().c_str());
    }

    void badBoneTypeExtrasAreReported_data()
    {
        QTest::addColumn<int>("variant");
        QTest::addColumn<QString>("message");
        QTest::newRow("unknown string") << 0 << QStringLiteral("unknown bone type 'wing-left'");
        QTest::newRow("a number") << 1 << QStringLiteral("expected a string, found a number");
    }
    void badBoneTypeExtrasAreReported()
    {
        QFETCH(int, variant);
        QFETCH(QString, message);
        QTemporaryDir dir;
        GltfDocument document = fixtureDocument(dir.path());
        tinygltf::Value::Object extras;
        extras["boneType"] = variant == 0 ? tinygltf::Value(std::string("wing-left")) : tinygltf::Value(2);
        document.model->nodes[2].extras = tinygltf::Value(extras);
        const Result<std::vector<std::optional<Type>>> types = readMappingExtras(document, 0);
        QVERIFY(!types.ok());
        QCOMPARE(types.error().place, std::string("nodes[2].extras.boneType"));
        QCOMPARE(QString::fromStdString(types.error().message), message);
    }

    void realCharacterKeepsEverything()
    {
        RIGSCOPE_REQUIRE_ASSET(soldier, "Soldier.glb");
        const Result<GltfDocument> original = readGltfDocument(soldier.toStdString());
        QVERIFY(original.ok());
        const Result<Character> character = importCharacter(*original);
        QVERIFY(character.ok());
        BoneMapping mapping;
        mapping.bones.resize(character->skins[0].joints.size());
        mapping.bones[0].type = Type::Hips;
        mapping.bones[5].type = Type::Head;
        QTemporaryDir dir;
        const std::string out = QDir(dir.path()).filePath(QStringLiteral("soldier.glb")).toStdString();
        const Result<void> written = writeMappingExtras(*original, mapping, out);
        QVERIFY2(written.ok(), written.ok() ? "" : written.error().toString().c_str());
        const Result<Character> after = loadCharacter(out);
        QVERIFY2(after.ok(), after.ok() ? "" : after.error().toString().c_str());
        QCOMPARE(after->nodes.size(), character->nodes.size());
        QCOMPARE(after->meshes.size(), character->meshes.size());
        QCOMPARE(after->clips.size(), character->clips.size());
        for (std::size_t c = 0; c < after->clips.size(); ++c) {
            QCOMPARE(after->clips[c].name, character->clips[c].name);
            QCOMPARE(after->clips[c].channels.size(), character->clips[c].channels.size());
        }
        const Result<GltfDocument> reread = readGltfDocument(out);
        QVERIFY(reread.ok());
        const Result<std::vector<std::optional<Type>>> types = readMappingExtras(*reread, 0);
        QVERIFY(types.ok());
        QCOMPARE((*types)[0], std::optional(Type::Hips));
        QCOMPARE((*types)[5], std::optional(Type::Head));
        QCOMPARE((*types)[1], std::optional<Type>());
        QCOMPARE(reread->model->images.size(), original->model->images.size());
        QCOMPARE(reread->model->materials.size(), original->model->materials.size());
    }
};

QTEST_GUILESS_MAIN(TestMappingExtras)
#include "test_mapping_extras.moc"
