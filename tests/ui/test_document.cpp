// CharacterDocument's dirty flag, failed loads that keep the current character, and the main window's
// error reporting and unsaved-edits guard (driven through an injected, non-blocking UserInteraction).

#include "tests/support/test_support.h"
#include "tests/ui/fake_user_interaction.h"
#include "tests/ui/ui_test_rig.h"
#include "tests/ui/ui_test_window.h"
#include "core/io/gltf_document.h"
#include "core/profile/mapping_extras.h"
#include "core/profile/profile_json.h"
#include "ui/commands/assign_bone_type.h"
#include "ui/document/character_document.h"
#include "ui/main_window.h"

#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <memory>
#include <utility>

using namespace rigscope;
using namespace rigscope::ui;

namespace {

using test::makeWindowWithTestRig;

// The smallest file the importer accepts: one node, no skin.
const QByteArray kTinyGltf =
    R"({"asset":{"version":"2.0"},"nodes":[{"name":"root"}],"scenes":[{"nodes":[0]}],"scene":0})";

void editMapping(CharacterDocument& document)
{
    document.undoStack()->push(new AssignBoneType(document, 10, HumanoidBoneType::ToeLeft));
}

} // namespace

class TestDocument : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void init();
    void dirtyFollowsTheUndoStack();
    void destroyingAnEditedDocumentEmitsNothing();
    void brokenFileKeepsTheCharacter_data();
    void brokenFileKeepsTheCharacter();
    void windowReportsABrokenFileInOneLine();
    void guardCancelKeepsEverything();
    void guardDiscardOpensTheFile();
    void guardSaveExportsTheProfileThenOpens();
    void guardSaveCancelledKeepsEverything();
    void guardSaveFailingKeepsEverything();
    void uneditedMappingIsNotAskedAbout();
    void closeIsGuarded();
    void recentFilesRemembered();
    void malformedProfileIsReported();
    void profileRoundTripThroughTheWindow();
    void extrasWrittenIntoACopy();
    void openingRunsOffTheGuiThreadAndLatestWins();
    void cancelledOpenLeavesTheDocument();

private:
    QTemporaryDir m_dir;
    QString m_tiny;
};

void TestDocument::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("RigScopeTests"));
    QCoreApplication::setApplicationName(QStringLiteral("test_ui_document"));
    QVERIFY(m_dir.isValid());
    m_tiny = m_dir.filePath(QStringLiteral("tiny.gltf"));
    QVERIFY(test::writeFile(m_tiny, kTinyGltf));
    CharacterDocument probe;
    const Result<void> loaded = probe.load(m_tiny);
    QVERIFY2(loaded.ok(), loaded.ok() ? "" : loaded.error().toString().c_str());
}

void TestDocument::init()
{
    QSettings().clear();
}

void TestDocument::dirtyFollowsTheUndoStack()
{
    CharacterDocument doc;
    QSignalSpy dirty(&doc, &CharacterDocument::dirtyChanged);
    doc.setCharacter(test::makeUiTestRig(), QStringLiteral("rig.glb"));
    QVERIFY(!doc.isDirty());
    editMapping(doc);
    QVERIFY(doc.isDirty());
    QCOMPARE(dirty.last().at(0).toBool(), true);
    doc.markSaved();
    QVERIFY(!doc.isDirty());
    QCOMPARE(dirty.last().at(0).toBool(), false);
    doc.undoStack()->undo(); // away from the saved state
    QVERIFY(doc.isDirty());
    doc.undoStack()->redo(); // back to it
    QVERIFY(!doc.isDirty());
    editMapping(doc);
    QVERIFY(doc.isDirty());
    // A new character starts clean, with an empty history.
    doc.setCharacter(test::makeUiTestRig(), QStringLiteral("other.glb"));
    QVERIFY(!doc.isDirty());
    QCOMPARE(doc.undoStack()->count(), 0);
    QCOMPARE(doc.selectedJoint(), -1);
}

void TestDocument::destroyingAnEditedDocumentEmitsNothing()
{
    // QUndoStack clears itself when destroyed, which emits cleanChanged; the document must not pass it on
    // as dirtyChanged while it (and the window owning it) is being destroyed.
    auto* doc = new CharacterDocument;
    doc->setCharacter(test::makeUiTestRig(), QStringLiteral("rig.glb"));
    editMapping(*doc);
    QVERIFY(doc->isDirty());
    QSignalSpy dirty(doc, &CharacterDocument::dirtyChanged);
    delete doc;
    QCOMPARE(dirty.count(), 0);
}

