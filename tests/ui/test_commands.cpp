// The undo commands: AssignBoneType (assign, displace, undo, redo, no merging), RemapBones (keeps hand
// edits, undo restores exactly), ApplyMappingProfile (applies by name, report in the findings, undo).

#include "core/io/character_import.h"
#include "core/profile/mapping_extras.h"
#include "tests/support/test_support.h"
#include "tests/ui/ui_test_rig.h"
#include "ui/commands/apply_mapping_profile.h"
#include "ui/commands/assign_bone_type.h"
#include "ui/commands/remap_bones.h"
#include "ui/commands/revert_bone_to_auto.h"
#include "ui/document/character_document.h"

#include <QDir>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

using namespace rigscope;
using namespace rigscope::ui;

namespace {

bool sameMapping(const BoneMapping& a, const BoneMapping& b)
{
    if (a.algorithm != b.algorithm || a.skin != b.skin || a.findings != b.findings || a.bones.size() != b.bones.size())
        return false;
    for (std::size_t i = 0; i < a.bones.size(); ++i)
        if (a.bones[i].human() != b.bones[i].human() || a.bones[i].confidence != b.bones[i].confidence ||
            a.bones[i].setByHand != b.bones[i].setByHand || a.bones[i].declaredByFile != b.bones[i].declaredByFile)
            return false;
    return true;
}

} // namespace

class TestCommands : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void init();
    void assignUndoRedo();
    void assignDisplacesTheTypesHolder();
    void assignClearsAType();
    void commandsDoNotMerge();
    void remapKeepsHandEdits();
    void remapUndoRestoresExactly();
    void keepHandEditsRule();
    void keepHandEditsCoversTheSecondTier();
    void fileBonesComeFirstAndRevertToTheFile();
    void applyProfile();
    void applyProfileWithNothingMatching();

private:
    std::unique_ptr<CharacterDocument> m_document;
};

void TestCommands::init()
{
    m_document = std::make_unique<CharacterDocument>();
    m_document->setCharacter(test::makeUiTestRig(), QStringLiteral("rig.glb"));
}

void TestCommands::assignUndoRedo()
{
    CharacterDocument& doc = *m_document;
    QSignalSpy changed(&doc, &CharacterDocument::assignmentChanged);
    QSignalSpy dirty(&doc, &CharacterDocument::dirtyChanged);
    const int joint = 10; // calf_l
    const BoneAssignment before = doc.mapping().bones[joint];
    doc.undoStack()->push(new AssignBoneType(doc, joint, HumanoidBoneType::ToeLeft));
    QCOMPARE(doc.mapping().bones[joint].type, std::optional(HumanoidBoneType::ToeLeft));
    QVERIFY(doc.mapping().bones[joint].setByHand);
    QCOMPARE(doc.mapping().bones[joint].confidence, 1.0f);
    QVERIFY(changed.count() >= 1);
    QCOMPARE(changed.last().at(0).toInt(), joint);
    QVERIFY(doc.isDirty());
    QCOMPARE(dirty.count(), 1);
    QVERIFY(doc.undoStack()->text(0).contains(QStringLiteral("calf_l")));
    QVERIFY(doc.undoStack()->text(0).contains(QStringLiteral("toe-left")));

    doc.undoStack()->undo();
    QCOMPARE(doc.mapping().bones[joint].type, before.type);
    QCOMPARE(doc.mapping().bones[joint].confidence, before.confidence);
    QCOMPARE(doc.mapping().bones[joint].setByHand, before.setByHand);
    QVERIFY(!doc.isDirty());

    doc.undoStack()->redo();
    QCOMPARE(doc.mapping().bones[joint].type, std::optional(HumanoidBoneType::ToeLeft));
    QVERIFY(doc.isDirty());
}

