// Statistics arithmetic: per-track bytes, clip and file totals, percentages.
#include "core/optimize/keyframe_optimizer.h"
#include "core/optimize/optimize_stats.h"
#include "tests/core/optimize/optimize_fixtures.h"
#include "tests/support/test_support.h"

using namespace rigscope;

class TestOptimizeStats : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void trackBytes_data();
    void trackBytes();
    void totalsAddUp();
    void percentages();
    void characterTotalsAndNames();
    void errorsCarryTheirUnits();
};

void TestOptimizeStats::trackBytes_data()
{
    QTest::addColumn<int>("keys");
    QTest::addColumn<int>("floatsPerKey");
    QTest::addColumn<int>("componentBytes");
    QTest::addColumn<int>("expected");
    QTest::newRow("vec3 float") << 10 << 3 << 4 << 10 * 4 + 30 * 4;
    QTest::newRow("quat short") << 10 << 4 << 2 << 10 * 4 + 40 * 2;
    QTest::newRow("cubic vec3 float") << 2 << 9 << 4 << 2 * 4 + 18 * 4;
    QTest::newRow("weights byte") << 5 << 8 << 1 << 5 * 4 + 40;
    QTest::newRow("none") << 0 << 3 << 4 << 0;
}

void TestOptimizeStats::trackBytes()
{
    QFETCH(int, keys);
    QFETCH(int, floatsPerKey);
    QFETCH(int, componentBytes);
    QFETCH(int, expected);
    QCOMPARE(rigscope::trackBytes(std::uint64_t(keys), std::uint64_t(floatsPerKey), std::uint64_t(componentBytes)),
             std::uint64_t(expected));
}

void TestOptimizeStats::totalsAddUp()
{
    Clip clip;
    clip.name = "walk";
    clip.channels.push_back(test::makeChannel(AnimationPath::Translation, Interpolation::Linear, 3, {0, 1, 2, 3},
                                              {0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1}));
    clip.channels.push_back(test::makeChannel(AnimationPath::Rotation, Interpolation::Step, 4, {0, 1, 1, 2},
                                              {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1}));
    KeyframeOptimizer optimizer({OptimizeMode::Lossless, {}});
    const std::vector<int> componentBytes{4, 2};
    const ClipStats s = optimizer.optimizeClip(clip, componentBytes);
    QCOMPARE(s.name, std::string("walk"));
    QCOMPARE(s.tracks.size(), std::size_t(2));
    const TrackStats& t0 = s.tracks[0];
    const TrackStats& t1 = s.tracks[1];
    QCOMPARE(t0.keysAfter, std::uint64_t(3));
    QCOMPARE(t0.removedConstant, std::uint64_t(1));
    QCOMPARE(t0.bytesBefore, std::uint64_t(4 * 4 + 12 * 4));
    QCOMPARE(t0.bytesAfter, std::uint64_t(3 * 4 + 9 * 4));
    QCOMPARE(t1.path, AnimationPath::Rotation);
    QCOMPARE(t1.interpolation, Interpolation::Step);
    // The duplicate at t=1 goes; the left key of the pair and the last key stay (one pass, first/last kept).
    QCOMPARE(t1.keysAfter, std::uint64_t(3));
    QCOMPARE(t1.removedSameTime, std::uint64_t(1));
    QCOMPARE(t1.removedConstant, std::uint64_t(0));
    QCOMPARE(t1.bytesBefore, std::uint64_t(4 * 4 + 16 * 2));
    QCOMPARE(t1.bytesAfter, std::uint64_t(3 * 4 + 12 * 2));
    QCOMPARE(s.totals.tracks, std::uint64_t(2));
    QCOMPARE(s.totals.keysBefore, t0.keysBefore + t1.keysBefore);
    QCOMPARE(s.totals.keysAfter, t0.keysAfter + t1.keysAfter);
    QCOMPARE(s.totals.removedConstant, t0.removedConstant + t1.removedConstant);
    QCOMPARE(s.totals.removedSameTime, t0.removedSameTime + t1.removedSameTime);
    QCOMPARE(s.totals.bytesBefore, t0.bytesBefore + t1.bytesBefore);
    QCOMPARE(s.totals.bytesAfter, t0.bytesAfter + t1.bytesAfter);
    QCOMPARE(s.totals.maxError, 0.0);
}

