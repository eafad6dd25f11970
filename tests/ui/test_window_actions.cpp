// The main window's actions: no key is bound twice (Qt then triggers neither and prints "Ambiguous
// shortcut overload"), Redo answers Ctrl+Y and Ctrl+Shift+Z, Space toggles playback every time whatever
// has the focus, the keyboard shortcuts list comes from the actions, Help > User Guide opens the README,
// and a mapping profile is previewed (answered through UserInteraction) before it is applied.

#include "tests/support/test_support.h"
#include "tests/ui/fake_user_interaction.h"
#include "tests/ui/ui_test_rig.h"
#include "tests/ui/ui_test_window.h"
#include "ui/animation/animation_controller.h"
#include "ui/commands/assign_bone_type.h"
#include "ui/dialogs/shortcuts_dialog.h"
#include "ui/document/character_document.h"
#include "ui/main_window.h"
#include "ui/panels/animation_panel.h"
#include "ui/panels/bone_mapping_panel.h"

#include <QAbstractButton>
#include <QAction>
#include <QMap>
#include <QPushButton>
#include <QShortcut>
#include <QStandardPaths>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeView>

#include <memory>
#include <utility>

using namespace rigscope;
using namespace rigscope::ui;

namespace {

using test::actionNamed;
using test::makeWindowWithTestRig;

// Window shortcuts only fire in the active window.
void showActive(QWidget& window)
{
    window.show();
    window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&window));
}

} // namespace

class TestWindowActions : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void noShortcutIsBoundTwice();
    void redoAnswersBothKeys();
    void spaceTogglesPlaybackEveryTime_data();
    void spaceTogglesPlaybackEveryTime();
    void shortcutListComesFromTheActions();
    void userGuideOpensTheReadme();
    void profileIsPreviewedBeforeItIsApplied();
};

void TestWindowActions::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("RigScopeTests"));
    QCoreApplication::setApplicationName(QStringLiteral("test_ui_window_actions"));
}

void TestWindowActions::noShortcutIsBoundTwice()
{
    auto [window, asked] = makeWindowWithTestRig();
    QMap<QString, QStringList> owners; // portable key text -> what binds it
    QSet<const QObject*> seen;
    auto add = [&](const QObject* owner, const QString& what, const QList<QKeySequence>& keys) {
        if (seen.contains(owner))
            return;
        seen.insert(owner);
        for (const QKeySequence& key : keys)
            if (!key.isEmpty())
                owners[key.toString(QKeySequence::PortableText)] << what;
    };
    for (const QAction* action : window->findChildren<QAction*>())
        if (!action->isSeparator())
            add(action, QStringLiteral("action '%1'").arg(action->text()), action->shortcuts());
    for (const QAbstractButton* button : window->findChildren<QAbstractButton*>())
        add(button, QStringLiteral("button '%1'").arg(button->text()), {button->shortcut()});
    for (const QShortcut* shortcut : window->findChildren<QShortcut*>())
        add(shortcut, QStringLiteral("shortcut"), shortcut->keys());
    QStringList duplicates;
    for (auto it = owners.cbegin(); it != owners.cend(); ++it)
        if (it.value().size() > 1)
            duplicates << it.key() + QStringLiteral(": ") + it.value().join(QStringLiteral(", "));
    QVERIFY2(duplicates.isEmpty(), qPrintable(duplicates.join(QLatin1Char('\n'))));
    // The check saw the window's keys (a broken collection would pass trivially).
    QVERIFY(owners.contains(QStringLiteral("Ctrl+Z")));
    QVERIFY(owners.contains(QStringLiteral("Space")));
    QVERIFY(owners.size() >= 6);
}