void TestCommands::assignDisplacesTheTypesHolder()
{
    CharacterDocument& doc = *m_document;
    // Whatever the mapper chose, make joint 0 (pelvis) the hips' holder through a command first.
    doc.undoStack()->push(new AssignBoneType(doc, 0, HumanoidBoneType::Hips));
    const int holder = 0;
    const BoneAssignment holderBefore = doc.mapping().bones[std::size_t(holder)];
    const int joint = 1;
    auto* command = new AssignBoneType(doc, joint, HumanoidBoneType::Hips);
    QCOMPARE(command->displacedJoint(), holder);
    doc.undoStack()->push(command);
    QCOMPARE(doc.mapping().jointOf(HumanoidBoneType::Hips), joint);
    QVERIFY(!doc.mapping().bones[std::size_t(holder)].type.has_value());
    doc.undoStack()->undo();
    QCOMPARE(doc.mapping().jointOf(HumanoidBoneType::Hips), holder);
    QCOMPARE(doc.mapping().bones[std::size_t(holder)].confidence, holderBefore.confidence);
    QCOMPARE(doc.mapping().bones[std::size_t(holder)].setByHand, holderBefore.setByHand);
    // Giving a bone the type it already has displaces nobody.
    AssignBoneType same(doc, holder, HumanoidBoneType::Hips);
    QCOMPARE(same.displacedJoint(), -1);
}

void TestCommands::assignClearsAType()
{
    CharacterDocument& doc = *m_document;
    const int joint = 4; // head
    doc.undoStack()->push(new AssignBoneType(doc, joint, HumanoidBoneType::Head));
    QCOMPARE(doc.mapping().jointOf(HumanoidBoneType::Head), joint);
    doc.undoStack()->push(new AssignBoneType(doc, joint, std::nullopt));
    QVERIFY(!doc.mapping().bones[std::size_t(joint)].type);
    QVERIFY(doc.mapping().bones[std::size_t(joint)].setByHand); // "not one of the 21" was the artist's call
    QCOMPARE(doc.mapping().bones[std::size_t(joint)].confidence, 0.0f);
    QCOMPARE(doc.mapping().jointOf(HumanoidBoneType::Head), -1);
    doc.undoStack()->undo();
    QCOMPARE(doc.mapping().jointOf(HumanoidBoneType::Head), joint);
}

void TestCommands::commandsDoNotMerge()
{
    CharacterDocument& doc = *m_document;
    doc.undoStack()->push(new AssignBoneType(doc, 10, HumanoidBoneType::ToeLeft));
    doc.undoStack()->push(new AssignBoneType(doc, 10, HumanoidBoneType::ToeRight));
    QCOMPARE(doc.undoStack()->count(), 2);
    doc.undoStack()->undo();
    QCOMPARE(doc.mapping().bones[10].type, std::optional(HumanoidBoneType::ToeLeft));
}

void TestCommands::remapKeepsHandEdits()
{
    CharacterDocument& doc = *m_document;
    QCOMPARE(doc.mapping().algorithm, MappingAlgorithm::Smart);
    doc.undoStack()->push(new AssignBoneType(doc, 10, HumanoidBoneType::ToeLeft));
    QSignalSpy reset(&doc, &CharacterDocument::mappingReset);
    doc.undoStack()->push(new RemapBones(doc, MappingRequest{MappingAlgorithm::Meep}));
    QCOMPARE(reset.count(), 1);
    QCOMPARE(doc.mapping().algorithm, MappingAlgorithm::Meep);
    QCOMPARE(doc.mapping().bones[10].type, std::optional(HumanoidBoneType::ToeLeft));
    QVERIFY(doc.mapping().bones[10].setByHand);
    // Nobody else has the artist's type.
    int holders = 0;
    for (const BoneAssignment& bone : doc.mapping().bones)
        holders += bone.type == HumanoidBoneType::ToeLeft;
    QCOMPARE(holders, 1);
}

void TestCommands::remapUndoRestoresExactly()
{
    CharacterDocument& doc = *m_document;
    const BoneMapping before = doc.mapping();
    doc.undoStack()->push(new RemapBones(doc, MappingRequest{MappingAlgorithm::Meep}));
    const BoneMapping after = doc.mapping();
    // No hand edits: the re-map is exactly the meep mapper's answer.
    QVERIFY(sameMapping(after, mapBones(doc.character(), MappingAlgorithm::Meep)));
    QVERIFY(!sameMapping(after, before));
    doc.undoStack()->undo();
    QVERIFY(sameMapping(doc.mapping(), before));
    doc.undoStack()->redo();
    QVERIFY(sameMapping(doc.mapping(), after));
}

