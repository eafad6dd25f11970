// Reload (File > Reload and automatic on change): a hand edit survives by joint name and stays unsaved and
// undoable; an edit whose bone was renamed in the file is named as dropped; a file that became broken keeps
// the current document (and its edits) and shows the error; a change on disk, including an atomic
// rename-replace, reloads by itself once per burst of writes (debounced), and again on the next change.

#include "tests/support/test_support.h"
#include "tests/ui/fake_user_interaction.h"
#include "ui/animation/animation_controller.h"
#include "ui/commands/assign_bone_type.h"
#include "ui/commands/remap_bones.h"
#include "ui/document/character_document.h"
#include "ui/document/document_reloader.h"
#include "ui/main_window.h"

#include <QFile>
#include <QSaveFile>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <memory>

using namespace rigscope;
using namespace rigscope::ui;

namespace {

QByteArray sampleBytes()
{
    QFile file(QStringLiteral(RIGSCOPE_SAMPLE));
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

// The sample with joint "Spn_02" renamed (same length: the GLB's JSON chunk keeps its size).
QByteArray renamedSample()
{
    QByteArray bytes = sampleBytes();
    bytes.replace(QByteArrayLiteral("\"Spn_02\""), QByteArrayLiteral("\"Spn_0X\""));
    return bytes;
}

bool writeAtomically(const QString& path, const QByteArray& bytes)
{
    QSaveFile file(path); // writes beside it and renames over it, as many exporters do
    return file.open(QIODevice::WriteOnly) && file.write(bytes) == bytes.size() && file.commit();
}

bool writeInPlace(const QString& path, const QByteArray& bytes)
{
    QFile file(path);
    return file.open(QIODevice::WriteOnly | QIODevice::Truncate) && file.write(bytes) == bytes.size();
}

int jointNamed(const CharacterDocument& document, const QString& name)
{
    for (int joint = 0; joint < document.jointCount(); ++joint)
        if (document.jointName(joint) == name)
            return joint;
    return -1;
}

struct Fixture {
    QTemporaryDir dir;
    QString path;
    test::FakeUserInteraction* asked = nullptr;
    std::unique_ptr<MainWindow> window;

    bool open()
    {
        path = dir.filePath(QStringLiteral("character.glb"));
        if (!writeInPlace(path, sampleBytes()))
            return false;
        auto fake = std::make_unique<test::FakeUserInteraction>();
        asked = fake.get();
        window = std::make_unique<MainWindow>(std::move(fake));
        return window->openFileAndWait(path);
    }
    CharacterDocument& document() { return window->document(); }
    // A hand edit: Spn_02 becomes the chest (taking it from Spn_03).
    void editSpine()
    {
        document().undoStack()->push(
            new AssignBoneType(document(), jointNamed(document(), QStringLiteral("Spn_02")), HumanoidBoneType::Chest));
    }
    // Starts a reload and waits for its outcome: true when the file opened again.
    bool reloadAndWait()
    {
        QSignalSpy opened(window.get(), &MainWindow::fileOpened);
        QSignalSpy failed(window.get(), &MainWindow::fileOpenFailed);
        if (!window->reload())
            return false;
        for (int i = 0; i < 600 && opened.isEmpty() && failed.isEmpty(); ++i)
            QTest::qWait(50);
        return !opened.isEmpty();
    }
};

} // namespace

class TestReload : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void reloadKeepsAnEdit();
    void renamedBoneIsReportedDropped();
    void brokenFileKeepsTheDocument();
    void changeOnDiskReloadsOncePerBurst();
    void reloadKeepsClipAndTime();
    void reloadKeepsTheAlgorithm();
};

void TestReload::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("RigScopeTests"));
    QCoreApplication::setApplicationName(QStringLiteral("test_ui_reload"));
    QVERIFY(!sampleBytes().isEmpty());
    QVERIFY(renamedSample() != sampleBytes());
}

void TestReload::reloadKeepsAnEdit()
{
    Fixture f;
    QVERIFY(f.open());
    const int auto3 = jointNamed(f.document(), QStringLiteral("Spn_03"));
    QVERIFY(f.document().mapping().bones[std::size_t(auto3)].type == HumanoidBoneType::Chest); // the mapper's
    f.editSpine();
    QVERIFY(f.document().isDirty());
    const OpenedCharacterPtr before = f.document().opened();
    QVERIFY(f.reloadAndWait());
    QVERIFY(f.document().opened() != before); // really opened again
    const int joint = jointNamed(f.document(), QStringLiteral("Spn_02"));
    const BoneAssignment& kept = f.document().mapping().bones[std::size_t(joint)];
    QVERIFY(kept.type == HumanoidBoneType::Chest && kept.setByHand);
    QVERIFY(!f.document().mapping().bones[std::size_t(auto3)].type);
    QVERIFY(f.asked->messages.isEmpty()); // nothing dropped, nothing to tell beyond the status bar
    QVERIFY(f.asked->unsavedAsked.isEmpty());
    // Still unsaved, and one Undo shows the mapper's answer for the reloaded file.
    QVERIFY(f.document().isDirty());
    // Two bones differ from the mapper: the edited one and the one it took the chest from.
    QCOMPARE(f.document().undoStack()->undoText(), QStringLiteral("Keep the mapping edits of 2 bone(s) after reload"));
    f.document().undoStack()->undo();
    QVERIFY(f.document().mapping().bones[std::size_t(auto3)].type == HumanoidBoneType::Chest);
}

