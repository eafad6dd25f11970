// Clip bounds against brute force (every vertex of every sampled frame), with and without rigid meshes;
// identical results for any thread count; how many frames are skinned twice.

#include "core/animation/sample_times.h"
#include "core/evaluation/clip_bounds.h"
#include "core/io/character_import.h"
#include "tests/core/bounds/sphere_checks.h"
#include "tests/core/evaluation/evaluation_rigs.h"
#include "tests/support/test_support.h"

#include <QTest>

#include <cstring>

using namespace rigscope;

namespace {

struct BruteForce {
    std::vector<float> selected, character;
    Aabb box, characterBox;
};

BruteForce bruteForce(const CharacterEvaluation& evaluation, const FrameEvaluatorOptions& options, const Clip* clip,
                      std::span<const float> times)
{
    BruteForce all;
    FrameEvaluator evaluator(evaluation, options);
    PosedFrame frame = evaluator.makeFrame();
    for (float t : times) {
        evaluator.evaluate(clip, t, frame);
        all.selected.insert(all.selected.end(), frame.selectedPositions().begin(), frame.selectedPositions().end());
        all.character.insert(all.character.end(), frame.characterPositions().begin(), frame.characterPositions().end());
    }
    all.box = computeAabb(all.selected);
    all.characterBox = computeAabb(all.character);
    return all;
}

void compareSphere(const Sphere& got, std::span<const float> points)
{
    const std::string contained = test::checkContainment(points, got);
    QVERIFY2(contained.empty(), contained.c_str());
    const Sphere exact = computeMinimalSphere(points);
    QVERIFY2(
        std::abs(got.radius - exact.radius) <= 1e-6f * exact.radius,
        qPrintable(QStringLiteral("%1 vs brute force %2").arg(got.radius, 0, 'g', 9).arg(exact.radius, 0, 'g', 9)));
}

bool sameBits(const Sphere& a, const Sphere& b)
{
    return std::memcmp(&a, &b, sizeof(Sphere)) == 0;
}

} // namespace

