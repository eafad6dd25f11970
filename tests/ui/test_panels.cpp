// Panels and the animation controller: selection synced between the joint tree and the document, the
// algorithm combo re-mapping as one undo step, playback (clip, time, looping), the sample locator, and the
// keyframe reduction panel on the bundled sample.

#include "tests/support/test_support.h"
#include "tests/ui/fake_user_interaction.h"
#include "tests/ui/ui_test_rig.h"
#include "ui/animation/animation_controller.h"
#include "ui/document/character_document.h"
#include "ui/models/bone_filter_model.h"
#include "ui/models/bone_mapping_model.h"
#include "ui/models/optimize_stats_model.h"
#include "ui/panels/animation_panel.h"
#include "ui/panels/bone_mapping_panel.h"
#include "ui/panels/optimize_panel.h"

#include <QAbstractItemModelTester>
#include <QComboBox>
#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>
#include <QTreeView>
#include <QtTest>

using namespace rigscope;
using namespace rigscope::ui;

class TestPanels : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void treeSelectionIsTheDocumentsSelection();
    void algorithmComboRemaps();
    void controllerPlaysAClip();
    void scrubbingCoalesces();
    void controllerRefusesBadInput();
    void animationPanelScrubs();
    void optimizePanelOnTheSample();
};

void TestPanels::treeSelectionIsTheDocumentsSelection()
{
    CharacterDocument doc;
    BoneMappingPanel panel(doc);
    doc.setCharacter(test::makeUiTestRig(), QStringLiteral("rig.glb"));
    QSignalSpy selected(&doc, &CharacterDocument::selectedJointChanged);
    // Tree -> document
    // The tree shows the filter proxy: its indexes are the proxy's.
    panel.treeView()->setCurrentIndex(panel.filterModel()->mapFromSource(panel.model()->indexOfJoint(7)));
    QCOMPARE(doc.selectedJoint(), 7);
    QCOMPARE(selected.count(), 1);
    // Document -> tree
    doc.setSelectedJoint(4);
    QCOMPARE(panel.treeView()->currentIndex().data(BoneMappingModel::JointRole).toInt(), 4);
    // Out of range clears the selection.
    doc.setSelectedJoint(99);
    QCOMPARE(doc.selectedJoint(), -1);
    doc.setSelectedJoint(-5);
    QCOMPARE(doc.selectedJoint(), -1);
}

void TestPanels::algorithmComboRemaps()
{
    CharacterDocument doc;
    BoneMappingPanel panel(doc);
    doc.setCharacter(test::makeUiTestRig(), QStringLiteral("rig.glb"));
    QComboBox* box = panel.algorithmBox();
    QCOMPARE(box->currentData().toInt(), int(MappingAlgorithm::Smart));
    const int meep = box->findData(int(MappingAlgorithm::Meep));
    box->setCurrentIndex(meep);
    Q_EMIT box->activated(meep);
    // The mapper runs on a worker: nothing changes until its result arrives, and the box waits for it.
    QVERIFY(panel.isRemapping());
    QVERIFY(!box->isEnabled());
    QCOMPARE(doc.undoStack()->count(), 0);
    QTRY_VERIFY(!panel.isRemapping());
    QVERIFY(box->isEnabled());
    QCOMPARE(doc.undoStack()->count(), 1);
    QCOMPARE(doc.mapping().algorithm, MappingAlgorithm::Meep);
    // Undo puts the combo back.
    doc.undoStack()->undo();
    QCOMPARE(doc.mapping().algorithm, MappingAlgorithm::Smart);
    QCOMPARE(box->currentData().toInt(), int(MappingAlgorithm::Smart));
    // Choosing the current algorithm is not an edit.
    Q_EMIT box->activated(box->currentIndex());
    QVERIFY(!panel.isRemapping());
    QCOMPARE(doc.undoStack()->index(), 0);
    // A result that arrives after another character replaced the mapped one is dropped.
    box->setCurrentIndex(meep);
    Q_EMIT box->activated(meep);
    doc.setCharacter(test::makeUiTestRig(), QStringLiteral("other.glb"));
    QTRY_VERIFY(!panel.isRemapping());
    QCOMPARE(doc.undoStack()->count(), 0);
    QCOMPARE(doc.mapping().algorithm, MappingAlgorithm::Smart);
}