void TestWindowActions::redoAnswersBothKeys()
{
    auto [window, asked] = makeWindowWithTestRig();
    showActive(*window);
    CharacterDocument& document = window->document();
    document.undoStack()->push(new AssignBoneType(document, 11, HumanoidBoneType::ToeLeft));
    QWidget* focus = window->boneMappingPanel()->treeView();
    focus->setFocus();
    QTest::keyClick(focus, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(document.undoStack()->index(), 0);
    QTest::keyClick(focus, Qt::Key_Y, Qt::ControlModifier);
    QCOMPARE(document.undoStack()->index(), 1);
    document.undoStack()->undo();
    QTest::keyClick(focus, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(document.undoStack()->index(), 1);
}

void TestWindowActions::spaceTogglesPlaybackEveryTime_data()
{
    QTest::addColumn<QString>("focus");
    QTest::newRow("play button") << QStringLiteral("play");
    QTest::newRow("clip list") << QStringLiteral("clips");
    QTest::newRow("bone tree") << QStringLiteral("tree");
}

void TestWindowActions::spaceTogglesPlaybackEveryTime()
{
    QFETCH(QString, focus);
    auto [window, asked] = makeWindowWithTestRig();
    showActive(*window);
    AnimationController& animation = window->animation();
    animation.setClip(0);
    QWidget* target = window->boneMappingPanel()->treeView();
    if (focus == QLatin1String("play"))
        target = window->animationPanel()->playButton();
    else if (focus == QLatin1String("clips"))
        target = window->animationPanel()->clipView();
    target->setFocus();
    // The issue: Space worked once, then never again. Four presses, four toggles.
    for (int press = 0; press < 4; ++press) {
        const bool before = animation.isPlaying();
        QTest::keyClick(target, Qt::Key_Space);
        // A button's shortcut clicks after a short animation, hence the wait.
        QTRY_VERIFY2_WITH_TIMEOUT(animation.isPlaying() != before,
                                  qPrintable(QStringLiteral("press %1").arg(press + 1)), 1000);
        QTest::qWait(150); // nothing toggles it back (a key bound twice would)
        QVERIFY2(animation.isPlaying() != before, qPrintable(QStringLiteral("press %1, later").arg(press + 1)));
    }
    animation.pause();
}

void TestWindowActions::shortcutListComesFromTheActions()
{
    auto [window, asked] = makeWindowWithTestRig();
    const QList<ShortcutEntry> entries = collectShortcuts(*window);
    QMap<QString, QString> keys;
    for (const ShortcutEntry& entry : entries)
        keys.insert(entry.action, entry.keys);
    QVERIFY(keys.value(QStringLiteral("Play / Pause"))
                .contains(QKeySequence(Qt::Key_Space).toString(QKeySequence::NativeText)));
    QVERIFY(keys.value(QStringLiteral("Undo"))
                .contains(QKeySequence(QKeySequence::Undo).toString(QKeySequence::NativeText)));
    QVERIFY(keys.contains(QStringLiteral("Quit")));
    for (const ShortcutEntry& entry : entries)
        QVERIFY2(!entry.keys.isEmpty(), qPrintable(entry.action));
    ShortcutsDialog dialog(entries);
    QCOMPARE(dialog.table()->rowCount(), int(entries.size()));
}

void TestWindowActions::userGuideOpensTheReadme()
{
    auto [window, asked] = makeWindowWithTestRig();
    QAction* guide = actionNamed(*window, QStringLiteral("User Guide"));
    QVERIFY(guide);
    guide->trigger();
    // The build's source tree has the README (a test binary has none next to it).
    QCOMPARE(asked->opened.size(), 1);
    QVERIFY(asked->opened.first().endsWith(QLatin1String("README.md")));
    asked->openFileAnswer = false;
    guide->trigger();
    QCOMPARE(asked->messages.size(), 1); // nothing could open it: said so
    QVERIFY(actionNamed(*window, QStringLiteral("Keyboard Shortcuts")));
}

void TestWindowActions::profileIsPreviewedBeforeItIsApplied()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    auto [window, asked] = makeWindowWithTestRig();
    CharacterDocument& document = window->document();
    document.undoStack()->push(new AssignBoneType(document, 10, HumanoidBoneType::ToeLeft));
    asked->saveAnswer = dir.filePath(QStringLiteral("rig.mapping.json"));
    QVERIFY(window->exportMappingProfile());
    document.setCharacter(test::makeUiTestRig(), QStringLiteral("rig.glb"));
    const BoneMapping fresh = document.mapping();

    // Cancelled in the preview: nothing applied, no undo step.
    asked->openAnswer = asked->saveAnswer;
    asked->applyProfileAnswer = false;
    QVERIFY(!window->importMappingProfile());
    QCOMPARE(asked->previews.size(), std::size_t(1));
    QCOMPARE(document.undoStack()->count(), 0);
    QCOMPARE(document.mapping().bones[10].type, fresh.bones[10].type);
    const ProfilePreview& preview = asked->previews.front();
    QCOMPARE(preview.profileName, QStringLiteral("rig.mapping.json"));
    QVERIFY(preview.sameRig);
    QCOMPARE(preview.applied.size(), document.jointCount()); // the profile has every joint of this rig
    QVERIFY(preview.applied.contains(QStringLiteral("calf_l ← toe-left (exact match)")));
    QVERIFY(preview.unmatched.isEmpty());
    QVERIFY(preview.uncovered.isEmpty());

    // Applied: one undo step, undone exactly.
    asked->applyProfileAnswer = true;
    QVERIFY(window->importMappingProfile());
    QCOMPARE(asked->previews.size(), std::size_t(2));
    QCOMPARE(document.undoStack()->count(), 1);
    QCOMPARE(document.mapping().bones[10].type, std::optional(HumanoidBoneType::ToeLeft));
    document.undoStack()->undo();
    QCOMPARE(document.mapping().bones[10].type, fresh.bones[10].type);

    // A profile of another rig: its unknown entries are listed, the joints it misses too.
    Character other = test::makeUiTestRig();
    other.nodes[12].name = "foot_left_renamed";
    document.setCharacter(other, QStringLiteral("other.glb"));
    QVERIFY(window->importMappingProfile());
    const ProfilePreview& second = asked->previews.back();
    QVERIFY(!second.sameRig);
    QCOMPARE(second.unmatched, QStringList{QStringLiteral("foot_l")});
    QCOMPARE(second.uncovered, QStringList{QStringLiteral("foot_left_renamed")});
}

QTEST_MAIN(TestWindowActions)
#include "test_window_actions.moc"
