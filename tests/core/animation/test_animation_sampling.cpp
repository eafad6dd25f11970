// sampleChannel against values worked out by hand from the glTF 2.0 spec (Appendix C).
#include "core/animation/pose.h"

#include <QtTest>

#include <cmath>
#include <limits>
#include <vector>

using namespace rigscope;

Q_DECLARE_METATYPE(rigscope::Channel)
Q_DECLARE_METATYPE(std::vector<float>)

namespace {

Channel makeChannel(AnimationPath path, Interpolation interpolation, std::vector<float> times,
                    std::vector<float> values)
{
    Channel c;
    c.targetNode = 0;
    c.path = path;
    c.interpolation = interpolation;
    c.components = path == AnimationPath::Rotation ? 4 : 3;
    c.times = std::move(times);
    c.values = std::move(values);
    return c;
}

// Rotation of `degrees` about a unit axis, as glTF x, y, z, w.
std::vector<float> axisAngle(float x, float y, float z, float degrees)
{
    const float half = degrees * 3.14159265358979f / 360.0f;
    const float s = std::sin(half);
    return {x * s, y * s, z * s, std::cos(half)};
}

std::vector<float> concat(std::initializer_list<std::vector<float>> parts)
{
    std::vector<float> out;
    for (const auto& p : parts)
        out.insert(out.end(), p.begin(), p.end());
    return out;
}

std::vector<float> negated(std::vector<float> v)
{
    for (float& f : v)
        f = -f;
    return v;
}

// Two quaternions are the same rotation when they are equal up to sign.
bool sameRotation(const std::vector<float>& a, const std::vector<float>& b, float tolerance)
{
    float dot = 0.0f;
    for (int i = 0; i < 4; ++i)
        dot += a[i] * b[i];
    return std::abs(std::abs(dot) - 1.0f) < tolerance;
}

// A STEP/LINEAR translation track with uneven key spacing: keys at 0, 1 and 3 s.
const std::vector<float> kTimes3 = {0.0f, 1.0f, 3.0f};
const std::vector<float> kValues3 = {0, 0, 0, 1, 2, 3, 5, 5, 5};

// A CUBICSPLINE track with non-uniform intervals (0.5 s, then 1.5 s). Per key: in-tangent, value, out-tangent.
const std::vector<float> kCubicTimes = {0.0f, 0.5f, 2.0f};
const std::vector<float> kCubicValues = concat({
    {9, 9, 9},
    {0, 0, 0},
    {4, 0, 0}, // key 0: the in-tangent of the first key is never used
    {-2, 8, 0},
    {1, 0, 2},
    {2, 1, 0}, // key 1
    {0, -2, 6},
    {3, 4, -2},
    {7, 7, 7}, // key 2: the out-tangent of the last key is never used
});

} // namespace

class TestAnimationSampling : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void sampleValue_data();
    void sampleValue();
    void rotation_data();
    void rotation();
    void nearlyParallelRotationsUseNormalisedLerp();
    void cursorMatchesBinarySearch();
    void channelWithoutKeysWritesNothing();
    void mismatchedValuesAreIgnoredInRelease();
    void narrowRotationChannelStaysInItsComponents();
};