void TestDocument::brokenFileKeepsTheCharacter_data()
{
    QTest::addColumn<QString>("fileName");
    QTest::addColumn<QByteArray>("bytes");
    QTest::addColumn<bool>("create");
    QTest::newRow("missing") << "missing.glb" << QByteArray() << false;
    QTest::newRow("empty") << "empty.glb" << QByteArray() << true;
    QTest::newRow("garbage glb") << "garbage.glb" << QByteArray("this is not a glb file at all") << true;
    QTest::newRow("truncated glb") << "truncated.glb" << test::makeGlb(kTinyGltf).left(20) << true;
    QTest::newRow("not json") << "broken.gltf" << QByteArray("{\"asset\": ") << true;
    QTest::newRow("no asset") << "noasset.gltf" << QByteArray("{\"nodes\": 3}") << true;
}

void TestDocument::brokenFileKeepsTheCharacter()
{
    QFETCH(QString, fileName);
    QFETCH(QByteArray, bytes);
    QFETCH(bool, create);
    const QString path = m_dir.filePath(fileName);
    if (create)
        QVERIFY(test::writeFile(path, bytes));
    CharacterDocument doc;
    doc.setCharacter(test::makeUiTestRig(), QStringLiteral("rig.glb"));
    editMapping(doc);
    QSignalSpy changed(&doc, &CharacterDocument::characterChanged);
    const Result<void> loaded = doc.load(path);
    QVERIFY(!loaded.ok());
    QVERIFY2(QString::fromStdString(loaded.error().toString()).contains(fileName), loaded.error().toString().c_str());
    QCOMPARE(changed.count(), 0);
    QCOMPARE(doc.filePath(), QStringLiteral("rig.glb"));
    QCOMPARE(doc.character().nodes.size(), test::makeUiTestRig().nodes.size());
    QVERIFY(doc.isDirty()); // the edit survives
    QCOMPARE(doc.undoStack()->count(), 1);
}

void TestDocument::windowReportsABrokenFileInOneLine()
{
    auto [owner, asked] = makeWindowWithTestRig();
    MainWindow& window = *owner;
    const QString path = m_dir.filePath(QStringLiteral("garbage2.glb"));
    QVERIFY(test::writeFile(path, "garbage"));
    QVERIFY(!window.openFileAndWait(path));
    QCOMPARE(asked->errors.size(), 1);
    QVERIFY(asked->errors[0].contains(QStringLiteral("garbage2.glb")));
    QVERIFY(!asked->errors[0].contains(QLatin1Char('\n')));
    QCOMPARE(window.document().filePath(), QStringLiteral("rig.glb"));
    QCOMPARE(window.document().jointCount(), 12);
}

void TestDocument::guardCancelKeepsEverything()
{
    auto [owner, asked] = makeWindowWithTestRig();
    MainWindow& window = *owner;
    editMapping(window.document());
    asked->unsavedAnswer = UnsavedEditsChoice::Cancel;
    QVERIFY(!window.openFileAndWait(m_tiny));
    QCOMPARE(asked->unsavedAsked, QStringList{QStringLiteral("rig.glb")});
    QCOMPARE(window.document().filePath(), QStringLiteral("rig.glb"));
    QVERIFY(window.document().isDirty());
    QVERIFY(asked->errors.isEmpty());
}

void TestDocument::guardDiscardOpensTheFile()
{
    auto [owner, asked] = makeWindowWithTestRig();
    MainWindow& window = *owner;
    editMapping(window.document());
    asked->unsavedAnswer = UnsavedEditsChoice::Discard;
    QVERIFY(window.openFileAndWait(m_tiny));
    QCOMPARE(asked->unsavedAsked.size(), 1);
    QCOMPARE(window.document().filePath(), m_tiny);
    QVERIFY(!window.document().isDirty());
}

void TestDocument::guardSaveExportsTheProfileThenOpens()
{
    auto [owner, asked] = makeWindowWithTestRig();
    MainWindow& window = *owner;
    editMapping(window.document());
    asked->unsavedAnswer = UnsavedEditsChoice::Save;
    asked->saveAnswer = m_dir.filePath(QStringLiteral("saved.mapping.json"));
    QVERIFY(window.openFileAndWait(m_tiny));
    QCOMPARE(window.document().filePath(), m_tiny);
    const Result<MappingProfile> profile = importMappingProfile(asked->saveAnswer.toStdString());
    QVERIFY2(profile.ok(), profile.ok() ? "" : profile.error().toString().c_str());
    bool found = false;
    for (const ProfileBone& bone : profile->bones)
        if (bone.name == "calf_l") {
            found = true;
            QCOMPARE(bone.type, std::optional(HumanoidBoneType::ToeLeft));
            QVERIFY(bone.setByHand);
        }
    QVERIFY(found);
}