void TestCommands::keepHandEditsRule()
{
    BoneMapping previous;
    previous.bones.resize(3);
    previous.bones[0] = BoneAssignment{HumanoidBoneType::Hips, 1.0f, true};
    previous.bones[1] = BoneAssignment{HumanoidBoneType::Spine, 0.5f, false};
    previous.bones[2] = BoneAssignment{std::nullopt, 0.0f, true};
    BoneMapping fresh;
    fresh.algorithm = MappingAlgorithm::Meep;
    fresh.bones.resize(3);
    fresh.bones[0] = BoneAssignment{HumanoidBoneType::Chest, 0.3f, false};
    fresh.bones[1] = BoneAssignment{HumanoidBoneType::Hips, 0.9f, false}; // collides with the hand edit
    fresh.bones[2] = BoneAssignment{HumanoidBoneType::Head, 0.9f, false};
    const BoneMapping merged = RemapBones::keepHandEdits(previous, fresh);
    QCOMPARE(merged.algorithm, MappingAlgorithm::Meep);
    QCOMPARE(merged.bones[0].type, std::optional(HumanoidBoneType::Hips));
    QVERIFY(!merged.bones[1].type.has_value());
    QVERIFY(!merged.bones[2].type.has_value()); // "none" by hand stays none
    // Different sizes (a caller mixing skins): the fresh mapping wins untouched.
    BoneMapping other = fresh;
    other.bones.pop_back();
    QCOMPARE(RemapBones::keepHandEdits(previous, other).bones.size(), std::size_t(2));
}

void TestCommands::keepHandEditsCoversTheSecondTier()
{
    // A jaw and a finger set by hand survive a re-map, and the mapper's bones of the same type lose it: one jaw.
    BoneMapping previous;
    previous.bones.resize(4);
    previous.bones[0].setHuman(HumanBone::Jaw);
    previous.bones[0].setByHand = true;
    previous.bones[2].setHuman(HumanBone::IndexProximalLeft);
    previous.bones[2].setByHand = true;
    BoneMapping fresh;
    fresh.bones.resize(4);
    fresh.bones[0].setHuman(HumanBone::Head);
    fresh.bones[1].setHuman(HumanBone::Jaw);
    fresh.bones[3].setHuman(HumanBone::IndexProximalLeft);
    const BoneMapping merged = RemapBones::keepHandEdits(previous, fresh);
    QCOMPARE(merged.bones[0].human(), std::optional(HumanBone::Jaw));
    QCOMPARE(merged.bones[1].human(), std::nullopt);
    QCOMPARE(merged.bones[2].human(), std::optional(HumanBone::IndexProximalLeft));
    QCOMPARE(merged.bones[3].human(), std::nullopt);
    QCOMPARE(merged.jointOf(HumanBone::Jaw), 0);
}