void TestOptimizeStats::percentages()
{
    ReductionTotals t;
    QCOMPARE(t.percentKeysSaved(), 0.0);
    QCOMPARE(t.percentBytesSaved(), 0.0);
    TrackStats a;
    a.keysBefore = 8;
    a.keysAfter = 2;
    a.bytesBefore = 200;
    a.bytesAfter = 50;
    a.maxError = 0.25;
    TrackStats b;
    b.keysBefore = 2;
    b.keysAfter = 2;
    b.bytesBefore = 50;
    b.bytesAfter = 50;
    b.maxError = 0.5;
    t.add(a);
    t.add(b);
    QCOMPARE(t.percentKeysSaved(), 60.0);  // 6 of 10
    QCOMPARE(t.percentBytesSaved(), 60.0); // 150 of 250
    QCOMPARE(t.maxError, 0.5);
    ReductionTotals file;
    file.add(t);
    file.add(t);
    QCOMPARE(file.tracks, std::uint64_t(4));
    QCOMPARE(file.keysBefore, std::uint64_t(20));
    QCOMPARE(file.percentKeysSaved(), 60.0);
}

void TestOptimizeStats::characterTotalsAndNames()
{
    Character character;
    character.nodes.resize(2);
    character.nodes[1].name = "hips";
    Clip clip;
    Channel c =
        test::makeChannel(AnimationPath::Scale, Interpolation::Linear, 3, {0, 1, 2}, {1, 1, 1, 1, 1, 1, 1, 1, 1});
    c.targetNode = 1;
    clip.channels = {c, c};
    character.clips = {clip, clip, clip};
    KeyframeOptimizer optimizer({OptimizeMode::Meep, {}});
    const FileStats s = optimizer.optimizeCharacter(character);
    QCOMPARE(s.clips.size(), std::size_t(3));
    QCOMPARE(s.clips[2].tracks[1].nodeName, std::string("hips"));
    QCOMPARE(s.totals.tracks, std::uint64_t(6));
    QCOMPARE(s.totals.keysBefore, std::uint64_t(18));
    QCOMPARE(s.totals.keysAfter, std::uint64_t(12));
    QCOMPARE(s.totals.bytesBefore, std::uint64_t(6 * (3 * 4 + 9 * 4)));
    QCOMPARE(character.clips[0].channels[0].keyCount(), std::size_t(2));
}

void TestOptimizeStats::errorsCarryTheirUnits()
{
    QCOMPARE(formatMaxError(AnimationPath::Translation, 0.00123, false), std::string("0.00123 m"));
    // Rotations are stored in radians and shown in degrees, or in metres when an error distance is set.
    QCOMPARE(formatMaxError(AnimationPath::Rotation, 0.001, false), std::string("0.0573\u00b0"));
    QCOMPARE(formatMaxError(AnimationPath::Rotation, 0.001, true), std::string("0.001 m"));
    QCOMPARE(formatMaxError(AnimationPath::Scale, 0.002, false), std::string("0.002 (scale factor)"));
    QCOMPARE(formatMaxError(AnimationPath::Weights, 0.01, false), std::string("0.01 (weight)"));

    // Totals never mix units: one maximum per path that changed, in path order.
    std::vector<TrackStats> tracks(4);
    tracks[0].path = AnimationPath::Rotation;
    tracks[0].maxError = 0.002;
    tracks[1].path = AnimationPath::Translation;
    tracks[1].maxError = 0.0005;
    tracks[2].path = AnimationPath::Translation;
    tracks[2].maxError = 0.0007;
    tracks[3].path = AnimationPath::Scale; // reproduced exactly: not listed
    QCOMPARE(describeMaxErrors(tracks, false), std::string("translation 0.0007 m, rotation 0.115\u00b0"));
    QCOMPARE(describeMaxErrors({}, false), std::string("0 (exact)"));
    tracks.resize(1);
    tracks[0].maxError = 0.0;
    QCOMPARE(describeMaxErrors(tracks, false), std::string("0 (exact)"));
}

QTEST_GUILESS_MAIN(TestOptimizeStats)
#include "test_optimize_stats.moc"
