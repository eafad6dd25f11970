// The viewport's views and overlays through the window: F frames the selected bone and Home the whole
// character, the view-angle and Orthographic actions set the camera, helper bones (core's classification)
// are dimmed or hidden, the legend names what is drawn (the heat ramp only with a selection) and is painted,
// and the frame-rate counter counts real paints ("— fps" when idle).

#include "tests/ui/fake_user_interaction.h"
#include "tests/ui/ui_test_rig.h"
#include "tests/ui/ui_test_window.h"
#include "ui/animation/animation_controller.h"
#include "ui/document/character_document.h"
#include "ui/dialogs/shortcuts_dialog.h"
#include "ui/main_window.h"
#include "ui/viewport/frame_rate_counter.h"
#include "ui/viewport/viewport_widget.h"

#include <QAction>
#include <QCheckBox>
#include <QImage>
#include <QStandardPaths>
#include <QTest>

#include <memory>

using namespace rigscope;
using namespace rigscope::ui;

namespace {

using test::actionNamed;

// The UI test rig with an unweighted IK target for the left hand, parented to the armature's first joint
// (the pelvis) 1.2 units in front of it: a helper bone.
Character rigWithIkTarget(int* ikNode)
{
    Character c = test::makeUiTestRig();
    Node target;
    target.name = "ik_hand_l";
    target.parent = 1;
    target.rest.translation = glm::vec3(0.4f, 0.3f, 1.2f);
    c.nodes.push_back(target);
    *ikNode = int(c.nodes.size()) - 1;
    c.nodes[1].children.push_back(*ikNode);
    c.skins[0].joints.push_back(*ikNode);
    c.skins[0].inverseBindMatrices.push_back(
        glm::inverse(glm::translate(glm::mat4(1.0f), glm::vec3(0.4f, 1.3f, 1.2f))));
    return c;
}

bool showAndWait(MainWindow& window)
{
    window.resize(1000, 700);
    window.show();
    window.activateWindow();
    return QTest::qWaitForWindowActive(&window) && window.animation().waitForFrame();
}

bool hasEntry(const LegendContent& content, const QString& label)
{
    for (const LegendEntry& entry : content.entries)
        if (entry.label == label)
            return true;
    return false;
}

int differingPixels(const QImage& a, const QImage& b, const QRect& region)
{
    int count = 0;
    for (int y = region.top(); y <= region.bottom(); ++y)
        for (int x = region.left(); x <= region.right(); ++x)
            count += a.pixel(x, y) != b.pixel(x, y);
    return count;
}

} // namespace

class TestViewportViews : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void fFramesTheSelectedBoneAndHomeTheCharacter();
    void viewAngleActionsSetTheCamera_data();
    void viewAngleActionsSetTheCamera();
    void orthographicToggleAndPerspective();
    void helperBonesAreClassifiedAndCanBeHidden();
    void legendNamesWhatIsDrawn();
    void frameRateCountsRealPaints();
    void frameRateCounterWindow();
    void newKeysAreListedInTheShortcutsPage_data();
    void newKeysAreListedInTheShortcutsPage();
    void boundsToggleAgreesEverywhere();
};

void TestViewportViews::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("RigScopeTests"));
    QCoreApplication::setApplicationName(QStringLiteral("test_ui_viewport_views"));
}