void TestPanels::controllerPlaysAClip()
{
    CharacterDocument doc;
    AnimationController controller(doc);
    doc.setCharacter(test::makeUiTestRig(), QStringLiteral("rig.glb"));
    // Frames are evaluated on the worker thread: the first arrives shortly after the character.
    QVERIFY(controller.waitForFrame());
    QVERIFY(controller.frame() != nullptr);
    const Aabb rest = controller.frame()->frame.bounds.box;
    QVERIFY(!rest.isEmpty());
    controller.setClip(0);
    QCOMPARE(controller.clip(), 0);
    QCOMPARE(controller.duration(), 1.0f);
    QSignalSpy posed(&controller, &AnimationController::poseChanged);
    controller.setTime(1.0f);
    QVERIFY(controller.waitForFrame());
    QVERIFY(posed.count() >= 1);
    QCOMPARE(controller.frame()->clip, 0);
    QCOMPARE(controller.frame()->time, 1.0f);
    // Bending the spine moves the top of the box.
    const FrameBounds& bent = controller.frame()->frame.bounds;
    QVERIFY(glm::length(bent.box.max - rest.max) > 1e-3f);
    QVERIFY(bent.outsideBindPose > 0.0f);
    QVERIFY(!bent.sphere.isEmpty());
    // Looping wraps, non-looping stops at the end.
    controller.setTime(0.5f);
    controller.advance(0.75f);
    QCOMPARE(controller.time(), 0.25f);
    controller.setLooping(false);
    controller.play();
    QVERIFY(controller.isPlaying());
    controller.advance(5.0f);
    QCOMPARE(controller.time(), 1.0f);
    QVERIFY(!controller.isPlaying());
    // Playback driven by the timer advances time.
    controller.setLooping(true);
    controller.setTime(0.0f);
    controller.play();
    QTRY_VERIFY_WITH_TIMEOUT(controller.time() > 0.0f, 2000);
    controller.pause();
    QVERIFY(!controller.isPlaying());
    // Back to the rest pose.
    controller.setClip(-1);
    QCOMPARE(controller.currentClip(), nullptr);
    QVERIFY(controller.waitForFrame());
    QCOMPARE(controller.frame()->frame.bounds.box.max, rest.max);
}

void TestPanels::scrubbingCoalesces()
{
    CharacterDocument doc;
    AnimationController controller(doc);
    doc.setCharacter(test::makeUiTestRig(), QStringLiteral("rig.glb"));
    controller.setClip(0);
    QVERIFY(controller.waitForFrame());
    // A burst of requests without returning to the event loop: only the latest matters, and it is the one
    // finally shown.
    QSignalSpy posed(&controller, &AnimationController::poseChanged);
    for (int i = 0; i <= 200; ++i)
        controller.setTime(float(i) / 200.0f);
    QVERIFY(controller.waitForFrame());
    QCOMPARE(controller.frame()->time, 1.0f);
    QVERIFY2(posed.count() < 200, qPrintable(QString::number(posed.count())));
}

void TestPanels::controllerRefusesBadInput()
{
    CharacterDocument doc;
    AnimationController controller(doc);
    controller.play(); // no character: nothing to play
    QVERIFY(!controller.isPlaying());
    doc.setCharacter(test::makeUiTestRig(), QStringLiteral("rig.glb"));
    controller.setClip(5);
    QCOMPARE(controller.clip(), -1);
    controller.play(); // rest pose: nothing to play
    QVERIFY(!controller.isPlaying());
    controller.setClip(0);
    controller.setTime(std::numeric_limits<float>::quiet_NaN());
    QCOMPARE(controller.time(), 0.0f);
    controller.setTime(-3.0f);
    QCOMPARE(controller.time(), 0.0f);
    controller.setTime(42.0f);
    QCOMPARE(controller.time(), 1.0f);
    controller.advance(-1.0f);
    QCOMPARE(controller.time(), 1.0f);
    // A new character resets the clip.
    controller.play();
    doc.setCharacter(test::makeUiTestRig(), QStringLiteral("rig2.glb"));
    QCOMPARE(controller.clip(), -1);
    QVERIFY(!controller.isPlaying());
}

