// The A/B comparison of two clips: the largest world-space joint distance, on hand-computed poses (a moved
// and a turned root), a clip against itself and against its lossless reduction (0), and a lossy one (> 0).

#include "core/animation/sample_times.h"
#include "core/evaluation/pose_comparison.h"
#include "core/optimize/keyframe_optimizer.h"
#include "tests/core/evaluation/evaluation_rigs.h"

#include <QTest>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <numbers>

using namespace rigscope;

namespace {

// A root joint at the origin and a child joint 1 m above it, one skin, no mesh.
Character twoJoints()
{
    Character c;
    Node root;
    root.name = "root";
    root.children = {1};
    Node child;
    child.name = "child";
    child.parent = 0;
    child.rest.translation = glm::vec3(0.0f, 1.0f, 0.0f);
    c.nodes = {root, child};
    c.sceneRoots = {0};
    Skin skin;
    skin.joints = {0, 1};
    skin.inverseBindMatrices = {glm::mat4(1.0f), glm::mat4(1.0f)};
    c.skins.push_back(skin);
    return c;
}

Clip constantClip(AnimationPath path, std::vector<float> value)
{
    Channel channel;
    channel.targetNode = 0;
    channel.path = path;
    channel.components = int(value.size());
    channel.times = {0.0f, 1.0f};
    std::vector<float> values = value;
    values.insert(values.end(), value.begin(), value.end());
    channel.values = values;
    Clip clip;
    clip.channels.push_back(channel);
    return clip;
}

} // namespace

class TestPoseComparison : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void handComputed_data()
    {
        QTest::addColumn<int>("path"); // 0 translation, 1 rotation
        QTest::addColumn<double>("error");
        // Both joints move by (0.3, 0.4, 0): 0.5 m.
        QTest::newRow("root moved 0.5 m") << 0 << 0.5;
        // 90 degrees about z: the root stays, the child goes from (0, 1, 0) to (-1, 0, 0): sqrt(2) m.
        QTest::newRow("root turned 90 degrees") << 1 << std::sqrt(2.0);
    }
    void handComputed()
    {
        QFETCH(int, path);
        QFETCH(double, error);
        const Character character = twoJoints();
        const CharacterEvaluation evaluation(character);
        PoseComparison comparison(evaluation);
        QCOMPARE(comparison.joints(), std::vector<int>({0, 1}));
        const Clip rest = constantClip(AnimationPath::Translation, {0.0f, 0.0f, 0.0f});
        const glm::quat q = glm::angleAxis(float(std::numbers::pi / 2.0), glm::vec3(0.0f, 0.0f, 1.0f));
        const Clip moved = path == 0 ? constantClip(AnimationPath::Translation, {0.3f, 0.4f, 0.0f})
                                     : constantClip(AnimationPath::Rotation, {q.x, q.y, q.z, q.w});
        for (const float t : {0.0f, 0.5f, 1.0f}) {
            QVERIFY(std::abs(comparison.maxJointError(rest, moved, t) - error) < 1e-6);
            QVERIFY(std::abs(comparison.maxJointError(moved, rest, t) - error) < 1e-6); // symmetric
        }
    }

    void sameClipAndLosslessAreZero()
    {
        const Character character = test::evaluationCharacter(1, 3);
        const CharacterEvaluation evaluation(character);
        PoseComparison comparison(evaluation);
        const Clip& original = character.clips[0];
        Character reduced = character;
        KeyframeOptimizer lossless(OptimizeOptions{});
        lossless.optimizeCharacter(reduced);
        for (const float t : evenSampleTimes(original.duration(), 23)) {
            QCOMPARE(comparison.maxJointError(original, original, t), 0.0);
            const double error = comparison.maxJointError(original, reduced.clips[0], t);
            QVERIFY2(error <= 1e-6, qPrintable(QString::number(error)));
        }
    }

    void lossyMovesJoints()
    {
        const Character character = test::evaluationCharacter(1, 4);
        const CharacterEvaluation evaluation(character);
        PoseComparison comparison(evaluation);
        Character reduced = character;
        OptimizeOptions options;
        options.mode = OptimizeMode::Lossy;
        options.tolerances = OptimizeTolerances::fromLinear(0.2, 0.0);
        options.tolerances.rotation = OptimizeTolerances::rotationFromAngle(0.3, 0.0);
        KeyframeOptimizer lossy(options);
        const FileStats stats = lossy.optimizeCharacter(reduced);
        QVERIFY(stats.totals.keysAfter < stats.totals.keysBefore);
        double worst = 0.0;
        for (const float t : evenSampleTimes(character.clips[0].duration(), 101))
            worst = std::max(worst, comparison.maxJointError(character.clips[0], reduced.clips[0], t));
        QVERIFY2(worst > 1e-4, qPrintable(QString::number(worst)));
    }

    void noJoints()
    {
        QCOMPARE(maxJointPositionError({}, {}, {}), 0.0);
        const glm::mat4 a[] = {glm::mat4(1.0f)};
        const glm::mat4 b[] = {glm::translate(glm::mat4(1.0f), glm::vec3(3.0f, 0.0f, 0.0f))};
        QCOMPARE(maxJointPositionError(a, b, {}), 0.0);
        const int joint[] = {0};
        QCOMPARE(maxJointPositionError(a, b, joint), 3.0);
    }
};

QTEST_GUILESS_MAIN(TestPoseComparison)
#include "test_pose_comparison.moc"
