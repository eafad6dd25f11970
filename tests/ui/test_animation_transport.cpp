// The animation transport: , and . step exactly one frame (pausing playback, clamped at both ends), the
// speed combo scales playback, the frame label reads "frame N / M at R fps" with the rate's origin in its
// tooltip, the timeline's key ticks are the selected bone's keys (else the clip's), placed where the handle
// goes, and the timeline keeps its minimum width in a narrow dock.

#include "tests/ui/fake_user_interaction.h"
#include "tests/ui/ui_test_rig.h"
#include "ui/animation/animation_controller.h"
#include "ui/document/character_document.h"
#include "ui/main_window.h"
#include "ui/panels/animation_panel.h"
#include "ui/widgets/key_tick_slider.h"

#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QStandardPaths>
#include <QTableView>
#include <QTest>

#include <memory>

using namespace rigscope;
using namespace rigscope::ui;

namespace {

// The UI test rig with a second clip baked at 30 fps: 49 keys over 1.6 s (frames 0..48) on spine_02
// (node 3), and a sparse channel (three keys) on the head (node 5).
Character rigWith30FpsClip()
{
    Character c = test::makeUiTestRig();
    Clip clip;
    clip.name = "baked";
    Channel spine;
    spine.targetNode = 3;
    spine.path = AnimationPath::Rotation;
    spine.components = 4;
    std::vector<float> times, values;
    for (int k = 0; k <= 48; ++k) {
        times.push_back(float(k) / 30.0f);
        const glm::quat q = glm::angleAxis(0.02f * float(k), glm::vec3(0, 0, 1));
        values.insert(values.end(), {q.x, q.y, q.z, q.w});
    }
    spine.times = times;
    spine.values = values;
    Channel head;
    head.targetNode = 5;
    head.path = AnimationPath::Translation;
    head.components = 3;
    head.times = {0.0f, 0.5f, 1.6f};
    head.values = {0, 0.1f, 0, 0, 0.12f, 0, 0, 0.1f, 0};
    clip.channels = {spine, head};
    c.clips.push_back(clip);
    return c;
}

struct Window {
    MainWindow window{std::make_unique<test::FakeUserInteraction>()};
    AnimationController& animation() { return window.animation(); }
    AnimationPanel& panel() { return *window.animationPanel(); }
    Window()
    {
        window.document().setCharacter(rigWith30FpsClip(), QStringLiteral("rig.glb"));
        window.resize(1000, 700);
        window.show();
        window.activateWindow();
    }
};

} // namespace

class TestAnimationTransport : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void frameRateAndLabel();
    void stepMovesExactlyOneFrame_data();
    void stepMovesExactlyOneFrame();
    void stepClampsAtBothEnds();
    void keysStepThroughTheWindow();
    void speedScalesPlayback();
    void keyTicksFollowTheSelection();
    void timelineKeepsItsMinimumWidth();
};

void TestAnimationTransport::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("RigScopeTests"));
    QCoreApplication::setApplicationName(QStringLiteral("test_ui_animation_transport"));
}

void TestAnimationTransport::frameRateAndLabel()
{
    Window w;
    w.animation().setClip(1);
    QVERIFY(w.animation().frameRate().derived);
    QCOMPARE(w.animation().frameRate().fps, 30.0);
    QCOMPARE(w.animation().lastFrame(), 48);
    w.animation().setTime(0.4f);
    QCOMPARE(w.panel().frameLabel()->text(), QStringLiteral("frame 12 / 48 at 30 fps"));
    QVERIFY(w.panel().frameLabel()->toolTip().contains(QStringLiteral("spacing of the clip's keys")));
    // The rig's own clip has two keys a second apart: 1 fps, from the keys too.
    w.animation().setClip(0);
    QCOMPARE(w.animation().frameRate().fps, 1.0);
    QVERIFY(w.panel().frameLabel()->text().startsWith(QStringLiteral("frame 0 / ")));
    w.animation().setClip(-1);
    QVERIFY(w.panel().frameLabel()->text().isEmpty());
}

void TestAnimationTransport::stepMovesExactlyOneFrame_data()
{
    QTest::addColumn<float>("start");
    QTest::addColumn<int>("frames");
    QTest::addColumn<int>("expected");
    QTest::newRow("forward from a frame") << 0.4f << 1 << 13;
    QTest::newRow("back from a frame") << 0.4f << -1 << 11;
    QTest::newRow("forward from between frames (nearest is 12)") << 0.41f << 1 << 13;
    QTest::newRow("back from between frames") << 0.41f << -1 << 11;
}

void TestAnimationTransport::stepMovesExactlyOneFrame()
{
    QFETCH(float, start);
    QFETCH(int, frames);
    QFETCH(int, expected);
    Window w;
    w.animation().setClip(1);
    w.animation().setTime(start);
    w.animation().play();
    QVERIFY(w.animation().isPlaying());
    w.animation().stepFrames(frames);
    QVERIFY(!w.animation().isPlaying());
    QCOMPARE(w.animation().currentFrame(), expected);
    QCOMPARE(w.animation().time(), float(double(expected) / 30.0));
}

