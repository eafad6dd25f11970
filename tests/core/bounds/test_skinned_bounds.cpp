// SkinnedBoundsEvaluator, clip bounds and the sample-time helpers, checked against brute force on
// random rigs (several meshes) and, when present, the sample character.

#include "core/bounds/skinned_bounds.h"
#include "core/io/character_import.h"
#include "tests/core/bounds/sphere_checks.h"
#include "tests/core/skinning/random_rig.h"
#include "tests/support/test_support.h"

#include <QFileInfo>
#include <QtTest>

#include <cmath>

using namespace rigscope;
using Floats = std::vector<float>;
Q_DECLARE_METATYPE(Floats)

namespace {

std::size_t countOutside(std::span<const float> xyz, const Aabb& box)
{
    std::size_t n = 0;
    for (std::size_t i = 0; i < xyz.size(); i += 3) {
        const glm::vec3 p(xyz[i], xyz[i + 1], xyz[i + 2]);
        if (glm::any(glm::lessThan(p, box.min)) || glm::any(glm::greaterThan(p, box.max)))
            ++n;
    }
    return n;
}

Character randomCharacter(int meshes, std::uint32_t seed = 5)
{
    test::RandomRigOptions options;
    options.seed = seed;
    options.meshCount = meshes;
    options.vertexCount = 700;
    options.jointCount = 12;
    return test::makeRandomCharacter(options);
}

} // namespace