void TestViewportViews::fFramesTheSelectedBoneAndHomeTheCharacter()
{
    MainWindow window(std::make_unique<test::FakeUserInteraction>());
    window.document().setCharacter(test::makeUiTestRig(), QStringLiteral("rig.glb"));
    QVERIFY(showAndWait(window));
    ViewportWidget* viewport = window.viewport();
    viewport->setFocus();
    QTest::keyClick(viewport, Qt::Key_Home);
    const float wholeDistance = viewport->camera().distance();
    const glm::vec3 wholeTarget = viewport->camera().target();

    // F without a selection frames the whole character too.
    viewport->camera().zoom(5.0f);
    QTest::keyClick(viewport, Qt::Key_F);
    QCOMPARE(viewport->camera().distance(), wholeDistance);

    // The left hand (joint 8, node 9, at x = 0.73, y = 1.55): a small box around it.
    window.document().setSelectedJoint(8);
    QTest::keyClick(viewport, Qt::Key_F);
    QVERIFY2(viewport->camera().distance() < 0.5f * wholeDistance,
             qPrintable(QStringLiteral("%1 vs %2").arg(viewport->camera().distance()).arg(wholeDistance)));
    const glm::vec3 hand(0.73f, 1.55f, 0.0f);
    QVERIFY(glm::length(viewport->camera().target() - hand) < 0.2f);

    QTest::keyClick(viewport, Qt::Key_Home);
    QCOMPARE(viewport->camera().distance(), wholeDistance);
    QCOMPARE(viewport->camera().target(), wholeTarget);
}

void TestViewportViews::viewAngleActionsSetTheCamera_data()
{
    QTest::addColumn<QString>("action");
    QTest::addColumn<int>("key");
    QTest::addColumn<float>("yaw");
    QTest::addColumn<float>("pitch");
    QTest::newRow("front") << QStringLiteral("Front View") << int(Qt::Key_1) << 0.0f << 0.0f;
    QTest::newRow("side") << QStringLiteral("Side View") << int(Qt::Key_3) << glm::half_pi<float>() << 0.0f;
    QTest::newRow("top") << QStringLiteral("Top View") << int(Qt::Key_7) << 0.0f << glm::half_pi<float>();
    QTest::newRow("perspective") << QStringLiteral("Perspective View") << int(Qt::Key_0) << OrbitCamera().yaw()
                                 << OrbitCamera().pitch();
}

void TestViewportViews::viewAngleActionsSetTheCamera()
{
    QFETCH(QString, action);
    QFETCH(int, key);
    QFETCH(float, yaw);
    QFETCH(float, pitch);
    MainWindow window(std::make_unique<test::FakeUserInteraction>());
    window.document().setCharacter(test::makeUiTestRig(), QStringLiteral("rig.glb"));
    QVERIFY(showAndWait(window));
    ViewportWidget* viewport = window.viewport();
    QAction* menuAction = actionNamed(window, action);
    QVERIFY(menuAction);
    QCOMPARE(menuAction->shortcut(), QKeySequence(key));
    // By the key, with the viewport focused; then by the menu action after orbiting away.
    viewport->setFocus();
    viewport->camera().orbit(40.0f, 30.0f);
    QTest::keyClick(viewport, Qt::Key(key));
    QCOMPARE(viewport->camera().yaw(), yaw);
    QCOMPARE(viewport->camera().pitch(), pitch);
    viewport->camera().orbit(40.0f, 30.0f);
    menuAction->trigger();
    QCOMPARE(viewport->camera().yaw(), yaw);
    QCOMPARE(viewport->camera().pitch(), pitch);
}

void TestViewportViews::orthographicToggleAndPerspective()
{
    MainWindow window(std::make_unique<test::FakeUserInteraction>());
    window.document().setCharacter(test::makeUiTestRig(), QStringLiteral("rig.glb"));
    QVERIFY(showAndWait(window));
    ViewportWidget* viewport = window.viewport();
    QAction* orthographic = actionNamed(window, QStringLiteral("Orthographic"));
    QVERIFY(orthographic && orthographic->isCheckable() && !orthographic->isChecked());
    const QImage perspectiveImage = viewport->grabFramebuffer();
    viewport->setFocus();
    QTest::keyClick(viewport, Qt::Key_5);
    QVERIFY(orthographic->isChecked());
    QVERIFY(viewport->isOrthographic());
    QCOMPARE(viewport->camera().projection(), OrbitCamera::Projection::Orthographic);
    const QImage orthographicImage = viewport->grabFramebuffer();
    QVERIFY(differingPixels(perspectiveImage, orthographicImage, orthographicImage.rect()) > 100);
    // Perspective View returns to the default angle and the perspective projection.
    actionNamed(window, QStringLiteral("Perspective View"))->trigger();
    QVERIFY(!viewport->isOrthographic());
    QVERIFY(!orthographic->isChecked());
}

