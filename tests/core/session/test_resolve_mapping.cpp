// The one mapping rule (core/session/resolve_mapping.h) on the bundled sample: the file's declared bones (boneType
// extras, a VRM humanoid) win over the mapper, the mapper fills the rest, every disagreement is a finding, the
// declaration can be ignored, and openCharacterFile (what the GUI opens with) gives the same answer.

#include <tiny_gltf.h>

#include "core/io/character_import.h"
#include "core/io/gltf_document.h"
#include "core/profile/mapping_extras.h"
#include "core/profile/vrm_humanoid.h"
#include "core/session/opened_character.h"
#include "core/session/resolve_mapping.h"
#include "tests/support/test_support.h"

#include <QDir>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>

using namespace rigscope;

namespace {

struct Sample {
    GltfDocument document;
    Character character;
    BoneMapping mapped; // the smart mapper's answer
};

Sample readSample()
{
    Result<GltfDocument> document = readGltfDocument(test::samplePath().toStdString());
    if (!document)
        qFatal("sample does not read: %s", document.error().toString().c_str());
    Result<Character> character = importCharacter(*document);
    if (!character)
        qFatal("sample does not import: %s", character.error().toString().c_str());
    Sample sample{std::move(*document), std::move(*character), {}};
    sample.mapped = mapBones(sample.character, MappingAlgorithm::Smart, 0);
    return sample;
}

int holdersOf(const BoneMapping& mapping, HumanBone bone)
{
    return int(std::count_if(mapping.bones.begin(), mapping.bones.end(),
                             [&](const BoneAssignment& b) { return b.human() == bone; }));
}

bool anyFindingContains(const BoneMapping& mapping, const std::string& words)
{
    return std::any_of(mapping.findings.begin(), mapping.findings.end(),
                       [&](const std::string& line) { return line.find(words) != std::string::npos; });
}

// A copy of the sample whose extras declare only two bones, swapped against the mapper: its hips joint as spine
// and its spine joint as hips.
struct SwappedDeclaration {
    GltfDocument document;
    int hipsJoint = -1;
    int spineJoint = -1;
};

SwappedDeclaration swappedHipsAndSpine(const Sample& sample)
{
    SwappedDeclaration swapped;
    swapped.hipsJoint = sample.mapped.jointOf(HumanoidBoneType::Hips);
    swapped.spineJoint = sample.mapped.jointOf(HumanoidBoneType::Spine);
    BoneMapping declared = sample.mapped;
    for (BoneAssignment& bone : declared.bones)
        bone = BoneAssignment{};
    declared.bones[std::size_t(swapped.hipsJoint)].setHuman(HumanBone::Spine);
    declared.bones[std::size_t(swapped.spineJoint)].setHuman(HumanBone::Hips);
    Result<GltfDocument> copy = withMappingExtras(sample.document, declared);
    if (!copy)
        qFatal("extras: %s", copy.error().toString().c_str());
    swapped.document = std::move(*copy);
    return swapped;
}

} // namespace

class TestResolveMapping : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void fileWithoutDeclarationGivesTheMapper();
    void extrasWinAndTheMapperFillsTheRest();
    void ignoringTheDeclarationMapsFromScratch();
    void vrmHumanoidComesBeforeExtras();
    void malformedExtrasAreAnErrorWithThePlace();
    void openCharacterFileResolvesTheSameWay();
};

void TestResolveMapping::fileWithoutDeclarationGivesTheMapper()
{
    const Sample sample = readSample();
    Result<DeclaredMapping> declared = readDeclaredMapping(sample.document, sample.character, 0);
    QVERIFY(declared.ok());
    QCOMPARE(declared->by, MappingDeclaration::None);
    const BoneMapping resolved = resolveMapping(sample.character, *declared, {});
    QCOMPARE(resolved.findings, sample.mapped.findings);
    for (std::size_t j = 0; j < resolved.bones.size(); ++j) {
        QCOMPARE(resolved.bones[j].human(), sample.mapped.bones[j].human());
        QVERIFY(!resolved.bones[j].declaredByFile);
    }
}

void TestResolveMapping::extrasWinAndTheMapperFillsTheRest()
{
    const Sample sample = readSample();
    QVERIFY(sample.mapped.jointOf(HumanoidBoneType::Hips) >= 0 && sample.mapped.jointOf(HumanoidBoneType::Spine) >= 0);
    const SwappedDeclaration swapped = swappedHipsAndSpine(sample);
    Result<DeclaredMapping> declared = readDeclaredMapping(swapped.document, sample.character, 0);
    QVERIFY2(declared.ok(), declared ? "" : declared.error().toString().c_str());
    QCOMPARE(declared->by, MappingDeclaration::BoneTypeExtras);
    QCOMPARE(declared->declaredCount(), 2);

    const BoneMapping resolved = resolveMapping(sample.character, *declared, {});
    const BoneAssignment& hips = resolved.bones[std::size_t(swapped.hipsJoint)];
    const BoneAssignment& spine = resolved.bones[std::size_t(swapped.spineJoint)];
    QCOMPARE(hips.human(), std::optional(HumanBone::Spine));
    QCOMPARE(spine.human(), std::optional(HumanBone::Hips));
    QVERIFY(hips.declaredByFile && spine.declaredByFile);
    QVERIFY(!hips.setByHand && !spine.setByHand);
    QCOMPARE(hips.confidence, 1.0f);
    QCOMPARE(holdersOf(resolved, HumanBone::Hips), 1);
    QCOMPARE(holdersOf(resolved, HumanBone::Spine), 1);
    // Every other joint keeps the mapper's answer, not declared.
    for (std::size_t j = 0; j < resolved.bones.size(); ++j) {
        if (int(j) == swapped.hipsJoint || int(j) == swapped.spineJoint)
            continue;
        QCOMPARE(resolved.bones[j].human(), sample.mapped.bones[j].human());
        QVERIFY(!resolved.bones[j].declaredByFile);
    }
    QVERIFY(anyFindingContains(resolved, "boneType extras declares 2 bones"));
    QVERIFY(anyFindingContains(resolved, "disagrees on 2"));
    const std::string hipsName =
        sample.character.nodes[std::size_t(sample.character.skins[0].joints[std::size_t(swapped.hipsJoint)])].name;
    QVERIFY(anyFindingContains(resolved, "'" + hipsName + "' is spine, the smart mapper says hips"));
}

