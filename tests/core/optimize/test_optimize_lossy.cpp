// `lossy`: the error actually introduced (measured by dense sampling against the input curve) never
// exceeds the tolerance, and for the same maximum error it keeps no more keys than a gltf-transform-style
// greedy pass (each key compared with the interpolation from the last KEPT key only).
#include "core/animation/pose.h"
#include "core/optimize/keyframe_optimizer.h"
#include "core/optimize/track_error.h"
#include "tests/core/optimize/optimize_fixtures.h"
#include "tests/support/test_support.h"

#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <functional>

using namespace rigscope;

namespace {

enum class Curve { Sine, Noise, Jumps, StepNoise, Rotation, CubicSine, Weights };

Channel makeCurve(Curve curve, int keys = 600)
{
    std::mt19937 random(99);
    std::normal_distribution<float> noise(0.0f, 0.01f);
    std::vector<float> times;
    std::vector<float> values;
    glm::vec3 walk(0.0f);
    for (int k = 0; k < keys; ++k) {
        const float t = float(k) / 60.0f;
        times.push_back(t);
        switch (curve) {
        case Curve::Sine: values.insert(values.end(), {std::sin(t), 0.5f * std::cos(2.0f * t), 0.1f * t}); break;
        case Curve::Noise:
        case Curve::StepNoise:
            walk += glm::vec3(noise(random), noise(random), noise(random));
            values.insert(values.end(), {walk.x, walk.y, walk.z});
            break;
        case Curve::Jumps: {
            // Plateaus with ramps, and a jump (two keys at one time) every 100 keys.
            const float level = float((k / 100) % 3);
            values.insert(values.end(), {level + 0.001f * float(k % 100), 0.0f, level});
            if (k % 100 == 99 && k + 1 < keys) {
                times.push_back(t);
                values.insert(values.end(), {level + 5.0f, 1.0f, level});
            }
            break;
        }
        case Curve::Rotation: {
            const glm::vec3 axis = glm::normalize(glm::vec3(1.0f, std::sin(t), 0.3f));
            const glm::quat q = glm::angleAxis(2.0f * std::sin(0.7f * t), axis);
            values.insert(values.end(), {q.x, q.y, q.z, q.w});
            break;
        }
        case Curve::CubicSine:
            // [in-tangent, value, out-tangent] with the analytic derivative as both tangents.
            values.insert(values.end(), {std::cos(t), -std::sin(2.0f * t), 0.1f, std::sin(t), 0.5f * std::cos(2.0f * t),
                                         0.1f * t, std::cos(t), -std::sin(2.0f * t), 0.1f});
            break;
        case Curve::Weights:
            values.insert(values.end(), {0.5f + 0.5f * std::sin(3.0f * t), 0.5f - 0.5f * std::sin(3.0f * t)});
            break;
        }
    }
    switch (curve) {
    case Curve::Rotation: return test::makeChannel(AnimationPath::Rotation, Interpolation::Linear, 4, times, values);
    case Curve::CubicSine:
        return test::makeChannel(AnimationPath::Translation, Interpolation::CubicSpline, 3, times, values);
    case Curve::StepNoise: return test::makeChannel(AnimationPath::Translation, Interpolation::Step, 3, times, values);
    case Curve::Weights: return test::makeChannel(AnimationPath::Weights, Interpolation::Linear, 2, times, values);
    default: return test::makeChannel(AnimationPath::Translation, Interpolation::Linear, 3, times, values);
    }
}

// The reference greedy (as gltf-transform's resample does it): an interior key goes when the interpolation
// between the last kept key and the next input key reproduces it within `tolerance`.
Channel greedyResample(const Channel& input, double tolerance)
{
    const std::size_t c = std::size_t(input.components);
    Channel out = input;
    out.times.clear();
    out.values.clear();
    const std::size_t n = input.keyCount();
    Channel pair = input;
    pair.times.resize(2);
    pair.values.resize(2 * c);
    std::vector<float> lastKept(input.values.begin(), input.values.begin() + std::ptrdiff_t(c));
    float lastTime = input.times[0];
    out.times.push_back(lastTime);
    out.values.insert(out.values.end(), lastKept.begin(), lastKept.end());
    std::vector<float> sampled(c);
    std::vector<float> key(c);
    for (std::size_t i = 1; i + 1 < n; ++i) {
        pair.times = {lastTime, input.times[i + 1]};
        std::copy(lastKept.begin(), lastKept.end(), pair.values.mutableData());
        std::copy(input.values.begin() + std::ptrdiff_t((i + 1) * c),
                  input.values.begin() + std::ptrdiff_t((i + 2) * c), pair.values.mutableData() + std::ptrdiff_t(c));
        sampleChannel(pair, input.times[i], sampled.data());
        std::copy(input.values.begin() + std::ptrdiff_t(i * c), input.values.begin() + std::ptrdiff_t((i + 1) * c),
                  key.begin());
        if (input.path == AnimationPath::Rotation) {
            const float len = std::sqrt(key[0] * key[0] + key[1] * key[1] + key[2] * key[2] + key[3] * key[3]);
            for (float& x : key)
                x /= len;
        }
        if (trackValueError(input.path, input.components, sampled.data(), key.data(), 0.0) > tolerance) {
            lastTime = input.times[i];
            std::copy(input.values.begin() + std::ptrdiff_t(i * c), input.values.begin() + std::ptrdiff_t((i + 1) * c),
                      lastKept.begin());
            out.times.push_back(lastTime);
            out.values.insert(out.values.end(), lastKept.begin(), lastKept.end());
        }
    }
    out.times.push_back(input.times.back());
    out.values.insert(out.values.end(), input.values.end() - std::ptrdiff_t(c), input.values.end());
    return out;
}

// Float rounding of the sampler itself, far below any tolerance tested here.
constexpr double kRounding = 1e-6;

} // namespace