void TestAnimationSampling::sampleValue_data()
{
    QTest::addColumn<Channel>("channel");
    QTest::addColumn<float>("time");
    QTest::addColumn<std::vector<float>>("expected");

    const Channel step = makeChannel(AnimationPath::Translation, Interpolation::Step, kTimes3, kValues3);
    QTest::newRow("step before first key") << step << -1.0f << std::vector<float>{0, 0, 0};
    QTest::newRow("step inside first interval") << step << 0.99f << std::vector<float>{0, 0, 0};
    QTest::newRow("step on a key") << step << 1.0f << std::vector<float>{1, 2, 3};
    QTest::newRow("step just before last key") << step << 2.999f << std::vector<float>{1, 2, 3};
    QTest::newRow("step on last key") << step << 3.0f << std::vector<float>{5, 5, 5};
    QTest::newRow("step after last key") << step << 10.0f << std::vector<float>{5, 5, 5};

    const Channel linear = makeChannel(AnimationPath::Translation, Interpolation::Linear, kTimes3, kValues3);
    QTest::newRow("linear before first key") << linear << -5.0f << std::vector<float>{0, 0, 0};
    QTest::newRow("linear quarter of first interval") << linear << 0.25f << std::vector<float>{0.25f, 0.5f, 0.75f};
    // Second interval is 2 s long: t = 2 is u = 0.5 between (1,2,3) and (5,5,5).
    QTest::newRow("linear middle of long interval") << linear << 2.0f << std::vector<float>{3.0f, 3.5f, 4.0f};
    QTest::newRow("linear after last key") << linear << 4.0f << std::vector<float>{5, 5, 5};
    QTest::newRow("linear NaN time takes first key")
        << linear << std::numeric_limits<float>::quiet_NaN() << std::vector<float>{0, 0, 0};

    const Channel scale = makeChannel(AnimationPath::Scale, Interpolation::Linear, {1.0f, 2.0f}, {1, 1, 1, 3, 0.5f, 1});
    QTest::newRow("linear scale") << scale << 1.5f << std::vector<float>{2.0f, 0.75f, 1.0f};
    QTest::newRow("linear scale clamps before") << scale << 0.0f << std::vector<float>{1, 1, 1};

    const Channel cubic =
        makeChannel(AnimationPath::Translation, Interpolation::CubicSpline, kCubicTimes, kCubicValues);
    // Clamping returns the value element, never a tangent.
    QTest::newRow("cubic before first key") << cubic << -1.0f << std::vector<float>{0, 0, 0};
    QTest::newRow("cubic after last key") << cubic << 5.0f << std::vector<float>{3, 4, -2};
    QTest::newRow("cubic on middle key") << cubic << 0.5f << std::vector<float>{1, 0, 2};
    // t = 0.25: interval 0 (td = 0.5), u = 0.5: h00 = 0.5, h10 = 0.125, h01 = 0.5, h11 = -0.125.
    // p = 0.5*v0 + 0.125*0.5*b0 + 0.5*v1 - 0.125*0.5*a1, with v0 = 0, b0 = (4,0,0), v1 = (1,0,2), a1 = (-2,8,0).
    QTest::newRow("cubic middle of short interval")
        << cubic << 0.25f << std::vector<float>{0.25f + 0.5f + 0.125f, -0.5f, 1.0f};
    // t = 1.25: interval 1 (td = 1.5), u = 0.5; v1 = (1,0,2), b1 = (2,1,0), v2 = (3,4,-2), a2 = (0,-2,6).
    QTest::newRow("cubic middle of long interval")
        << cubic << 1.25f << std::vector<float>{0.5f + 0.375f + 1.5f, 0.1875f + 2.0f + 0.375f, 1.0f - 1.0f - 1.125f};
    // t = 1.0: interval 1, u = 1/3: h00 = 20/27, h10 = 4/27, h01 = 7/27, h11 = -2/27.
    QTest::newRow("cubic third of long interval")
        << cubic << 1.0f
        << std::vector<float>{(20.0f + 4.0f * 1.5f * 2.0f + 7.0f * 3.0f) / 27.0f,
                              (4.0f * 1.5f * 1.0f + 7.0f * 4.0f + 2.0f * 1.5f * 2.0f) / 27.0f,
                              (20.0f * 2.0f - 7.0f * 2.0f - 2.0f * 1.5f * 6.0f) / 27.0f};

    QTest::newRow("one key linear before")
        << makeChannel(AnimationPath::Translation, Interpolation::Linear, {2.0f}, {7, 8, 9}) << 0.0f
        << std::vector<float>{7, 8, 9};
    QTest::newRow("one key linear after")
        << makeChannel(AnimationPath::Translation, Interpolation::Linear, {2.0f}, {7, 8, 9}) << 5.0f
        << std::vector<float>{7, 8, 9};
    QTest::newRow("one key step on the key")
        << makeChannel(AnimationPath::Scale, Interpolation::Step, {2.0f}, {7, 8, 9}) << 2.0f
        << std::vector<float>{7, 8, 9};
    QTest::newRow("one key cubic takes the value element")
        << makeChannel(AnimationPath::Translation, Interpolation::CubicSpline, {2.0f}, {1, 1, 1, 7, 8, 9, 2, 2, 2})
        << 3.0f << std::vector<float>{7, 8, 9};

    Channel weights = makeChannel(AnimationPath::Weights, Interpolation::Linear, {0.0f, 1.0f}, {0, 1, 1, 0});
    weights.components = 2;
    QTest::newRow("weights linear") << weights << 0.25f << std::vector<float>{0.25f, 0.75f};
    Channel weightsStep = weights;
    weightsStep.interpolation = Interpolation::Step;
    QTest::newRow("weights step") << weightsStep << 0.75f << std::vector<float>{0, 1};
}

void TestAnimationSampling::sampleValue()
{
    QFETCH(Channel, channel);
    QFETCH(float, time);
    QFETCH(std::vector<float>, expected);
    std::vector<float> out(static_cast<std::size_t>(channel.components), -123.0f);
    sampleChannel(channel, time, out.data());
    for (std::size_t i = 0; i < expected.size(); ++i)
        QVERIFY2(std::abs(out[i] - expected[i]) < 1e-5f,
                 qPrintable(QStringLiteral("component %1: %2 != %3").arg(i).arg(out[i]).arg(expected[i])));
}