void TestResolveMapping::ignoringTheDeclarationMapsFromScratch()
{
    const Sample sample = readSample();
    const SwappedDeclaration swapped = swappedHipsAndSpine(sample);
    Result<DeclaredMapping> declared = readDeclaredMapping(swapped.document, sample.character, 0);
    QVERIFY(declared.ok());
    MappingRequest request;
    request.ignoreDeclaration = true;
    const BoneMapping resolved = resolveMapping(sample.character, *declared, request);
    QVERIFY(resolved.declarationIgnored);
    QCOMPARE(MappingRequest::of(resolved).ignoreDeclaration, true);
    QCOMPARE(resolved.findings, sample.mapped.findings);
    for (std::size_t j = 0; j < resolved.bones.size(); ++j)
        QCOMPARE(resolved.bones[j].human(), sample.mapped.bones[j].human());
    // A mapping for another skin than the declaration's is the mapper's as well.
    DeclaredMapping otherSkin = *declared;
    otherSkin.skin = 1;
    const BoneMapping unrelated = withDeclaredBones(sample.character, otherSkin, sample.mapped);
    QCOMPARE(unrelated.findings, sample.mapped.findings);
}

void TestResolveMapping::vrmHumanoidComesBeforeExtras()
{
    const Sample sample = readSample();
    const SwappedDeclaration swapped = swappedHipsAndSpine(sample);
    // The VRM humanoid says what the mapper says; the extras (swapped) are ignored because the file has one.
    Result<VrmDocument> vrm = withVrmHumanoid(swapped.document, sample.character, sample.mapped, VrmVersion::V1, {});
    QVERIFY2(vrm.ok(), vrm ? "" : vrm.error().toString().c_str());
    Result<DeclaredMapping> declared = readDeclaredMapping(vrm->document, sample.character, 0);
    QVERIFY(declared.ok());
    QCOMPARE(declared->by, MappingDeclaration::VrmHumanoid);
    const BoneMapping resolved = resolveMapping(sample.character, *declared, {});
    QCOMPARE(resolved.bones[std::size_t(swapped.hipsJoint)].human(), std::optional(HumanBone::Hips));
    QVERIFY(resolved.bones[std::size_t(swapped.hipsJoint)].declaredByFile);
    QVERIFY(anyFindingContains(resolved, "VRM humanoid declares"));
    QVERIFY(anyFindingContains(resolved, "disagrees on 0"));
}

void TestResolveMapping::malformedExtrasAreAnErrorWithThePlace()
{
    Sample sample = readSample();
    const int node = sample.character.skins[0].joints[3];
    tinygltf::Value::Object extras;
    extras["boneType"] = tinygltf::Value(std::string("not-a-bone"));
    (*sample.document.model).nodes[std::size_t(node)].extras = tinygltf::Value(extras);
    Result<DeclaredMapping> declared = readDeclaredMapping(sample.document, sample.character, 0);
    QVERIFY(!declared.ok());
    QCOMPARE(declared.error().file, sample.document.path);
    QCOMPARE(QString::fromStdString(declared.error().place), QStringLiteral("nodes[%1].extras.boneType").arg(node));
}

void TestResolveMapping::openCharacterFileResolvesTheSameWay()
{
    const Sample sample = readSample();
    const SwappedDeclaration swapped = swappedHipsAndSpine(sample);
    QTemporaryDir folder;
    QVERIFY(folder.isValid());
    const std::string path = QDir(folder.path()).filePath(QStringLiteral("declared.glb")).toStdString();
    QVERIFY(writeGltfDocument(swapped.document, path).ok());

    Result<OpenedFile> opened = openCharacterFile(path);
    QVERIFY2(opened.ok(), opened ? "" : opened.error().toString().c_str());
    QCOMPARE(opened->character->declaredMapping.by, MappingDeclaration::BoneTypeExtras);
    const BoneMapping direct =
        resolveMapping(opened->character->character, opened->character->declaredMapping, MappingRequest{});
    QCOMPARE(opened->mapping.findings, direct.findings);
    for (std::size_t j = 0; j < direct.bones.size(); ++j) {
        QCOMPARE(opened->mapping.bones[j].human(), direct.bones[j].human());
        QCOMPARE(opened->mapping.bones[j].declaredByFile, direct.bones[j].declaredByFile);
    }
    QCOMPARE(opened->mapping.bones[std::size_t(swapped.hipsJoint)].human(), std::optional(HumanBone::Spine));

    // The meep mapper fills around the same declaration.
    MappingRequest meep;
    meep.algorithm = MappingAlgorithm::Meep;
    Result<OpenedFile> seed = openCharacterFile(path, {}, {}, meep);
    QVERIFY(seed.ok());
    QCOMPARE(seed->mapping.algorithm, MappingAlgorithm::Meep);
    QCOMPARE(seed->mapping.bones[std::size_t(swapped.spineJoint)].human(), std::optional(HumanBone::Hips));
    QCOMPARE(holdersOf(seed->mapping, HumanBone::Hips), 1);
}

QTEST_GUILESS_MAIN(TestResolveMapping)
#include "test_resolve_mapping.moc"