void TestViewportViews::helperBonesAreClassifiedAndCanBeHidden()
{
    MainWindow window(std::make_unique<test::FakeUserInteraction>());
    int ikNode = -1;
    window.document().setCharacter(rigWithIkTarget(&ikNode), QStringLiteral("rig.glb"));
    QVERIFY(showAndWait(window));
    ViewportWidget* viewport = window.viewport();
    const QImage dimmed = viewport->grabFramebuffer();
    QCOMPARE(int(viewport->helperJoints().size()), int(window.document().character().nodes.size()));
    QCOMPARE(int(viewport->helperJoints()[std::size_t(ikNode)]), 1);
    QCOMPARE(int(viewport->helperJoints()[9]), 0); // the hand
    QVERIFY(hasEntry(viewport->legendContent(), QStringLiteral("Helper bone (IK target, pole)")));

    QAction* show = actionNamed(window, QStringLiteral("Show Helper Bones"));
    QVERIFY(show && show->isChecked());
    show->trigger();
    QVERIFY(!viewport->areHelperBonesVisible());
    QVERIFY(!hasEntry(viewport->legendContent(), QStringLiteral("Helper bone (IK target, pole)")));
    const QImage hidden = viewport->grabFramebuffer();
    QVERIFY(differingPixels(dimmed, hidden, hidden.rect()) > 20); // the helper's segment and dot are gone
}

void TestViewportViews::legendNamesWhatIsDrawn()
{
    MainWindow window(std::make_unique<test::FakeUserInteraction>());
    window.document().setCharacter(test::makeUiTestRig(), QStringLiteral("rig.glb"));
    QVERIFY(showAndWait(window));
    ViewportWidget* viewport = window.viewport();
    LegendContent content = viewport->legendContent();
    for (const char* label : {"Skeleton", "Bind-pose box", "Live box (this frame)", "Live exact sphere"})
        QVERIFY2(hasEntry(content, QString::fromLatin1(label)), label);
    QVERIFY(!hasEntry(content, QStringLiteral("Selected bone")));
    QVERIFY(!content.heatRamp);
    window.document().setSelectedJoint(2);
    content = viewport->legendContent();
    QVERIFY(hasEntry(content, QStringLiteral("Selected bone")));
    QVERIFY(content.heatRamp);
    QCOMPARE(content.rampTo, QColor::fromRgbF(ViewportWidget::kTintColor.r, ViewportWidget::kTintColor.g,
                                              ViewportWidget::kTintColor.b));
    viewport->setBoundsVisible(false);
    QVERIFY(!hasEntry(viewport->legendContent(), QStringLiteral("Bind-pose box")));
    viewport->setBoundsVisible(true);

    // It is painted in the bottom-left corner, and View > Show Legend removes it.
    const QImage with = viewport->grabFramebuffer();
    QAction* show = actionNamed(window, QStringLiteral("Show Legend"));
    QVERIFY(show && show->isChecked());
    show->trigger();
    const QImage without = viewport->grabFramebuffer();
    const QRect corner(0, with.height() * 2 / 3, with.width() / 3, with.height() / 3);
    QVERIFY(differingPixels(with, without, corner) > 500);
}

void TestViewportViews::frameRateCountsRealPaints()
{
    MainWindow window(std::make_unique<test::FakeUserInteraction>());
    window.document().setCharacter(test::makeUiTestRig(), QStringLiteral("rig.glb"));
    QVERIFY(showAndWait(window));
    ViewportWidget* viewport = window.viewport();
    const int before = viewport->paintCount();
    for (int i = 0; i < 5; ++i) {
        viewport->update();
        QTest::qWait(30);
    }
    const int painted = viewport->paintCount() - before;
    QVERIFY(painted >= 2);
    QVERIFY(viewport->framesPaintedInLastSecond() >= painted);
    // Idle for over a second: no rate.
    QTest::qWait(1100);
    QCOMPARE(viewport->framesPaintedInLastSecond(), 0);
}