class TestClipBounds : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void exactAgainstBruteForce_data()
    {
        QTest::addColumn<int>("meshes");
        QTest::addColumn<int>("seed");
        QTest::addColumn<int>("samples");
        QTest::addColumn<bool>("rigid");
        QTest::addColumn<int>("vertices");
        QTest::addColumn<int>("shell"); // shell points per frame, 0: automatic
        QTest::newRow("1 mesh, 25 frames") << 1 << 8 << 25 << false << 700 << 0;
        QTest::newRow("2 meshes, 60 frames") << 2 << 9 << 60 << false << 700 << 0;
        QTest::newRow("with a carried rigid box") << 2 << 10 << 40 << true << 700 << 0;
        QTest::newRow("3 frames") << 1 << 12 << 3 << true << 700 << 0;
        QTest::newRow("one frame") << 1 << 13 << 1 << false << 700 << 0;
        // Above 16,384 points a frame's shell threshold comes from a sampled histogram.
        QTest::newRow("sampled shells, 2 x 20,001 vertices") << 2 << 14 << 30 << true << 20001 << 0;
        // 2,500 frames leave 1,600 shell points per frame.
        QTest::newRow("2,500 frames") << 1 << 15 << 2500 << false << 700 << 0;
        // Shells too small to certify most frames: the frames are skinned again, the result must not change.
        QTest::newRow("tiny shells: frames skinned again") << 2 << 16 << 80 << false << 700 << 2;
        QTest::newRow("tiny shells with a rigid box") << 2 << 17 << 50 << true << 3000 << 3;
    }
    void exactAgainstBruteForce()
    {
        QFETCH(int, meshes);
        QFETCH(int, seed);
        QFETCH(int, samples);
        QFETCH(bool, rigid);
        QFETCH(int, vertices);
        QFETCH(int, shell);
        Character character = test::evaluationCharacter(meshes, std::uint32_t(seed), vertices);
        if (rigid)
            test::addRigidBox(character, character.skins[0].joints[3], glm::vec3(0.0f, 0.0f, 30.0f), 2.0f);
        const CharacterEvaluation evaluation(character);
        const std::vector<float> times = evenSampleTimes(character.clips[0].duration(), samples);
        ClipBoundsOptions options;
        options.shellPointsPerFrame = shell;
        const ClipBounds clip = computeClipBounds(evaluation, {}, &character.clips[0], times, options);
        if (shell > 0)
            QVERIFY2(clip.reskinnedFrames > 0, "the row must exercise the skinning-again path");
        QCOMPARE(clip.frames.size(), times.size());
        QVERIFY(clip.finite);
        const BruteForce all = bruteForce(evaluation, {}, &character.clips[0], times);
        QCOMPARE(clip.box.min, all.box.min);
        QCOMPARE(clip.box.max, all.box.max);
        QCOMPARE(clip.character.box.min, all.characterBox.min);
        QCOMPARE(clip.character.box.max, all.characterBox.max);
        compareSphere(clip.sphere, all.selected);
        compareSphere(clip.character.sphere, all.character);
        for (std::size_t f = 0; f < times.size(); ++f)
            QCOMPARE(clip.frames[f].time, times[f]);
    }

    void selectionAndCharacterDiffer()
    {
        const Character character = test::evaluationCharacter(3, 21);
        const CharacterEvaluation evaluation(character);
        FrameEvaluatorOptions options;
        options.selection = {2};
        const std::vector<float> times = evenSampleTimes(character.clips[0].duration(), 30);
        const ClipBounds clip = computeClipBounds(evaluation, options, &character.clips[0], times);
        const BruteForce all = bruteForce(evaluation, options, &character.clips[0], times);
        compareSphere(clip.sphere, all.selected);
        compareSphere(clip.character.sphere, all.character);
        QVERIFY(clip.character.sphere.radius > clip.sphere.radius);
    }

    void identicalForAnyThreadCount()
    {
        Character character = test::evaluationCharacter(2, 31);
        test::addRigidBox(character, character.skins[0].joints[2], glm::vec3(10.0f, 0.0f, 0.0f), 1.0f);
        const CharacterEvaluation evaluation(character);
        const std::vector<float> times = evenSampleTimes(character.clips[0].duration(), 101);
        ClipBoundsOptions one;
        one.threads = 1;
        const ClipBounds reference = computeClipBounds(evaluation, {}, &character.clips[0], times, one);
        QCOMPARE(reference.threads, 1);
        for (int threads : {2, 3, 7, 0}) {
            ClipBoundsOptions options;
            options.threads = threads;
            const ClipBounds other = computeClipBounds(evaluation, {}, &character.clips[0], times, options);
            QVERIFY(sameBits(other.sphere, reference.sphere));
            QVERIFY(sameBits(other.character.sphere, reference.character.sphere));
            QCOMPARE(other.reskinnedFrames, reference.reskinnedFrames);
            for (std::size_t f = 0; f < times.size(); ++f) {
                QVERIFY(sameBits(other.frames[f].sphere, reference.frames[f].sphere));
                QCOMPARE(other.frames[f].box.min, reference.frames[f].box.min);
                QCOMPARE(other.frames[f].outsideBindPose, reference.frames[f].outsideBindPose);
            }
        }
    }

    void noTimes()
    {
        const Character character = test::evaluationCharacter(1);
        const CharacterEvaluation evaluation(character);
        const ClipBounds clip = computeClipBounds(evaluation, {}, &character.clips[0], {});
        QVERIFY(clip.frames.empty());
        QVERIFY(clip.box.isEmpty());
        QVERIFY(clip.sphere.isEmpty());
    }

    void restPose()
    {
        const Character character = test::evaluationCharacter(1);
        const CharacterEvaluation evaluation(character);
        const float times[] = {0.0f, 0.0f};
        const ClipBounds clip = computeClipBounds(evaluation, {}, nullptr, times);
        QCOMPARE(clip.frames.size(), std::size_t(2));
        QVERIFY(std::abs(clip.sphere.radius - clip.frames[0].sphere.radius) <= 1e-6f * clip.sphere.radius);
        QCOMPARE(clip.reskinnedFrames, 0);
    }

    void nonFiniteFrameMakesClipUnbounded()
    {
        const Character character = test::overflowingCharacter();
        const CharacterEvaluation evaluation(character);
        const std::vector<float> times = evenSampleTimes(1.0f, 5);
        const ClipBounds clip = computeClipBounds(evaluation, {}, &character.clips[0], times);
        QVERIFY(!clip.finite);
        QVERIFY(!clip.sphere.isFinite());
    }

    void stopRequestCancels()
    {
        const Character character = test::evaluationCharacter(1, 41);
        const CharacterEvaluation evaluation(character);
        const std::vector<float> times = evenSampleTimes(character.clips[0].duration(), 40);
        std::stop_source source;
        ClipBoundsOptions options;
        options.stop = source.get_token();
        QVERIFY(!computeClipBounds(evaluation, {}, &character.clips[0], times, options).cancelled);
        source.request_stop();
        for (int threads : {1, 3}) {
            options.threads = threads;
            QVERIFY(computeClipBounds(evaluation, {}, &character.clips[0], times, options).cancelled);
        }
    }

    void boundsSampleTimesAreTheKeys()
    {
        // What the CLI and the GUI sample by default: every key time once, or time 0 without keys.
        const Character character = test::evaluationCharacter(1, 42);
        QCOMPARE(boundsSampleTimes(&character.clips[0]), clipKeyTimes(character.clips[0]));
        QCOMPARE(boundsSampleTimes(nullptr), std::vector<float>{0.0f});
        const Clip empty;
        QCOMPARE(boundsSampleTimes(&empty), std::vector<float>{0.0f});
    }

    void sampleCharacterSkinsFramesOnce()
    {
        const Result<Character> character = loadCharacter(test::samplePath().toStdString());
        QVERIFY2(character.ok(), character.ok() ? "" : character.error().toString().c_str());
        const CharacterEvaluation evaluation(*character);
        for (const Clip& clip : character->clips) {
            const std::vector<float> times = rateSampleTimes(clip.duration(), 60.0);
            const ClipBounds bounds = computeClipBounds(evaluation, {}, &clip, times);
            const BruteForce all = bruteForce(evaluation, {}, &clip, times);
            compareSphere(bounds.sphere, all.selected);
            // The old grow-then-recheck method skinned most frames twice; shells certify nearly all at once.
            QVERIFY2(
                bounds.reskinnedFrames * 10 <= int(times.size()),
                qPrintable(
                    QStringLiteral("%1 of %2 frames skinned twice").arg(bounds.reskinnedFrames).arg(times.size())));
            qInfo("%s: %d of %zu frames skinned twice", clip.name.c_str(), bounds.reskinnedFrames, times.size());
        }
    }
};

QTEST_GUILESS_MAIN(TestClipBounds)
#include "test_clip_bounds.moc"