void TestDocument::guardSaveCancelledKeepsEverything()
{
    auto [owner, asked] = makeWindowWithTestRig();
    MainWindow& window = *owner;
    editMapping(window.document());
    asked->unsavedAnswer = UnsavedEditsChoice::Save;
    asked->saveAnswer.clear(); // the user cancels the file dialog
    QVERIFY(!window.openFileAndWait(m_tiny));
    QCOMPARE(asked->saveTitles.size(), 1);
    QCOMPARE(window.document().filePath(), QStringLiteral("rig.glb"));
    QVERIFY(window.document().isDirty());
}

void TestDocument::guardSaveFailingKeepsEverything()
{
    auto [owner, asked] = makeWindowWithTestRig();
    MainWindow& window = *owner;
    editMapping(window.document());
    asked->unsavedAnswer = UnsavedEditsChoice::Save;
    asked->saveAnswer = m_dir.filePath(QStringLiteral("no/such/folder/x.json"));
    QVERIFY(!window.openFileAndWait(m_tiny));
    QCOMPARE(asked->errors.size(), 1);
    QVERIFY(asked->errors[0].contains(QStringLiteral("x.json")));
    QCOMPARE(window.document().filePath(), QStringLiteral("rig.glb"));
    QVERIFY(window.document().isDirty());
}

void TestDocument::uneditedMappingIsNotAskedAbout()
{
    auto [owner, asked] = makeWindowWithTestRig();
    MainWindow& window = *owner;
    editMapping(window.document());
    window.document().undoStack()->undo(); // back to the state as opened
    QVERIFY(window.openFileAndWait(m_tiny));
    QVERIFY(asked->unsavedAsked.isEmpty());
}

void TestDocument::closeIsGuarded()
{
    auto [owner, asked] = makeWindowWithTestRig();
    MainWindow& window = *owner;
    editMapping(window.document());
    asked->unsavedAnswer = UnsavedEditsChoice::Cancel;
    QVERIFY(!window.close());
    QCOMPARE(asked->unsavedAsked.size(), 1);
    asked->unsavedAnswer = UnsavedEditsChoice::Discard;
    QVERIFY(window.close());
    // The layout was saved on the accepted close.
    QVERIFY(QSettings().contains(QStringLiteral("window/state")));
}

void TestDocument::recentFilesRemembered()
{
    {
        MainWindow window(std::make_unique<test::FakeUserInteraction>());
        QVERIFY(window.openFileAndWait(m_tiny));
        // Saved by a writer thread, off the GUI thread.
        QTRY_COMPARE(QSettings().value(QStringLiteral("recentFiles")).toStringList().size(), 1);
        const QStringList recent = QSettings().value(QStringLiteral("recentFiles")).toStringList();
        QCOMPARE(QFileInfo(recent[0]).fileName(), QStringLiteral("tiny.gltf"));
        // Opening it again does not duplicate it; a failed open is not remembered.
        QVERIFY(window.openFileAndWait(m_tiny));
        QVERIFY(!window.openFileAndWait(m_dir.filePath(QStringLiteral("missing.glb"))));
    }
    // The window waits for its last write when it closes: the saved list is final.
    QCOMPARE(QSettings().value(QStringLiteral("recentFiles")).toStringList().size(), 1);
    // A new window starts from the saved list: opening another file puts it in front of the first.
    const QString second = m_dir.filePath(QStringLiteral("second.gltf"));
    QVERIFY(test::writeFile(second, kTinyGltf));
    {
        MainWindow next(std::make_unique<test::FakeUserInteraction>());
        QVERIFY(next.openFileAndWait(second));
    }
    const QStringList both = QSettings().value(QStringLiteral("recentFiles")).toStringList();
    QCOMPARE(both.size(), 2);
    QCOMPARE(QFileInfo(both[0]).fileName(), QStringLiteral("second.gltf"));
    QCOMPARE(QFileInfo(both[1]).fileName(), QStringLiteral("tiny.gltf"));
}

void TestDocument::malformedProfileIsReported()
{
    auto [owner, asked] = makeWindowWithTestRig();
    MainWindow& window = *owner;
    const QString bad = m_dir.filePath(QStringLiteral("bad.mapping.json"));
    QVERIFY(test::writeFile(bad, "{\"format\": \"rigscope-mapping-profile\", \"version\": 99}"));
    asked->openAnswer = bad;
    QVERIFY(!window.importMappingProfile());
    QCOMPARE(asked->errors.size(), 1);
    QVERIFY(asked->errors[0].contains(QStringLiteral("bad.mapping.json")));
    QCOMPARE(window.document().undoStack()->count(), 0);
}

