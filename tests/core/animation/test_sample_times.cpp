// Which times of a clip are sampled: key times, evenly spaced samples, a frame rate.

#include "core/animation/sample_times.h"

#include <QTest>

using namespace rigscope;

class TestSampleTimes : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void evenSamples()
    {
        QCOMPARE(evenSampleTimes(2.0f, 1), std::vector<float>({0.0f}));
        QCOMPARE(evenSampleTimes(2.0f, 2), std::vector<float>({0.0f, 2.0f}));
        QCOMPARE(evenSampleTimes(2.0f, 5), std::vector<float>({0.0f, 0.5f, 1.0f, 1.5f, 2.0f}));
        QCOMPARE(evenSampleTimes(0.0f, 3), std::vector<float>({0.0f, 0.0f, 0.0f}));
    }
    void rate()
    {
        QCOMPARE(rateSampleTimes(1.0f, 4.0), std::vector<float>({0.0f, 0.25f, 0.5f, 0.75f, 1.0f}));
        QCOMPARE(rateSampleTimes(1.0f, 3.0), std::vector<float>({0.0f, float(1.0 / 3), float(2.0 / 3), 1.0f}));
        QCOMPARE(rateSampleTimes(0.9f, 2.0), std::vector<float>({0.0f, 0.5f, 0.9f}));
        QCOMPARE(rateSampleTimes(0.0f, 30.0), std::vector<float>({0.0f}));
        const std::vector<float> many = rateSampleTimes(20.0f, 30.0);
        QCOMPARE(many.size(), std::size_t(601));
        QCOMPARE(many.back(), 20.0f);
    }
    void keyTimes()
    {
        Clip clip;
        Channel a, b;
        a.times = {0.0f, 0.5f, 1.0f};
        b.times = {0.25f, 0.5f, 2.0f};
        clip.channels = {a, b};
        QCOMPARE(clipKeyTimes(clip), std::vector<float>({0.0f, 0.25f, 0.5f, 1.0f, 2.0f}));
        QVERIFY(clipKeyTimes(Clip{}).empty());
    }
    void nodeKeys()
    {
        Clip clip;
        Channel a, b, c;
        a.targetNode = 3;
        a.times = {0.0f, 0.5f, 1.0f};
        b.targetNode = 3;
        b.path = AnimationPath::Rotation;
        b.times = {0.25f, 0.5f};
        c.targetNode = 4;
        c.times = {0.75f, 2.0f};
        clip.channels = {a, b, c};
        QCOMPARE(nodeKeyTimes(clip, 3), std::vector<float>({0.0f, 0.25f, 0.5f, 1.0f}));
        QCOMPARE(nodeKeyTimes(clip, 4), std::vector<float>({0.75f, 2.0f}));
        QVERIFY(nodeKeyTimes(clip, 5).empty());
        QVERIFY(nodeKeyTimes(clip, -1).empty());
    }
};

QTEST_GUILESS_MAIN(TestSampleTimes)
#include "test_sample_times.moc"