void TestAnimationSampling::rotation_data()
{
    QTest::addColumn<Channel>("channel");
    QTest::addColumn<float>("time");
    QTest::addColumn<std::vector<float>>("expected");

    const auto identity = axisAngle(0, 0, 1, 0);
    const auto y90 = axisAngle(0, 1, 0, 90);
    const auto z120 = axisAngle(0, 0, 1, 120);
    const auto linear = [](std::vector<float> a, std::vector<float> b) {
        return makeChannel(AnimationPath::Rotation, Interpolation::Linear, {0.0f, 1.0f}, concat({a, b}));
    };

    QTest::newRow("slerp half of 90 about y") << linear(identity, y90) << 0.5f << axisAngle(0, 1, 0, 45);
    // Slerp, not lerp: a third of 120 degrees is exactly 40 degrees.
    QTest::newRow("slerp third of 120 about z") << linear(identity, z120) << 1.0f / 3.0f << axisAngle(0, 0, 1, 40);
    // -q is the same rotation as q: the shortest arc still goes 40 degrees, not the other way round.
    QTest::newRow("slerp shortest arc with -q")
        << linear(identity, negated(z120)) << 1.0f / 3.0f << axisAngle(0, 0, 1, 40);
    QTest::newRow("slerp shortest arc with -q first")
        << linear(negated(identity), z120) << 1.0f / 3.0f << axisAngle(0, 0, 1, 40);
    QTest::newRow("q to -q stays put") << linear(y90, negated(y90)) << 0.5f << y90;
    QTest::newRow("slerp clamps before") << linear(identity, y90) << -1.0f << identity;
    QTest::newRow("slerp clamps after") << linear(identity, y90) << 2.0f << y90;

    // A non-unit key is normalised on output.
    QTest::newRow("step normalises") << makeChannel(AnimationPath::Rotation, Interpolation::Step, {0.0f, 1.0f},
                                                    {0, 0, 0, 2, 0, 2, 0, 0})
                                     << 0.5f << identity;

    // Zero tangents: at u = 0.5 the Hermite blend is 0.5*(q0 + q1), which normalised is the 45 degree rotation.
    std::vector<float> zero(4, 0.0f);
    QTest::newRow("cubic rotation normalised")
        << makeChannel(AnimationPath::Rotation, Interpolation::CubicSpline, {0.0f, 2.0f},
                       concat({zero, identity, zero, zero, y90, zero}))
        << 1.0f << axisAngle(0, 1, 0, 45);
    QTest::newRow("cubic rotation clamps to value, not tangent")
        << makeChannel(AnimationPath::Rotation, Interpolation::CubicSpline, {0.0f, 2.0f},
                       concat({{1, 0, 0, 0}, identity, zero, zero, y90, {0, 0, 1, 0}}))
        << 3.0f << y90;
}

void TestAnimationSampling::rotation()
{
    QFETCH(Channel, channel);
    QFETCH(float, time);
    QFETCH(std::vector<float>, expected);
    std::vector<float> out(4, 0.0f);
    sampleChannel(channel, time, out.data());
    const float length = std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2] + out[3] * out[3]);
    QVERIFY(std::abs(length - 1.0f) < 1e-5f);
    QVERIFY2(sameRotation(out, expected, 1e-5f),
             qPrintable(QStringLiteral("got (%1 %2 %3 %4)").arg(out[0]).arg(out[1]).arg(out[2]).arg(out[3])));
}

void TestAnimationSampling::nearlyParallelRotationsUseNormalisedLerp()
{
    // 0.02 degrees apart: slerp's sin(theta) would be tiny; the normalised lerp must still give a unit
    // quaternion at the right angle.
    const auto a = axisAngle(1, 0, 0, 0.0f);
    const auto b = axisAngle(1, 0, 0, 0.02f);
    const Channel c = makeChannel(AnimationPath::Rotation, Interpolation::Linear, {0.0f, 1.0f}, concat({a, b}));
    float out[4];
    sampleChannel(c, 0.5f, out);
    const auto expected = axisAngle(1, 0, 0, 0.01f);
    for (int i = 0; i < 4; ++i)
        QVERIFY(std::abs(out[i] - expected[static_cast<std::size_t>(i)]) < 1e-6f);
    QVERIFY(std::abs(out[0] * out[0] + out[1] * out[1] + out[2] * out[2] + out[3] * out[3] - 1.0f) < 1e-6f);
}