void TestPanels::animationPanelScrubs()
{
    CharacterDocument doc;
    AnimationController controller(doc);
    AnimationPanel panel(doc, controller);
    doc.setCharacter(test::makeUiTestRig(), QStringLiteral("rig.glb"));
    QVERIFY(!panel.timeSlider()->isEnabled());
    controller.setClip(0);
    QVERIFY(panel.timeSlider()->isEnabled());
    panel.timeSlider()->setValue(panel.timeSlider()->maximum() / 2);
    QCOMPARE(controller.time(), 0.5f);
    controller.setTime(1.0f);
    QCOMPARE(panel.timeSlider()->value(), panel.timeSlider()->maximum());
}

void TestPanels::optimizePanelOnTheSample()
{
    const QString sample = test::samplePath();
    if (!QFileInfo::exists(sample))
        QFAIL("the bundled sample is missing");
    CharacterDocument doc;
    test::FakeUserInteraction asked;
    OptimizePanel panel(doc, asked);
    QAbstractItemModelTester tester(panel.model(), QAbstractItemModelTester::FailureReportingMode::QtTest);
    const Result<void> loaded = doc.load(sample);
    QVERIFY2(loaded.ok(), loaded.ok() ? "" : loaded.error().toString().c_str());
    QVERIFY(panel.waitForAnalysis());
    QVERIFY(panel.hasResult());
    // A copy, not a reference to the model's member: the lossy result below must be compared with it.
    const FileStats lossless = panel.model()->stats();
    QCOMPARE(lossless.clips.size(), doc.character().clips.size());
    QVERIFY(lossless.clips.size() >= 2);
    // The sample is baked with redundant keys: lossless reduction removes some.
    QVERIFY(lossless.totals.keysAfter < lossless.totals.keysBefore);
    QCOMPARE(lossless.totals.maxError, 0.0);
    // Lossy with a tolerance removes strictly more on the sample's curved tracks, and says it lost something.
    panel.modeBox()->setCurrentIndex(panel.modeBox()->findData(2));
    QVERIFY(!panel.hasResult()); // the old result is gone at once, the new one follows from the worker
    QVERIFY(panel.waitForAnalysis());
    QVERIFY(panel.model()->stats().totals.keysAfter < lossless.totals.keysAfter);
    QCOMPARE(panel.model()->stats().totals.keysBefore, lossless.totals.keysBefore);
    QVERIFY(panel.model()->stats().totals.maxError > 0.0);
    // Every error shown says its unit: metres, degrees, scale factor or weight, per track; per path on a clip.
    OptimizeStatsModel* model = panel.model();
    const QModelIndex clipRow = model->index(0, OptimizeStatsModel::MaxErrorColumn);
    QVERIFY2(clipRow.data().toString().contains(QStringLiteral(" m")) ||
                 clipRow.data().toString().contains(QChar(0x00b0)),
             qPrintable(clipRow.data().toString()));
    const QModelIndex firstTrack = model->index(0, OptimizeStatsModel::MaxErrorColumn, model->index(0, 0));
    const QString trackError = firstTrack.data().toString();
    QVERIFY2(trackError.endsWith(QStringLiteral(" m")) || trackError.endsWith(QChar(0x00b0)) ||
                 trackError.endsWith(QStringLiteral("(scale factor)")) ||
                 trackError.endsWith(QStringLiteral("(weight)")),
             qPrintable(trackError));

    // Writing: cancelled, refused (the open file itself), then written.
    asked.saveAnswer.clear();
    QVERIFY(!panel.writeOptimizedFile());
    asked.saveAnswer = sample;
    QVERIFY(!panel.writeOptimizedFile());
    QCOMPARE(asked.errors.size(), 1);
    QTemporaryDir out;
    asked.saveAnswer = out.filePath(QStringLiteral("optimized.glb"));
    QVERIFY(panel.writeOptimizedFile());
    CharacterDocument reread;
    const Result<void> rereadResult = reread.load(asked.saveAnswer);
    QVERIFY2(rereadResult.ok(), rereadResult.ok() ? "" : rereadResult.error().toString().c_str());
    std::uint64_t keys = 0;
    for (const Clip& clip : reread.character().clips)
        for (const Channel& channel : clip.channels)
            keys += channel.keyCount();
    QCOMPARE(keys, panel.model()->stats().totals.fileKeysAfter);
}

QTEST_MAIN(TestPanels)
#include "test_panels.moc"