void TestViewportViews::frameRateCounterWindow()
{
    FrameRateCounter counter;
    QCOMPARE(counter.framesInLastSecond(5000), 0);
    for (int i = 0; i < 30; ++i)
        counter.framePainted(10000 + i * 33); // 30 paints over 1 s
    QCOMPARE(counter.framesInLastSecond(10000 + 29 * 33), 30);
    QCOMPARE(counter.framesInLastSecond(10000 + 29 * 33 + 500), 16); // the paints after 10.457 s: 14..29
    QCOMPARE(counter.framesInLastSecond(12000), 0);
    QCOMPARE(FrameRateCounter::format(0), QStringLiteral("— fps"));
    QCOMPARE(FrameRateCounter::format(1), QStringLiteral("— fps"));
    QCOMPARE(FrameRateCounter::format(60), QStringLiteral("60 fps"));
    // More paints than the ring holds report the ring's size, never a wrapped count.
    FrameRateCounter fast;
    for (int i = 0; i < FrameRateCounter::kCapacity + 100; ++i)
        fast.framePainted(20000 + i / 2);
    QCOMPARE(fast.framesInLastSecond(20000 + (FrameRateCounter::kCapacity + 100) / 2), FrameRateCounter::kCapacity);
}

void TestViewportViews::newKeysAreListedInTheShortcutsPage_data()
{
    QTest::addColumn<QString>("action");
    QTest::addColumn<QString>("keys");
    QTest::newRow("frame selection") << QStringLiteral("Frame Selection")
                                     << QKeySequence(Qt::Key_F).toString(QKeySequence::NativeText);
    QTest::newRow("frame all") << QStringLiteral("Frame All")
                               << QKeySequence(Qt::Key_Home).toString(QKeySequence::NativeText);
    QTest::newRow("front") << QStringLiteral("Front View") << QStringLiteral("1");
    QTest::newRow("orthographic") << QStringLiteral("Orthographic") << QStringLiteral("5");
    QTest::newRow("next frame") << QStringLiteral("Next Frame") << QStringLiteral(".");
    QTest::newRow("previous frame") << QStringLiteral("Previous Frame") << QStringLiteral(",");
    QTest::newRow("reload") << QStringLiteral("Reload")
                            << QKeySequence(Qt::CTRL | Qt::Key_R).toString(QKeySequence::NativeText);
}

void TestViewportViews::newKeysAreListedInTheShortcutsPage()
{
    QFETCH(QString, action);
    QFETCH(QString, keys);
    MainWindow window(std::make_unique<test::FakeUserInteraction>());
    bool found = false;
    for (const ShortcutEntry& entry : collectShortcuts(window))
        if (entry.action == action) {
            QCOMPARE(entry.keys, keys);
            found = true;
        }
    QVERIFY2(found, qPrintable(action));
}

void TestViewportViews::boundsToggleAgreesEverywhere()
{
    // View > Show Bounds and the Bounds panel's check box are one setting: changing either shows in both.
    MainWindow window(std::make_unique<test::FakeUserInteraction>());
    QAction* action = test::actionNamed(window, QStringLiteral("Show Bounds"));
    QVERIFY(action);
    QCheckBox* box = nullptr;
    for (QCheckBox* candidate : window.findChildren<QCheckBox*>())
        if (candidate->text() == QStringLiteral("Show bounds in the viewport"))
            box = candidate;
    QVERIFY(box);
    QVERIFY(action->isChecked() && box->isChecked() && window.viewport()->isBoundsVisible());
    box->setChecked(false);
    QVERIFY(!action->isChecked());
    QVERIFY(!window.viewport()->isBoundsVisible());
    action->setChecked(true);
    QVERIFY(box->isChecked());
    QVERIFY(window.viewport()->isBoundsVisible());
    action->trigger(); // the menu's own toggle
    QVERIFY(!box->isChecked());
    QVERIFY(!window.viewport()->isBoundsVisible());
}

QTEST_MAIN(TestViewportViews)
#include "test_viewport_views.moc"