void TestAnimationSampling::cursorMatchesBinarySearch()
{
    // Irregular key times, all three interpolations, times played forwards, backwards and jumping.
    std::vector<float> times;
    float t = 0.0f;
    for (int k = 0; k < 40; ++k) {
        times.push_back(t);
        t += 0.01f + 0.05f * static_cast<float>((k * 7) % 5);
    }
    const float end = times.back();
    for (Interpolation interpolation : {Interpolation::Step, Interpolation::Linear, Interpolation::CubicSpline}) {
        const std::size_t perKey = interpolation == Interpolation::CubicSpline ? 9 : 3;
        std::vector<float> values(times.size() * perKey);
        for (std::size_t i = 0; i < values.size(); ++i)
            values[i] = std::sin(static_cast<float>(i) * 0.7f);
        const Channel c = makeChannel(AnimationPath::Translation, interpolation, times, values);

        std::vector<float> queries;
        for (int i = -10; i <= 400; ++i)
            queries.push_back(end * static_cast<float>(i) / 390.0f); // forwards, past both ends
        for (int i = 400; i >= -10; i -= 3)
            queries.push_back(end * static_cast<float>(i) / 390.0f); // backwards
        for (int i = 0; i < 100; ++i)
            queries.push_back(end * static_cast<float>((i * 37) % 101) / 100.0f); // jumps
        queries.insert(queries.end(), times.begin(), times.end());                // exactly on keys

        std::uint32_t cursor = 0;
        for (float q : queries) {
            float plain[3];
            float cursored[3];
            sampleChannel(c, q, plain);
            sampleChannel(c, q, cursored, cursor);
            QVERIFY(cursor + 1 < times.size());
            for (int i = 0; i < 3; ++i)
                QCOMPARE(cursored[i], plain[i]);
        }
        // A cursor that is garbage (e.g. kept from another channel) is still safe.
        cursor = 1000000;
        float plain[3];
        float cursored[3];
        sampleChannel(c, end * 0.5f, plain);
        sampleChannel(c, end * 0.5f, cursored, cursor);
        for (int i = 0; i < 3; ++i)
            QCOMPARE(cursored[i], plain[i]);
    }
}

void TestAnimationSampling::channelWithoutKeysWritesNothing()
{
    const Channel empty = makeChannel(AnimationPath::Translation, Interpolation::Linear, {}, {});
    float out[3] = {4, 5, 6};
    sampleChannel(empty, 1.0f, out);
    std::uint32_t cursor = 0;
    sampleChannel(empty, 1.0f, out, cursor);
    QCOMPARE(out[0], 4.0f);
    QCOMPARE(out[1], 5.0f);
    QCOMPARE(out[2], 6.0f);
}

void TestAnimationSampling::mismatchedValuesAreIgnoredInRelease()
{
#ifdef NDEBUG
    // A caller mistake (asserted in debug builds): values do not match keys * components. Release
    // builds must not read past the array; they leave the output alone.
    const Channel shortValues = makeChannel(AnimationPath::Translation, Interpolation::Linear, {0, 1}, {1, 2, 3});
    const Channel cubicAsLinear =
        makeChannel(AnimationPath::Translation, Interpolation::CubicSpline, {0, 1}, {1, 2, 3, 4, 5, 6});
    for (const Channel& c : {shortValues, cubicAsLinear}) {
        float out[3] = {4, 5, 6};
        sampleChannel(c, 0.5f, out);
        std::uint32_t cursor = 0;
        sampleChannel(c, 0.5f, out, cursor);
        QCOMPARE(out[0], 4.0f);
        QCOMPARE(out[2], 6.0f);
    }
#else
    QSKIP("caller mistakes are assertions in debug builds");
#endif
}

void TestAnimationSampling::narrowRotationChannelStaysInItsComponents()
{
    // A rotation channel with 3 components is not a quaternion: it is sampled like a vector and nothing
    // is written past its 3 floats (no normalisation reading or writing a fourth).
    for (Interpolation interpolation : {Interpolation::Step, Interpolation::Linear, Interpolation::CubicSpline}) {
        Channel c = makeChannel(AnimationPath::Rotation, interpolation, {0.0f, 1.0f}, {});
        c.components = 3;
        c.values = interpolation == Interpolation::CubicSpline
                       ? std::vector<float>{0, 0, 0, 2, 2, 2, 0, 0, 0, 0, 0, 0, 4, 4, 4, 0, 0, 0}
                       : std::vector<float>{2, 2, 2, 4, 4, 4};
        for (float t : {-1.0f, 0.5f, 2.0f}) {
            float out[4] = {0, 0, 0, 99};
            sampleChannel(c, t, out);
            QCOMPARE(out[3], 99.0f);
            const float expected = t < 0 ? 2.0f : (t > 1 ? 4.0f : (interpolation == Interpolation::Step ? 2.0f : 3.0f));
            QCOMPARE(out[0], expected);
        }
    }
}

QTEST_GUILESS_MAIN(TestAnimationSampling)
#include "test_animation_sampling.moc"
