// deriveClipFrameRate: the dominant key interval gives the rate (snapped to whole rates through float
// noise, kept when it really is fractional); clips without one fall back to 30 fps and say so; frame
// numbers round to the nearest frame and the last frame is the clip's end.

#include "core/animation/clip_frame_rate.h"

#include <QTest>

#include <cmath>

using namespace rigscope;

namespace {

// A channel with `keys` keys every 1/fps seconds from `start`, times stored as floats as glTF does.
Channel channelAt(double fps, int keys, double start = 0.0)
{
    Channel channel;
    std::vector<float> times;
    for (int k = 0; k < keys; ++k)
        times.push_back(float(start + double(k) / fps));
    channel.times = SharedFloats(times);
    return channel;
}

} // namespace

class TestClipFrameRate : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void derivesTheBakedRate_data()
    {
        QTest::addColumn<double>("bakedFps");
        QTest::addColumn<int>("keys");
        QTest::addColumn<double>("expected");
        QTest::newRow("30 fps, 2 s") << 30.0 << 61 << 30.0;
        QTest::newRow("24 fps") << 24.0 << 49 << 24.0;
        QTest::newRow("60 fps, 40 s (float noise late in the clip)") << 60.0 << 2401 << 60.0;
        QTest::newRow("NTSC 29.97 stays fractional") << 30000.0 / 1001.0 << 300 << 30000.0 / 1001.0;
        QTest::newRow("120 fps") << 120.0 << 121 << 120.0;
    }
    void derivesTheBakedRate()
    {
        QFETCH(double, bakedFps);
        QFETCH(int, keys);
        QFETCH(double, expected);
        Clip clip;
        clip.channels = {channelAt(bakedFps, keys), channelAt(bakedFps, keys)};
        const ClipFrameRate rate = deriveClipFrameRate(clip);
        QVERIFY(rate.derived);
        QVERIFY2(std::abs(rate.fps - expected) < 1e-3, qPrintable(QString::number(rate.fps, 'f', 6)));
        QVERIFY(rate.dominantShare > 0.99);
    }
    void dominantIntervalWinsOverOthers()
    {
        // A 30 fps body and a few sparse channels (two keys over the clip, as constant tracks are written).
        Clip clip;
        clip.channels = {channelAt(30.0, 31), channelAt(30.0, 31), channelAt(0.5, 2), channelAt(1.0, 2)};
        const ClipFrameRate rate = deriveClipFrameRate(clip);
        QVERIFY(rate.derived);
        QCOMPARE(rate.fps, 30.0);
        QVERIFY(rate.dominantShare > 0.9 && rate.dominantShare < 1.0);
    }
    void fallsBack_data()
    {
        QTest::addColumn<int>("kind");
        QTest::newRow("no channels") << 0;
        QTest::newRow("one key per channel") << 1;
        QTest::newRow("all keys at one time") << 2;
        QTest::newRow("irregular intervals") << 3;
        QTest::newRow("implausibly slow (one key a minute)") << 4;
    }
    void fallsBack()
    {
        QFETCH(int, kind);
        Clip clip;
        if (kind == 1)
            clip.channels = {channelAt(30.0, 1), channelAt(24.0, 1)};
        if (kind == 2) {
            Channel channel;
            channel.times = SharedFloats(std::vector<float>{0.5f, 0.5f, 0.5f});
            clip.channels = {channel};
        }
        if (kind == 3) {
            // Each interval differs from the others by more than a bucket: no spacing repeats.
            Channel channel;
            std::vector<float> times{0.0f};
            for (int k = 1; k < 30; ++k)
                times.push_back(times.back() + 0.01f * float(k));
            channel.times = SharedFloats(times);
            clip.channels = {channel};
        }
        if (kind == 4)
            clip.channels = {channelAt(1.0 / 60.0, 5)};
        const ClipFrameRate rate = deriveClipFrameRate(clip);
        QVERIFY(!rate.derived);
        QCOMPARE(rate.fps, kDefaultFrameRate);
        QCOMPARE(deriveClipFrameRate(clip, 25.0).fps, 25.0);
    }
    void frameNumbers()
    {
        ClipFrameRate rate;
        rate.fps = 30.0;
        QCOMPARE(rate.frameAt(0.0f), 0);
        QCOMPARE(rate.frameAt(-1.0f), 0);
        QCOMPARE(rate.frameAt(std::nanf("")), 0);
        QCOMPARE(rate.frameAt(0.4f), 12);
        QCOMPARE(rate.frameAt(0.41f), 12); // nearest frame
        QCOMPARE(rate.timeOf(12), 0.4f);
        QCOMPARE(rate.timeOf(-3), 0.0f);
        QCOMPARE(rate.lastFrame(1.6f), 48);
        QCOMPARE(rate.lastFrame(1.6f - 1e-6f), 48); // float noise at the end is still the end
        QCOMPARE(rate.lastFrame(1.61f), 48);
        QCOMPARE(rate.lastFrame(0.0f), 0);
    }
};

QTEST_APPLESS_MAIN(TestClipFrameRate)
#include "test_clip_frame_rate.moc"
