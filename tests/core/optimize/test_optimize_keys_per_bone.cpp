// Keys per bone for the reduction chart: sums over clips and paths per node, largest first with ties by
// node index, the limit, tracks without a node, and no statistics at all.

#include "core/optimize/keys_per_bone.h"

#include <QTest>

using namespace rigscope;

namespace {

TrackStats track(int node, const char* name, AnimationPath path, std::uint64_t before, std::uint64_t after)
{
    TrackStats t;
    t.node = node;
    t.nodeName = name;
    t.path = path;
    t.keysBefore = before;
    t.keysAfter = after;
    return t;
}

FileStats twoClips()
{
    FileStats stats;
    ClipStats walk;
    walk.name = "walk";
    walk.tracks = {track(3, "hips", AnimationPath::Translation, 30, 10),
                   track(3, "hips", AnimationPath::Rotation, 30, 20), track(5, "arm", AnimationPath::Rotation, 40, 40),
                   track(7, "leg", AnimationPath::Rotation, 25, 5)};
    ClipStats idle;
    idle.name = "idle";
    idle.tracks = {track(7, "leg", AnimationPath::Rotation, 35, 1), track(2, "root", AnimationPath::Scale, 60, 2),
                   track(-1, "", AnimationPath::Translation, 1000, 1000)};
    stats.clips = {walk, idle};
    stats.recomputeTotals();
    return stats;
}

} // namespace

class TestKeysPerBone : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void sumsPerNodeLargestFirst()
    {
        const std::vector<BoneKeyCounts> bones = largestBonesByKeys(twoClips(), 0);
        // hips 60 (two paths), leg 60 (two clips), root 60, arm 40: ties by node index (root 2, hips 3, leg 7).
        QCOMPARE(bones.size(), std::size_t(4));
        QCOMPARE(bones[0].node, 2);
        QCOMPARE(bones[1].node, 3);
        QCOMPARE(bones[1].name, std::string("hips"));
        QCOMPARE(bones[1].keysBefore, std::uint64_t(60));
        QCOMPARE(bones[1].keysAfter, std::uint64_t(30));
        QCOMPARE(bones[1].tracks, std::uint64_t(2));
        QCOMPARE(bones[2].node, 7);
        QCOMPARE(bones[2].keysAfter, std::uint64_t(6));
        QCOMPARE(bones[3].node, 5);
        QCOMPARE(bones[3].keysBefore, std::uint64_t(40));
    }

    void limit_data()
    {
        QTest::addColumn<int>("limit");
        QTest::addColumn<int>("count");
        QTest::newRow("one") << 1 << 1;
        QTest::newRow("three") << 3 << 3;
        QTest::newRow("more than there are") << 10 << 4;
        QTest::newRow("every node") << 0 << 4;
    }
    void limit()
    {
        QFETCH(int, limit);
        QFETCH(int, count);
        const std::vector<BoneKeyCounts> all = largestBonesByKeys(twoClips(), 0);
        const std::vector<BoneKeyCounts> top = largestBonesByKeys(twoClips(), std::size_t(limit));
        QCOMPARE(top.size(), std::size_t(count));
        for (std::size_t i = 0; i < top.size(); ++i) {
            QCOMPARE(top[i].node, all[i].node); // the limit keeps the largest, in the same order
            QCOMPARE(top[i].keysBefore, all[i].keysBefore);
        }
    }

    void nothing()
    {
        QVERIFY(largestBonesByKeys(FileStats{}, 5).empty());
        FileStats onlyUntargeted;
        onlyUntargeted.clips.resize(1);
        onlyUntargeted.clips[0].tracks = {track(-1, "", AnimationPath::Rotation, 9, 9)};
        QVERIFY(largestBonesByKeys(onlyUntargeted, 0).empty());
    }
};

QTEST_GUILESS_MAIN(TestKeysPerBone)
#include "test_optimize_keys_per_bone.moc"