Q_DECLARE_METATYPE(Curve)

class TestOptimizeLossy : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void errorWithinTolerance_data();
    void errorWithinTolerance();
    void fewerKeysThanGreedy_data();
    void fewerKeysThanGreedy();
    void errorDistanceBoundsDisplacement();
    void jumpsStayJumps();
    void toleranceDerivation();
};

void TestOptimizeLossy::errorWithinTolerance_data()
{
    QTest::addColumn<Curve>("curve");
    QTest::addColumn<double>("tolerance");
    const std::pair<const char*, Curve> curves[] = {{"sine", Curve::Sine},         {"noise", Curve::Noise},
                                                    {"jumps", Curve::Jumps},       {"step noise", Curve::StepNoise},
                                                    {"rotation", Curve::Rotation}, {"cubic sine", Curve::CubicSine},
                                                    {"weights", Curve::Weights}};
    for (const auto& [name, curve] : curves)
        for (double tolerance : {1e-2, 1e-3, 1e-4})
            QTest::newRow(qPrintable(QStringLiteral("%1 %2").arg(QLatin1String(name)).arg(tolerance)))
                << curve << tolerance;
}

void TestOptimizeLossy::errorWithinTolerance()
{
    QFETCH(Curve, curve);
    QFETCH(double, tolerance);
    const Channel input = makeCurve(curve);
    Channel output = input;
    OptimizeOptions options{OptimizeMode::Lossy, OptimizeTolerances{}};
    options.tolerances.translation = options.tolerances.rotation = options.tolerances.weights = tolerance;
    KeyframeOptimizer optimizer(options);
    const TrackStats s = optimizer.optimizeChannel(output);
    QCOMPARE(s.keysAfter + s.removedSameTime + s.removedConstant + s.removedByTolerance, s.keysBefore);
    QCOMPARE(s.keysAfter, std::uint64_t(output.keyCount()));
    QVERIFY(s.maxError <= tolerance);
    const double dense = test::denseMaxError(input, output, 15);
    QVERIFY2(dense <= tolerance + kRounding,
             qPrintable(QStringLiteral("dense error %1 > tolerance %2").arg(dense).arg(tolerance)));
    // Noise of 0.01 per key cannot lose keys at much smaller tolerances; everything else must.
    const bool noisy = curve == Curve::Noise || curve == Curve::StepNoise;
    if (!noisy || tolerance >= 1e-2)
        QVERIFY2(s.keysAfter < s.keysBefore, "smooth or plateaued curves must lose keys");
    qInfo("keys %llu -> %llu, reported %.3g, dense %.3g", static_cast<unsigned long long>(s.keysBefore),
          static_cast<unsigned long long>(s.keysAfter), s.maxError, dense);
}

void TestOptimizeLossy::fewerKeysThanGreedy_data()
{
    QTest::addColumn<Curve>("curve");
    QTest::addColumn<double>("tolerance");
    for (double tolerance : {1e-2, 3e-3, 1e-3}) {
        QTest::newRow(qPrintable(QStringLiteral("sine %1").arg(tolerance))) << Curve::Sine << tolerance;
        QTest::newRow(qPrintable(QStringLiteral("noise %1").arg(tolerance))) << Curve::Noise << tolerance;
        QTest::newRow(qPrintable(QStringLiteral("rotation %1").arg(tolerance))) << Curve::Rotation << tolerance;
        QTest::newRow(qPrintable(QStringLiteral("weights %1").arg(tolerance))) << Curve::Weights << tolerance;
    }
}

