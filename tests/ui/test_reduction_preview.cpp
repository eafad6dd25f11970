// The keyframe reduction panel's chart on the bundled sample: the bones with the most keys, as core
// largestBonesByKeys gives them for the analysis shown, bars before/after in the chart's bottom-to-top
// order, and the chart following a change of mode.

#include "core/optimize/keys_per_bone.h"
#include "tests/support/test_support.h"
#include "tests/ui/fake_user_interaction.h"
#include "core/evaluation/pose_comparison.h"
#include "ui/animation/animation_controller.h"
#include "ui/document/character_document.h"
#include "ui/main_window.h"
#include "ui/models/optimize_stats_model.h"
#include "ui/panels/optimize_panel.h"
#include "ui/widgets/reduction_chart.h"

#include <QBarSet>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QTest>

using namespace rigscope;
using namespace rigscope::ui;

namespace {

// The chart's bars against the core's bones for the panel's current statistics.
void compareChart(const OptimizePanel& panel)
{
    const std::vector<BoneKeyCounts> expected =
        largestBonesByKeys(panel.model()->stats(), std::size_t(ReductionChart::kBones));
    const ReductionChart* chart = panel.chart();
    QCOMPARE(chart->bones().size(), expected.size());
    QCOMPARE(chart->beforeSet()->count(), qsizetype(expected.size()));
    QCOMPARE(chart->afterSet()->count(), qsizetype(expected.size()));
    QCOMPARE(chart->categories().size(), qsizetype(expected.size()));
    for (std::size_t i = 0; i < expected.size(); ++i) {
        QCOMPARE(chart->bones()[i].node, expected[i].node);
        // Qt draws the first bar at the bottom: the largest bone is the last bar.
        const qsizetype bar = qsizetype(expected.size() - 1 - i);
        QCOMPARE(chart->beforeSet()->at(bar), double(expected[i].keysBefore));
        QCOMPARE(chart->afterSet()->at(bar), double(expected[i].keysAfter));
    }
    QVERIFY(chart->categories().last().startsWith(QString::fromStdString(expected[0].name).left(4)));
}

} // namespace

class TestReductionPreview : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void chartShowsTheLargestBones();
    void abPlaybackShowsTheJointError();
};

void TestReductionPreview::chartShowsTheLargestBones()
{
    CharacterDocument doc;
    test::FakeUserInteraction asked;
    OptimizePanel panel(doc, asked);
    const Result<void> loaded = doc.load(test::samplePath());
    QVERIFY2(loaded.ok(), loaded.ok() ? "" : loaded.error().toString().c_str());
    QVERIFY(panel.waitForAnalysis());
    QVERIFY(panel.hasResult());
    compareChart(panel);
    QCOMPARE(panel.chart()->bones().size(), std::size_t(ReductionChart::kBones)); // the sample has 50 joints
    // Largest first, and the lossless reduction removes keys from some of them.
    const std::vector<BoneKeyCounts> lossless = panel.chart()->bones();
    for (std::size_t i = 1; i < lossless.size(); ++i)
        QVERIFY(lossless[i - 1].keysBefore >= lossless[i].keysBefore);

    // A coarse lossy tolerance: the chart follows, fewer keys after on the same bones.
    panel.modeBox()->setCurrentIndex(panel.modeBox()->findData(2));
    panel.toleranceBox()->setValue(0.01);
    panel.rotationBox()->setValue(2.0);
    QVERIFY(panel.waitForAnalysis());
    compareChart(panel);
    std::uint64_t before = 0, after = 0, losslessAfter = 0;
    for (std::size_t i = 0; i < lossless.size(); ++i) {
        QCOMPARE(panel.chart()->bones()[i].node, lossless[i].node); // ranked by keys before: unchanged
        before += panel.chart()->bones()[i].keysBefore;
        after += panel.chart()->bones()[i].keysAfter;
        losslessAfter += lossless[i].keysAfter;
    }
    QVERIFY2(after < losslessAfter && losslessAfter <= before,
             qPrintable(QStringLiteral("%1 < %2 <= %3").arg(after).arg(losslessAfter).arg(before)));

    // No character: no bars.
    doc.setCharacter(Character{}, QStringLiteral("empty.glb"));
    QVERIFY(panel.waitForAnalysis());
    QCOMPARE(panel.chart()->beforeSet()->count(), 0);
}

void TestReductionPreview::abPlaybackShowsTheJointError()
{
    MainWindow window(std::make_unique<test::FakeUserInteraction>());
    QVERIFY(window.openFileAndWait(test::samplePath()));
    OptimizePanel* panel = window.optimizePanel();
    AnimationController& animation = window.animation();
    QVERIFY(panel->waitForAnalysis());
    QVERIFY(panel->hasResult());
    animation.setClip(0);
    animation.setTime(0.37f);
    QVERIFY(animation.waitForFrame());
    // Not toggled: the original plays, and the error is already measured.
    QVERIFY(!animation.frame()->reduced);
    QVERIFY(animation.frame()->maxJointError >= 0.0);
    panel->playReducedBox()->setChecked(true);
    QVERIFY(animation.playsReduced());
    QVERIFY(animation.waitForFrame());
    QVERIFY(animation.frame()->reduced);
    QCOMPARE(animation.frame()->time, 0.37f);
    // Lossless: the reduced clip poses every joint where the original does.
    QVERIFY2(animation.frame()->maxJointError <= 1e-6, qPrintable(QString::number(animation.frame()->maxJointError)));
    QVERIFY2(panel->jointErrorText().contains(QStringLiteral("reduced")), qPrintable(panel->jointErrorText()));

    // A coarse lossy tolerance moves joints; the frame's error is the core comparison of the two clips.
    panel->modeBox()->setCurrentIndex(panel->modeBox()->findData(2));
    panel->toleranceBox()->setValue(0.02);
    panel->rotationBox()->setValue(3.0);
    QVERIFY(panel->waitForAnalysis());
    QVERIFY(animation.waitForFrame());
    QVERIFY(animation.frame()->reduced);
    const double error = animation.frame()->maxJointError;
    QVERIFY2(error > 1e-4, qPrintable(QString::number(error)));
    const OpenedCharacterPtr opened = window.document().opened();
    PoseComparison comparison(opened->evaluation);
    QCOMPARE(error, comparison.maxJointError(opened->character.clips[0], panel->reducedCharacter()->clips[0], 0.37f));
    QVERIFY2(panel->jointErrorText().contains(QStringLiteral("%1 m").arg(error, 0, 'g', 3)),
             qPrintable(panel->jointErrorText()));
    // The reduced pose differs from the original's: the skinned box moved.
    const Aabb reducedBox = animation.frame()->frame.bounds.box;
    panel->playReducedBox()->setChecked(false);
    QVERIFY(animation.waitForFrame());
    QVERIFY(!animation.frame()->reduced);
    QVERIFY(animation.frame()->frame.bounds.box.min != reducedBox.min ||
            animation.frame()->frame.bounds.box.max != reducedBox.max);
}

QTEST_MAIN(TestReductionPreview)
#include "test_reduction_preview.moc"