void TestAnimationTransport::stepClampsAtBothEnds()
{
    Window w;
    w.animation().setClip(1);
    w.animation().stepFrames(-1);
    QCOMPARE(w.animation().currentFrame(), 0);
    QCOMPARE(w.animation().time(), 0.0f);
    w.animation().setTime(w.animation().duration());
    QCOMPARE(w.animation().currentFrame(), 48);
    w.animation().stepFrames(1); // looping is on: stepping still stops at the end
    QCOMPARE(w.animation().currentFrame(), 48);
    QVERIFY(w.animation().time() <= w.animation().duration());
    w.animation().stepFrames(-1);
    QCOMPARE(w.animation().currentFrame(), 47);
}

void TestAnimationTransport::keysStepThroughTheWindow()
{
    Window w;
    QVERIFY(QTest::qWaitForWindowActive(&w.window));
    w.animation().setClip(1);
    w.animation().setTime(1.0f); // frame 30
    QWidget* focus = w.panel().clipView();
    focus->setFocus();
    QTest::keyClick(focus, Qt::Key_Period);
    QCOMPARE(w.animation().currentFrame(), 31);
    QTest::keyClick(focus, Qt::Key_Comma);
    QTest::keyClick(focus, Qt::Key_Comma);
    QCOMPARE(w.animation().currentFrame(), 29);
}

void TestAnimationTransport::speedScalesPlayback()
{
    Window w;
    w.animation().setClip(1);
    QComboBox* speed = w.panel().speedBox();
    QCOMPARE(speed->count(), 4);
    QCOMPARE(speed->currentText(), QStringLiteral("1x"));
    QStringList items;
    for (int i = 0; i < speed->count(); ++i)
        items << speed->itemText(i);
    QCOMPARE(items, QStringList(
                        {QStringLiteral("0.25x"), QStringLiteral("0.5x"), QStringLiteral("1x"), QStringLiteral("2x")}));
    speed->setCurrentIndex(0);
    QCOMPARE(w.animation().speed(), 0.25);
    // A tick advances the clip by the real time passed times the speed.
    w.animation().setLooping(false);
    w.animation().advancePlayback(0.4f);
    QCOMPARE(w.animation().time(), 0.1f);
    speed->setCurrentIndex(3);
    QCOMPARE(w.animation().speed(), 2.0);
    w.animation().setTime(0.0f);
    w.animation().advancePlayback(0.25f);
    QCOMPARE(w.animation().time(), 0.5f);
    // Really playing at a quarter speed never runs ahead of a quarter of the real time (the machine may be
    // busy, so only this bound is checked; the ticks may lag behind it).
    speed->setCurrentIndex(0);
    w.animation().setTime(0.0f);
    QElapsedTimer clock;
    clock.start();
    w.animation().play();
    QTRY_VERIFY_WITH_TIMEOUT(w.animation().time() > 0.0f, 10000);
    QTest::qWait(200);
    const double played = double(w.animation().time());
    const double wall = double(clock.elapsed()) / 1000.0;
    w.animation().pause();
    QVERIFY2(played <= 0.25 * wall + 0.005, qPrintable(QStringLiteral("%1 s in %2 s").arg(played).arg(wall)));
    // Invalid speeds are ignored; the controller's speed shows in the combo.
    w.animation().setSpeed(0.0);
    w.animation().setSpeed(-1.0);
    QCOMPARE(w.animation().speed(), 0.25);
    w.animation().setSpeed(0.5);
    QCOMPARE(speed->currentText(), QStringLiteral("0.5x"));
}

void TestAnimationTransport::keyTicksFollowTheSelection()
{
    Window w;
    w.animation().setClip(1);
    KeyTickSlider* timeline = w.panel().timeline();
    // The clip's union: the 49 spine keys (the head's 0, 0.5 and 1.6 s are frames 0, 15 and 48 among them).
    QCOMPARE(timeline->keyFractions().size(), std::size_t(49));
    w.window.document().setSelectedJoint(4); // head (node 5): its three keys
    QCOMPARE(timeline->keyFractions(), std::vector<float>({0.0f, 0.5f / 1.6f, 1.0f}));
    w.window.document().setSelectedJoint(8); // the hand has no keys in this clip: the clip's again
    QCOMPARE(timeline->keyFractions().size(), std::size_t(49));
    // A tick is drawn where the handle goes for that time.
    timeline->setValue(timeline->maximum());
    const int end = timeline->positionOfValue(timeline->maximum());
    const int start = timeline->positionOfValue(timeline->minimum());
    QVERIFY(end > start);
    QVERIFY(std::abs(timeline->positionOfValue(timeline->maximum() / 2) - (start + end) / 2) <= 1);
    // The rest pose has no ticks.
    w.animation().setClip(-1);
    QVERIFY(timeline->keyFractions().empty());
}

void TestAnimationTransport::timelineKeepsItsMinimumWidth()
{
    Window w;
    QVERIFY(QTest::qWaitForWindowExposed(&w.window));
    auto* dock = qobject_cast<QDockWidget*>(w.panel().parentWidget());
    QVERIFY(dock);
    w.window.resizeDocks({dock}, {120}, Qt::Horizontal);
    dock->setFloating(true);
    dock->resize(200, 200);
    QTest::qWait(50);
    QVERIFY2(w.panel().timeline()->width() >= KeyTickSlider::kMinimumWidth,
             qPrintable(QString::number(w.panel().timeline()->width())));
}

QTEST_MAIN(TestAnimationTransport)
#include "test_animation_transport.moc"