void TestDocument::profileRoundTripThroughTheWindow()
{
    auto [owner, asked] = makeWindowWithTestRig();
    MainWindow& window = *owner;
    editMapping(window.document());
    asked->saveAnswer = m_dir.filePath(QStringLiteral("roundtrip.mapping.json"));
    QVERIFY(window.exportMappingProfile());
    QVERIFY(!window.document().isDirty());
    // A fresh mapping of the same rig takes the edit back from the profile, as one undo step.
    window.document().setCharacter(test::makeUiTestRig(), QStringLiteral("rig.glb"));
    QVERIFY(window.document().mapping().bones[10].type != std::optional(HumanoidBoneType::ToeLeft));
    asked->openAnswer = asked->saveAnswer;
    QVERIFY(window.importMappingProfile());
    QCOMPARE(window.document().mapping().bones[10].type, std::optional(HumanoidBoneType::ToeLeft));
    QCOMPARE(window.document().undoStack()->count(), 1);
    QVERIFY(asked->errors.isEmpty());
    // Cancelled dialogs do nothing.
    asked->openAnswer.clear();
    QVERIFY(!window.importMappingProfile());
    asked->saveAnswer.clear();
    QVERIFY(!window.exportMappingProfile());
    QCOMPARE(window.document().undoStack()->count(), 1);
}

void TestDocument::extrasWrittenIntoACopy()
{
    const QString sample = test::samplePath();
    if (!QFileInfo::exists(sample))
        QFAIL("the bundled sample is missing");
    auto fake = std::make_unique<test::FakeUserInteraction>();
    test::FakeUserInteraction* asked = fake.get();
    MainWindow window(std::move(fake));
    QVERIFY(window.openFileAndWait(sample));
    CharacterDocument& doc = window.document();
    QVERIFY(doc.jointCount() > 0);
    doc.undoStack()->push(new AssignBoneType(doc, doc.jointCount() - 1, HumanoidBoneType::ToeRight));
    // Never over the open file.
    asked->saveAnswer = sample;
    QVERIFY(!window.writeExtras());
    QCOMPARE(asked->errors.size(), 1);
    QVERIFY(doc.isDirty());
    asked->saveAnswer = m_dir.filePath(QStringLiteral("sample.mapped.glb"));
    QVERIFY(window.writeExtras());
    QVERIFY(!doc.isDirty());
    const Result<GltfDocument> written = readGltfDocument(asked->saveAnswer.toStdString());
    QVERIFY(written.ok());
    const auto extras = readMappingExtras(*written, doc.mapping().skin);
    QVERIFY2(extras.ok(), extras.ok() ? "" : extras.error().toString().c_str());
    QCOMPARE(extras->size(), std::size_t(doc.jointCount()));
    for (std::size_t j = 0; j < extras->size(); ++j)
        QCOMPARE((*extras)[j], doc.mapping().bones[j].type);
}

void TestDocument::openingRunsOffTheGuiThreadAndLatestWins()
{
    MainWindow window(std::make_unique<test::FakeUserInteraction>());
    QSignalSpy opened(&window, &MainWindow::fileOpened);
    QSignalSpy changed(&window.document(), &CharacterDocument::characterChanged);
    // openFile returns at once; the document changes only when the file has opened.
    QVERIFY(window.openFile(test::samplePath()));
    QVERIFY(!window.document().hasCharacter());
    // A second request supersedes the first, which is dropped whole.
    QVERIFY(window.openFile(m_tiny));
    QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 60000);
    QCOMPARE(opened.first().first().toString(), m_tiny);
    QCOMPARE(window.document().filePath(), m_tiny);
    QCOMPARE(changed.count(), 1);
    QTest::qWait(100);
    QCOMPARE(opened.count(), 1); // nothing of the sample arrives later
}

void TestDocument::cancelledOpenLeavesTheDocument()
{
    MainWindow window(std::make_unique<test::FakeUserInteraction>());
    QVERIFY(window.openFileAndWait(m_tiny));
    QSignalSpy failed(&window, &MainWindow::fileOpenFailed);
    QSignalSpy changed(&window.document(), &CharacterDocument::characterChanged);
    QVERIFY(window.openFile(test::samplePath()));
    window.cancelOpening();
    QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, 60000);
    QCOMPARE(changed.count(), 0);
    QCOMPARE(window.document().filePath(), m_tiny);
    QVERIFY(window.document().hasCharacter());
}

QTEST_MAIN(TestDocument)
#include "test_document.moc"