void TestOptimizeLossy::fewerKeysThanGreedy()
{
    QFETCH(Curve, curve);
    QFETCH(double, tolerance);
    const Channel input = makeCurve(curve, 2000);
    const Channel greedy = greedyResample(input, tolerance);
    const double greedyError = test::denseMaxError(input, greedy, 15);

    // Ours, asked for the error the greedy pass actually introduced.
    Channel ours = input;
    OptimizeOptions options{OptimizeMode::Lossy, OptimizeTolerances{}};
    options.tolerances.translation = options.tolerances.rotation = options.tolerances.weights = greedyError;
    KeyframeOptimizer optimizer(options);
    optimizer.optimizeChannel(ours);
    const double oursError = test::denseMaxError(input, ours, 15);
    qInfo("nominal %.3g: greedy %zu keys at max error %.3g (%.1fx nominal); ours %zu keys at %.3g", tolerance,
          greedy.keyCount(), greedyError, greedyError / tolerance, ours.keyCount(), oursError);
    QVERIFY(oursError <= greedyError + kRounding);
    QVERIFY2(ours.keyCount() <= greedy.keyCount(),
             qPrintable(QStringLiteral("ours %1 keys, greedy %2").arg(ours.keyCount()).arg(greedy.keyCount())));
    // On smooth curves the greedy pass's error accumulates far past its nominal tolerance.
    if (curve == Curve::Sine || curve == Curve::Rotation)
        QVERIFY2(greedyError > 2.0 * tolerance, "the greedy pass overshoots its nominal tolerance");
}

void TestOptimizeLossy::errorDistanceBoundsDisplacement()
{
    const Channel input = makeCurve(Curve::Rotation);
    Channel output = input;
    const double distance = 2.0;
    const double tolerance = 0.01; // file units of skin displacement at 2 units from the joint
    KeyframeOptimizer optimizer({OptimizeMode::Lossy, OptimizeTolerances::fromLinear(tolerance, distance)});
    const TrackStats s = optimizer.optimizeChannel(output);
    QVERIFY(s.keysAfter < s.keysBefore);
    QVERIFY(s.maxError <= tolerance);
    // Points at `distance` from the joint, in several directions, move at most `tolerance`.
    const glm::vec3 directions[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, glm::normalize(glm::vec3(1, -1, 2))};
    double worst = 0.0;
    for (int i = 0; i < 6000; ++i) {
        const float t = input.times.back() * float(i) / 6000.0f;
        float a[4];
        float b[4];
        sampleChannel(input, t, a);
        sampleChannel(output, t, b);
        const glm::quat qa(a[3], a[0], a[1], a[2]);
        const glm::quat qb(b[3], b[0], b[1], b[2]);
        for (const glm::vec3& d : directions)
            worst = std::max(worst, double(glm::length(qa * (d * float(distance)) - qb * (d * float(distance)))));
    }
    QVERIFY2(worst <= tolerance + 1e-5, qPrintable(QString::number(worst)));
    // The same track with the angle measure at the equivalent angle keeps the same keys.
    Channel angular = input;
    OptimizeTolerances angle = OptimizeTolerances::fromLinear(tolerance);
    angle.rotation = 2.0 * std::asin(tolerance / (2.0 * distance));
    KeyframeOptimizer byAngle({OptimizeMode::Lossy, angle});
    QCOMPARE(byAngle.optimizeChannel(angular).keysAfter, s.keysAfter);
}

void TestOptimizeLossy::jumpsStayJumps()
{
    const Channel input = makeCurve(Curve::Jumps);
    Channel output = input;
    KeyframeOptimizer optimizer({OptimizeMode::Lossy, OptimizeTolerances::fromLinear(0.05)});
    optimizer.optimizeChannel(output);
    int jumpsBefore = 0;
    int jumpsAfter = 0;
    for (std::size_t k = 0; k + 1 < input.keyCount(); ++k)
        jumpsBefore += input.times[k] == input.times[k + 1];
    for (std::size_t k = 0; k + 1 < output.keyCount(); ++k)
        jumpsAfter += output.times[k] == output.times[k + 1];
    QCOMPARE(jumpsAfter, jumpsBefore);
    QVERIFY(jumpsBefore > 0);
}

void TestOptimizeLossy::toleranceDerivation()
{
    // --tolerance T alone: rotation tolerance is the angle whose chord at unit distance is T.
    const OptimizeTolerances t = OptimizeTolerances::fromLinear(0.01);
    QCOMPARE(t.translation, 0.01);
    QCOMPARE(t.scale, 0.01);
    QCOMPARE(t.weights, 0.01);
    QVERIFY(std::abs(2.0 * std::sin(t.rotation / 2.0) - 0.01) < 1e-15);
    QCOMPARE(OptimizeTolerances::fromLinear(5.0).rotation, M_PI);
    // With an error distance the rotation tolerance is a displacement, T itself.
    QCOMPARE(OptimizeTolerances::fromLinear(0.01, 3.0).rotation, 0.01);
    QVERIFY(std::abs(OptimizeTolerances::rotationFromAngle(M_PI / 3.0, 2.0) - 2.0) < 1e-12); // chord 2*2*sin(30deg)
    QCOMPARE(OptimizeTolerances::rotationFromAngle(0.5, 0.0), 0.5);
    QCOMPARE(t.forPath(AnimationPath::Rotation), t.rotation);
}

QTEST_GUILESS_MAIN(TestOptimizeLossy)
#include "test_optimize_lossy.moc"