void TestReload::renamedBoneIsReportedDropped()
{
    Fixture f;
    QVERIFY(f.open());
    f.editSpine();
    QVERIFY(writeInPlace(f.path, renamedSample()));
    QVERIFY(f.reloadAndWait());
    QCOMPARE(jointNamed(f.document(), QStringLiteral("Spn_02")), -1);
    const int renamed = jointNamed(f.document(), QStringLiteral("Spn_0X"));
    QVERIFY(renamed >= 0);
    QVERIFY(!f.document().mapping().bones[std::size_t(renamed)].setByHand);
    QCOMPARE(f.asked->messages.size(), 1);
    QVERIFY2(f.asked->messages.first().contains(QStringLiteral("dropped")) &&
                 f.asked->messages.first().contains(QStringLiteral("Spn_02")),
             qPrintable(f.asked->messages.first()));
}

void TestReload::brokenFileKeepsTheDocument()
{
    Fixture f;
    QVERIFY(f.open());
    f.editSpine();
    const OpenedCharacterPtr before = f.document().opened();
    QVERIFY(writeInPlace(f.path, QByteArrayLiteral("glTF but not really")));
    QVERIFY(!f.reloadAndWait());
    QCOMPARE(f.asked->errors.size(), 1);
    QVERIFY2(f.asked->errors.first().contains(QStringLiteral("character.glb")), qPrintable(f.asked->errors.first()));
    QCOMPARE(f.document().opened(), before);
    QVERIFY(f.document().isDirty());
    const int joint = jointNamed(f.document(), QStringLiteral("Spn_02"));
    QVERIFY(f.document().mapping().bones[std::size_t(joint)].setByHand);
    // Fixed on disk: the next reload carries the edit over as usual.
    QVERIFY(writeInPlace(f.path, sampleBytes()));
    QVERIFY(f.reloadAndWait());
    QVERIFY(f.document().mapping().bones[std::size_t(jointNamed(f.document(), QStringLiteral("Spn_02")))].setByHand);
}

void TestReload::changeOnDiskReloadsOncePerBurst()
{
    Fixture f;
    QVERIFY(f.open());
    f.editSpine();
    QSignalSpy opened(f.window.get(), &MainWindow::fileOpened);
    // A burst of writes, as an exporter makes: one reload, after it settles.
    for (int i = 0; i < 3; ++i) {
        QVERIFY(writeInPlace(f.path, sampleBytes()));
        QTest::qWait(DocumentReloader::kDebounceMs / 4);
    }
    QTRY_COMPARE_WITH_TIMEOUT(opened.size(), 1, 20000);
    QTest::qWait(DocumentReloader::kDebounceMs * 3);
    QCOMPARE(opened.size(), 1);
    QVERIFY(f.document().mapping().bones[std::size_t(jointNamed(f.document(), QStringLiteral("Spn_02")))].setByHand);

    // Replaced by an atomic rename: noticed, and the path is watched again afterwards.
    QVERIFY(writeAtomically(f.path, renamedSample()));
    QTRY_COMPARE_WITH_TIMEOUT(opened.size(), 2, 20000);
    QVERIFY(jointNamed(f.document(), QStringLiteral("Spn_0X")) >= 0);
    QCOMPARE(f.asked->messages.size(), 1); // the renamed bone's edit: dropped, and said so
    QVERIFY(writeAtomically(f.path, sampleBytes()));
    QTRY_COMPARE_WITH_TIMEOUT(opened.size(), 3, 20000);
    QVERIFY(jointNamed(f.document(), QStringLiteral("Spn_02")) >= 0);
}

void TestReload::reloadKeepsClipAndTime()
{
    Fixture f;
    QVERIFY(f.open());
    if (f.document().character().clips.empty())
        QSKIP("the sample has no clip");
    const int clip = int(f.document().character().clips.size()) - 1;
    f.window->animation().setClip(clip);
    f.window->animation().setTime(0.5f * f.window->animation().duration());
    const float time = f.window->animation().time();
    f.document().setSelectedJoint(jointNamed(f.document(), QStringLiteral("Hnd_Lf")));
    QVERIFY(f.reloadAndWait());
    QCOMPARE(f.window->animation().clip(), clip);
    QCOMPARE(f.window->animation().time(), time);
    QCOMPARE(f.document().jointName(f.document().selectedJoint()), QStringLiteral("Hnd_Lf"));
    QVERIFY(!f.document().isDirty()); // nothing was edited: a reload alone is no edit
}

void TestReload::reloadKeepsTheAlgorithm()
{
    Fixture f;
    QVERIFY(f.open());
    // The seed-compatible mapper chosen before the reload maps the reloaded file too (in the loader's worker),
    // and its answer is exactly what mapBones gives for the new file.
    f.document().undoStack()->push(new RemapBones(f.document(), MappingRequest{MappingAlgorithm::Meep}));
    f.document().undoStack()->setClean(); // as if saved: the reload has nothing to carry over
    QVERIFY(f.reloadAndWait());
    QCOMPARE(f.document().mapping().algorithm, MappingAlgorithm::Meep);
    const BoneMapping expected = mapBones(f.document().character(), MappingAlgorithm::Meep);
    QCOMPARE(f.document().mapping().bones.size(), expected.bones.size());
    for (std::size_t b = 0; b < expected.bones.size(); ++b)
        QVERIFY(f.document().mapping().bones[b].type == expected.bones[b].type);
}

QTEST_MAIN(TestReload)
#include "test_reload.moc"