class TestSkinnedBounds : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void frameBoundsMatchBruteForce()
    {
        const Character character = randomCharacter(2);
        SkinnedBoundsEvaluator evaluator(character);
        QCOMPARE(evaluator.selection().size(), std::size_t(2));
        QCOMPARE(evaluator.vertexCount(), std::size_t(1400));
        for (float t : {0.0f, 0.2f, 0.55f, 1.0f}) {
            const FrameBounds frame = evaluator.evaluate(&character.clips[0], t);
            QCOMPARE(frame.time, t);
            const Aabb box = computeAabb(evaluator.positions());
            QCOMPARE(frame.box.min, box.min);
            QCOMPARE(frame.box.max, box.max);
            QVERIFY(test::checkContainment(evaluator.positions(), frame.sphere).empty());
            const std::string support =
                test::checkSupport(evaluator.positions(), frame.sphere, evaluator.sphereContext().supportIndices());
            QVERIFY2(support.empty(), support.c_str());
            const double fraction = double(countOutside(evaluator.positions(), evaluator.bindPose().box)) / 1400.0;
            QVERIFY(std::abs(frame.outsideBindPose - fraction) < 1e-6);
            // Combined box = union of the mesh boxes.
            Aabb united;
            for (const Aabb& b : evaluator.meshBoxes())
                united.extend(b);
            QCOMPARE(united.min, box.min);
            QCOMPARE(united.max, box.max);
        }
    }

    void selectionOfOneMesh()
    {
        const Character character = randomCharacter(3);
        SkinnedBoundsEvaluator all(character);
        SkinnedBoundsEvaluator second(character, {1});
        QCOMPARE(second.vertexCount(), std::size_t(700));
        all.evaluate(&character.clips[0], 0.4f);
        const FrameBounds frame = second.evaluate(&character.clips[0], 0.4f);
        QCOMPARE(frame.box.min, all.meshBoxes()[1].min);
        QCOMPARE(frame.box.max, all.meshBoxes()[1].max);
        const std::span<const float> slice = all.positions().subspan(3 * 700, 3 * 700);
        QVERIFY(std::equal(slice.begin(), slice.end(), second.positions().begin()));
    }

    void bindPoseIsStoredShapeUnderNode()
    {
        const Character character = randomCharacter(1);
        SkinnedBoundsEvaluator evaluator(character);
        // The random rig's mesh node is scaled by 2 and moved by (5, -3, 2) in the root's frame.
        const SkinnedMeshData& mesh = evaluator.meshes()[0];
        const Aabb stored = computeAabb(mesh.positions);
        const glm::vec3 offset = character.nodes[0].rest.translation + glm::vec3(5.0f, -3.0f, 2.0f);
        QVERIFY(glm::length(evaluator.bindPose().box.min - (stored.min * 2.0f + offset)) < 1e-4f);
        QVERIFY(glm::length(evaluator.bindPose().box.max - (stored.max * 2.0f + offset)) < 1e-4f);
        QVERIFY(std::abs(evaluator.bindPose().sphere.radius - 2.0f * computeMinimalSphere(mesh.positions).radius) <
                1e-4f);
        // The rest pose of the random rig gives back the stored shape (inverse binds invert the rest pose),
        // which lies outside the moved and scaled bind box almost everywhere.
        const FrameBounds rest = evaluator.evaluate(nullptr, 3.0f);
        QCOMPARE(rest.time, 0.0f);
        QVERIFY(glm::length(rest.box.min - stored.min) < 1e-4f);
        QVERIFY(rest.outsideBindPose > 0.5f);
    }

    void clipBoundsAreExactOverFrames()
    {
        const Character character = randomCharacter(2, 8);
        SkinnedBoundsEvaluator evaluator(character);
        const std::vector<float> times = evenSampleTimes(character.clips[0].duration(), 25);
        const ClipBounds clip = computeClipBounds(evaluator, &character.clips[0], times);
        QCOMPARE(clip.frames.size(), times.size());
        Floats all;
        Aabb united;
        for (std::size_t f = 0; f < times.size(); ++f) {
            QCOMPARE(clip.frames[f].time, times[f]);
            const FrameBounds again = evaluator.evaluate(&character.clips[0], times[f]);
            QCOMPARE(again.sphere.radius, clip.frames[f].sphere.radius);
            all.insert(all.end(), evaluator.positions().begin(), evaluator.positions().end());
            united.extend(again.box);
        }
        QCOMPARE(clip.box.min, united.min);
        QCOMPARE(clip.box.max, united.max);
        const std::string contained = test::checkContainment(all, clip.sphere);
        QVERIFY2(contained.empty(), contained.c_str());
        const Sphere exact = computeMinimalSphere(all);
        QVERIFY2(std::abs(clip.sphere.radius - exact.radius) <= 1e-5f * exact.radius,
                 qPrintable(QStringLiteral("%1 vs %2").arg(clip.sphere.radius).arg(exact.radius)));
    }

    void clipBoundsOfNoTimes()
    {
        const Character character = randomCharacter(1);
        SkinnedBoundsEvaluator evaluator(character);
        const ClipBounds clip = computeClipBounds(evaluator, &character.clips[0], {});
        QVERIFY(clip.frames.empty());
        QVERIFY(clip.box.isEmpty());
        QVERIFY(clip.sphere.isEmpty());
    }

    void restPoseClipBounds()
    {
        const Character character = randomCharacter(1);
        SkinnedBoundsEvaluator evaluator(character);
        const float times[] = {0.0f};
        const ClipBounds clip = computeClipBounds(evaluator, nullptr, times);
        QCOMPARE(clip.frames.size(), std::size_t(1));
        QVERIFY(std::abs(clip.sphere.radius - clip.frames[0].sphere.radius) <= 1e-6f * clip.sphere.radius);
    }

    void fractionOutside_data()
    {
        QTest::addColumn<Floats>("points");
        QTest::addColumn<float>("expected");
        QTest::newRow("no points") << Floats{} << 0.0f;
        QTest::newRow("inside") << Floats{0, 0, 0} << 0.0f;
        QTest::newRow("on the faces") << Floats{1, 1, 1, -1, -1, -1, 1, 0, -1} << 0.0f;
        QTest::newRow("one of four outside") << Floats{0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 0} << 0.25f;
        QTest::newRow("each axis") << Floats{2, 0, 0, 0, -2, 0, 0, 0, 1.0001f} << 1.0f;
    }
    void fractionOutside()
    {
        QFETCH(Floats, points);
        QFETCH(float, expected);
        Aabb box;
        box.min = glm::vec3(-1.0f);
        box.max = glm::vec3(1.0f);
        QCOMPARE(rigscope::fractionOutside(points, box), expected);
        // An empty box has every point outside.
        if (!points.empty())
            QCOMPARE(rigscope::fractionOutside(points, Aabb{}), 1.0f);
    }

    void sampleTimes()
    {
        QCOMPARE(evenSampleTimes(2.0f, 1), std::vector<float>({0.0f}));
        QCOMPARE(evenSampleTimes(2.0f, 2), std::vector<float>({0.0f, 2.0f}));
        QCOMPARE(evenSampleTimes(2.0f, 5), std::vector<float>({0.0f, 0.5f, 1.0f, 1.5f, 2.0f}));
        QCOMPARE(evenSampleTimes(0.0f, 3), std::vector<float>({0.0f, 0.0f, 0.0f}));
        QCOMPARE(rateSampleTimes(1.0f, 4.0), std::vector<float>({0.0f, 0.25f, 0.5f, 0.75f, 1.0f}));
        QCOMPARE(rateSampleTimes(1.0f, 3.0), std::vector<float>({0.0f, float(1.0 / 3), float(2.0 / 3), 1.0f}));
        QCOMPARE(rateSampleTimes(0.9f, 2.0), std::vector<float>({0.0f, 0.5f, 0.9f}));
        QCOMPARE(rateSampleTimes(0.0f, 30.0), std::vector<float>({0.0f}));
        const std::vector<float> many = rateSampleTimes(20.0f, 30.0);
        QCOMPARE(many.size(), std::size_t(601));
        QCOMPARE(many.back(), 20.0f);
        Clip clip;
        Channel a, b;
        a.times = {0.0f, 0.5f, 1.0f};
        b.times = {0.25f, 0.5f, 2.0f};
        clip.channels = {a, b};
        QCOMPARE(clipKeyTimes(clip), std::vector<float>({0.0f, 0.25f, 0.5f, 1.0f, 2.0f}));
        QVERIFY(clipKeyTimes(Clip{}).empty());
    }

    void sampleCharacter()
    {
        const QString path = test::samplePath();
        if (!QFileInfo::exists(path))
            QSKIP("the sample character is not generated yet");
        const Result<Character> character = loadCharacter(path.toStdString());
        QVERIFY(character.ok());
        SkinnedBoundsEvaluator evaluator(*character);
        QVERIFY(evaluator.vertexCount() > 0);
        const FrameBounds rest = evaluator.evaluate(nullptr, 0.0f);
        QVERIFY(test::checkContainment(evaluator.positions(), rest.sphere).empty());
        for (const Clip& clip : character->clips) {
            const std::vector<float> times = clipKeyTimes(clip);
            const ClipBounds bounds = computeClipBounds(evaluator, &clip, times);
            for (const FrameBounds& f : bounds.frames) {
                QVERIFY(f.outsideBindPose >= 0.0f && f.outsideBindPose <= 1.0f);
                QVERIFY(glm::all(glm::greaterThanEqual(f.box.min, bounds.box.min)));
            }
        }
    }
};

QTEST_GUILESS_MAIN(TestSkinnedBounds)
#include "test_skinned_bounds.moc"