void TestCommands::fileBonesComeFirstAndRevertToTheFile()
{
    // The sample with boneType extras that swap its hips and spine against the mapper.
    Result<GltfDocument> sample = readGltfDocument(test::samplePath().toStdString());
    QVERIFY(sample.ok());
    Result<Character> character = importCharacter(*sample);
    QVERIFY(character.ok());
    const BoneMapping mapped = mapBones(*character);
    const int hips = mapped.jointOf(HumanoidBoneType::Hips), spine = mapped.jointOf(HumanoidBoneType::Spine);
    QVERIFY(hips >= 0 && spine >= 0);
    BoneMapping declared = mapped;
    for (BoneAssignment& bone : declared.bones)
        bone = BoneAssignment{};
    declared.bones[std::size_t(hips)].setHuman(HumanBone::Spine);
    declared.bones[std::size_t(spine)].setHuman(HumanBone::Hips);
    QTemporaryDir folder;
    const QString path = QDir(folder.path()).filePath(QStringLiteral("declared.glb"));
    QVERIFY(writeMappingExtras(*sample, declared, path.toStdString()).ok());

    CharacterDocument doc;
    QVERIFY(doc.load(path).ok());
    QCOMPARE(doc.mapping().bones[std::size_t(hips)].human(), std::optional(HumanBone::Spine));
    QVERIFY(doc.mapping().bones[std::size_t(hips)].declaredByFile);
    QCOMPARE(doc.mapping().jointOf(HumanBone::Hips), spine);

    // Hand edit, then Revert to Auto: back to the file's bone, not the mapper's.
    doc.undoStack()->push(new AssignBoneType(doc, hips, HumanBone::Head));
    QVERIFY(doc.mapping().bones[std::size_t(hips)].setByHand);
    doc.undoStack()->push(new RevertBoneToAuto(doc, hips));
    QCOMPARE(doc.mapping().bones[std::size_t(hips)].human(), std::optional(HumanBone::Spine));
    QVERIFY(doc.mapping().bones[std::size_t(hips)].declaredByFile);
    QVERIFY(!doc.mapping().bones[std::size_t(hips)].setByHand);

    // Another algorithm keeps the file's bones; ignoring the file maps from scratch; undo returns to the file.
    doc.undoStack()->push(new RemapBones(doc, MappingRequest{MappingAlgorithm::Meep}));
    QCOMPARE(doc.mapping().bones[std::size_t(spine)].human(), std::optional(HumanBone::Hips));
    MappingRequest scratch;
    scratch.ignoreDeclaration = true;
    doc.undoStack()->push(new RemapBones(doc, scratch));
    QCOMPARE(doc.undoStack()->text(doc.undoStack()->index() - 1), QStringLiteral("Ignore the file's mapping (smart)"));
    QVERIFY(doc.mapping().declarationIgnored);
    QCOMPARE(doc.mapping().bones[std::size_t(hips)].human(), std::optional(HumanBone::Hips));
    QVERIFY(!doc.mapping().bones[std::size_t(hips)].declaredByFile);
    doc.undoStack()->undo();
    QCOMPARE(doc.mapping().bones[std::size_t(hips)].human(), std::optional(HumanBone::Spine));
}

void TestCommands::applyProfile()
{
    CharacterDocument& doc = *m_document;
    const BoneMapping before = doc.mapping();
    MappingProfile profile;
    profile.rig.file = "other.glb";
    profile.rig.jointCount = 2;
    profile.rig.jointNamesHash = jointNamesHash({"Rig:calf_l", "Rig:nothing_here"});
    profile.bones = {ProfileBone{"Rig:calf_l", HumanoidBoneType::ToeLeft, true},
                     ProfileBone{"Rig:nothing_here", HumanoidBoneType::ToeRight, false}};
    QVERIFY(validateMappingProfile(profile).ok());
    auto* command = new ApplyMappingProfile(doc, profile, QStringLiteral("other.json"));
    QCOMPARE(command->report().applied.size(), std::size_t(1));
    QCOMPARE(command->report().applied[0].joint, 10);
    QCOMPARE(command->report().unmatched.size(), std::size_t(1));
    doc.undoStack()->push(command);
    QCOMPARE(doc.mapping().bones[10].type, std::optional(HumanoidBoneType::ToeLeft));
    QVERIFY(doc.mapping().bones[10].setByHand);
    QVERIFY(!doc.mapping().findings.empty());
    QVERIFY(doc.isDirty());
    doc.undoStack()->undo();
    QVERIFY(sameMapping(doc.mapping(), before));
    QVERIFY(!doc.isDirty());
}

void TestCommands::applyProfileWithNothingMatching()
{
    CharacterDocument& doc = *m_document;
    MappingProfile profile;
    profile.rig.jointNamesHash = jointNamesHash({"x"});
    profile.rig.jointCount = 1;
    profile.bones = {ProfileBone{"x", HumanoidBoneType::Hips, true}};
    const BoneMapping before = doc.mapping();
    doc.undoStack()->push(new ApplyMappingProfile(doc, profile, QStringLiteral("x.json")));
    QVERIFY(doc.undoStack()->text(0).contains(QStringLiteral("x.json")));
    for (std::size_t i = 0; i < before.bones.size(); ++i)
        QCOMPARE(doc.mapping().bones[i].type, before.bones[i].type);
}

QTEST_MAIN(TestCommands)
#include "test_commands.moc"
