// FrameEvaluator checked against brute force: boxes and spheres of the skinned vertices, the selection, the
// bind pose, rigid meshes carried by joints in the character's bounds, normals by the inverse transpose,
// non-finite poses reported at once, and skins with more joints than 16 bits count.

#include "core/evaluation/frame_evaluator.h"
#include "tests/core/bounds/sphere_checks.h"
#include "tests/core/evaluation/evaluation_rigs.h"

#include <QTest>

#include <chrono>
#include <cmath>

using namespace rigscope;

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

// A one-triangle skinned mesh on one joint, for transforms chosen by the test.
Character singleJointCharacter(const Transform& jointRest, std::size_t extraJoints = 0)
{
    Character c;
    Node joint;
    joint.name = "joint";
    joint.rest = jointRest;
    c.nodes.push_back(joint);
    c.sceneRoots.push_back(0);
    Skin skin;
    skin.joints.push_back(0);
    skin.inverseBindMatrices.push_back(glm::mat4(1.0f));
    // Extra joints hang from the first one: a skin with many joints that the mesh barely uses.
    for (std::size_t j = 0; j < extraJoints; ++j) {
        Node extra;
        extra.name = "extra" + std::to_string(j);
        extra.parent = 0;
        extra.rest.translation = glm::vec3(0.0f, float(j % 7 + 1), 0.0f);
        c.nodes[0].children.push_back(int(c.nodes.size()));
        skin.joints.push_back(int(c.nodes.size()));
        c.nodes.push_back(extra);
        skin.inverseBindMatrices.push_back(glm::mat4(1.0f));
    }
    c.skins.push_back(skin);
    Primitive p;
    p.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    p.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    const std::uint16_t last = std::uint16_t(std::min<std::size_t>(extraJoints, 65535));
    p.joints = {{0, 0, 0, 0}, {last, 0, 0, 0}, {0, 0, 0, 0}};
    p.weights = {{1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}};
    p.indices = {0, 1, 2};
    Mesh mesh;
    mesh.primitives.push_back(p);
    c.meshes.push_back(mesh);
    Node meshNode;
    meshNode.name = "mesh";
    meshNode.mesh = 0;
    meshNode.skin = 0;
    c.nodes.push_back(meshNode);
    c.sceneRoots.push_back(int(c.nodes.size()) - 1);
    return c;
}

} // namespace

class TestFrameEvaluator : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void frameBoundsMatchBruteForce()
    {
        const Character character = test::evaluationCharacter(2);
        const CharacterEvaluation evaluation(character);
        FrameEvaluator evaluator(evaluation);
        PosedFrame frame = evaluator.makeFrame();
        QCOMPARE(evaluator.selection().size(), std::size_t(2));
        QCOMPARE(evaluator.selectedVertexCount(), std::size_t(1400));
        for (float t : {0.0f, 0.2f, 0.55f, 1.0f}) {
            const FrameBounds bounds = evaluator.evaluate(&character.clips[0], t, frame);
            QCOMPARE(bounds.time, t);
            QVERIFY(bounds.finite);
            const Aabb box = computeAabb(frame.selectedPositions());
            QCOMPARE(bounds.box.min, box.min);
            QCOMPARE(bounds.box.max, box.max);
            QVERIFY(test::checkContainment(frame.selectedPositions(), bounds.sphere).empty());
            const double exact = test::bruteForceMinimalRadius(frame.selectedPositions().first(3 * 60));
            QVERIFY(exact <= double(bounds.sphere.radius) + 1e-5);
            const double fraction = double(countOutside(frame.selectedPositions(), evaluator.bindPose().box)) / 1400.0;
            QVERIFY(std::abs(bounds.outsideBindPose - fraction) < 1e-6);
            Aabb united;
            for (const Aabb& b : frame.meshBoxes)
                united.extend(b);
            QCOMPARE(united.min, box.min);
            QCOMPARE(united.max, box.max);
            // Without rigid meshes the character is the skinned meshes.
            QCOMPARE(bounds.character.sphere.radius, bounds.sphere.radius);
        }
    }

    void sphereIsMinimal()
    {
        const Character character = test::evaluationCharacter(1, 11);
        const CharacterEvaluation evaluation(character);
        FrameEvaluator evaluator(evaluation);
        PosedFrame frame = evaluator.makeFrame();
        const FrameBounds cold = evaluator.evaluate(&character.clips[0], 0.3f, frame);
        const Sphere reference = computeMinimalSphere(frame.selectedPositions());
        QVERIFY(std::abs(cold.sphere.radius - reference.radius) <= 1e-6f * reference.radius);
    }

    void selectionOfOneMesh()
    {
        const Character character = test::evaluationCharacter(3);
        const CharacterEvaluation evaluation(character);
        FrameEvaluator all(evaluation);
        FrameEvaluatorOptions options;
        options.selection = {1};
        FrameEvaluator second(evaluation, options);
        QCOMPARE(second.selectedVertexCount(), std::size_t(700));
        PosedFrame allFrame = all.makeFrame(), secondFrame = second.makeFrame();
        all.evaluate(&character.clips[0], 0.4f, allFrame);
        const FrameBounds bounds = second.evaluate(&character.clips[0], 0.4f, secondFrame);
        QCOMPARE(bounds.box.min, allFrame.meshBoxes[1].min);
        QCOMPARE(bounds.box.max, allFrame.meshBoxes[1].max);
        const std::span<const float> slice = allFrame.skinnedPositions(1);
        QVERIFY(std::equal(slice.begin(), slice.end(), secondFrame.selectedPositions().begin()));
        QVERIFY(std::equal(slice.begin(), slice.end(), secondFrame.skinnedPositions(1).begin()));
        // The character still counts every mesh.
        QCOMPARE(bounds.character.box.min, allFrame.bounds.box.min);
        QCOMPARE(bounds.character.box.max, allFrame.bounds.box.max);
        QVERIFY(bounds.character.sphere.radius > bounds.sphere.radius);
    }

    void bindPoseIsStoredShapeUnderNode()
    {
        const Character character = test::evaluationCharacter(1);
        const CharacterEvaluation evaluation(character);
        FrameEvaluator evaluator(evaluation);
        // The random rig's mesh node is scaled by 2 and moved by (5, -3, 2) in the root's frame.
        const SkinnedMeshData& mesh = evaluation.skinnedMeshes()[0];
        const Aabb stored = computeAabb(mesh.positions);
        const glm::vec3 offset = character.nodes[0].rest.translation + glm::vec3(5.0f, -3.0f, 2.0f);
        QVERIFY(glm::length(evaluation.bindPose().box.min - (stored.min * 2.0f + offset)) < 1e-4f);
        QVERIFY(glm::length(evaluation.bindPose().box.max - (stored.max * 2.0f + offset)) < 1e-4f);
        QVERIFY(std::abs(evaluation.bindPose().sphere.radius - 2.0f * computeMinimalSphere(mesh.positions).radius) <
                1e-4f);
        PosedFrame frame = evaluator.makeFrame();
        const FrameBounds rest = evaluator.evaluate(nullptr, 3.0f, frame);
        QCOMPARE(rest.time, 0.0f);
        QVERIFY(glm::length(rest.box.min - stored.min) < 1e-4f);
        QVERIFY(rest.outsideBindPose > 0.5f);
    }

    void rigidMeshesCarriedByJointsCount()
    {
        Character character = test::evaluationCharacter(1);
        const int joint = character.skins[0].joints[5];
        const int carried = test::addRigidBox(character, joint, glm::vec3(0.0f, 40.0f, 0.0f), 0.5f);
        test::addRigidBox(character, -1, glm::vec3(500.0f, 0.0f, 0.0f), 1.0f); // a prop no joint carries
        const CharacterEvaluation evaluation(character);
        QCOMPARE(evaluation.rigidMeshes().size(), std::size_t(2));
        QCOMPARE(evaluation.rigidMeshes()[0].carryingJoint, joint);
        QVERIFY(!evaluation.rigidMeshes()[1].isAttached());
        QCOMPARE(evaluation.attachedRigidVertexCount(), std::size_t(8));
        FrameEvaluator evaluator(evaluation);
        PosedFrame frame = evaluator.makeFrame();
        for (float t : {0.0f, 0.5f}) {
            const FrameBounds bounds = evaluator.evaluate(&character.clips[0], t, frame);
            // Brute force: the skinned vertices plus the carried box's corners placed by its node.
            std::vector<float> expected(frame.selectedPositions().begin(), frame.selectedPositions().end());
            for (const glm::vec3& corner :
                 character.meshes[std::size_t(character.nodes[std::size_t(carried)].mesh)].primitives[0].positions) {
                const glm::vec3 p = glm::vec3(frame.world[std::size_t(carried)] * glm::vec4(corner, 1.0f));
                expected.insert(expected.end(), {p.x, p.y, p.z});
            }
            const Aabb box = computeAabb(expected);
            QVERIFY(glm::length(bounds.character.box.min - box.min) < 1e-5f);
            QVERIFY(glm::length(bounds.character.box.max - box.max) < 1e-5f);
            const glm::vec3 skinnedSize = bounds.box.size(), characterSize = bounds.character.box.size();
            QVERIFY(characterSize.x * characterSize.y * characterSize.z >
                    skinnedSize.x * skinnedSize.y * skinnedSize.z); // the box sits 40 units from its joint
            QVERIFY(test::checkContainment(expected, bounds.character.sphere).empty());
            const Sphere exact = computeMinimalSphere(expected);
            QVERIFY(std::abs(bounds.character.sphere.radius - exact.radius) <= 1e-6f * exact.radius);
            QVERIFY(bounds.character.box.max.x < 400.0f); // the uncarried prop is not counted
        }
    }

    void normalsUseTheInverseTranspose()
    {
        // A joint scaled (4, 1, 1): the surface x + y = 1 (normal (1, 1, 0)) becomes 4x' ... whose normal is
        // (1/4, 1, 0) normalised, while the plain 3x3 would give (4, 1, 0).
        Transform rest;
        rest.scale = glm::vec3(4.0f, 1.0f, 1.0f);
        Character character = singleJointCharacter(rest);
        SharedArray<glm::vec3>& fileNormals = character.meshes[0].primitives[0].normals;
        fileNormals.assign(fileNormals.size(), glm::normalize(glm::vec3(1.0f, 1.0f, 0.0f)));
        const CharacterEvaluation evaluation(character);
        FrameEvaluatorOptions options;
        options.normals = true;
        FrameEvaluator evaluator(evaluation, options);
        PosedFrame frame = evaluator.makeFrame();
        evaluator.evaluate(nullptr, 0.0f, frame);
        const std::span<const float> normals = frame.skinnedNormals(0);
        QCOMPARE(normals.size(), std::size_t(9));
        const glm::vec3 expected = glm::normalize(glm::vec3(0.25f, 1.0f, 0.0f));
        const glm::vec3 got(normals[0], normals[1], normals[2]);
        QVERIFY2(glm::length(got - expected) < 1e-5f,
                 qPrintable(QStringLiteral("%1 %2 %3").arg(got.x).arg(got.y).arg(got.z)));
        // A mirror (negative scale) keeps the normal pointing out of the mirrored surface.
        rest.scale = glm::vec3(-1.0f, 1.0f, 1.0f);
        Character mirrored = singleJointCharacter(rest);
        const CharacterEvaluation mirroredEvaluation(mirrored);
        FrameEvaluator mirror(mirroredEvaluation, options);
        PosedFrame mirroredFrame = mirror.makeFrame();
        mirror.evaluate(nullptr, 0.0f, mirroredFrame);
        QCOMPARE(mirroredFrame.skinnedNormals(0)[2], 1.0f); // (0, 0, 1) is unchanged by an x mirror
    }

    void nonFinitePoseIsReportedAtOnce_data()
    {
        QTest::addColumn<float>("translation");
        QTest::addColumn<float>("scale");
        QTest::addColumn<float>("vertex");
        QTest::newRow("joint translation 1e37 overflows") << 3e38f << 1.0f << 1e38f;
        QTest::newRow("joint scale 1e37") << 0.0f << 1e37f << 1e3f;
        QTest::newRow("vertex 1e37 times scale 100") << 0.0f << 100.0f << 1e37f;
        QTest::newRow("infinite scale") << 0.0f << std::numeric_limits<float>::infinity() << 1.0f;
    }
    void nonFinitePoseIsReportedAtOnce()
    {
        QFETCH(float, translation);
        QFETCH(float, scale);
        QFETCH(float, vertex);
        Transform rest;
        rest.translation = glm::vec3(translation, translation, 0.0f);
        rest.scale = glm::vec3(scale);
        Character character = singleJointCharacter(rest);
        character.meshes[0].primitives[0].positions.set(1, glm::vec3(vertex, -vertex, vertex));
        const CharacterEvaluation evaluation(character);
        FrameEvaluator evaluator(evaluation);
        PosedFrame frame = evaluator.makeFrame();
        const auto start = std::chrono::steady_clock::now();
        const FrameBounds bounds = evaluator.evaluate(nullptr, 0.0f, frame);
        QVERIFY(!bounds.finite);
        QVERIFY(!bounds.sphere.isFinite());
        QVERIFY(!bounds.character.sphere.isFinite());
        // Not a timing test: a generous bound that only a spinning loop exceeds.
        QVERIFY(std::chrono::steady_clock::now() - start < std::chrono::seconds(20));
    }

    void hugeFiniteValuesStayFinite()
    {
        Transform rest;
        rest.scale = glm::vec3(1e18f);
        Character character = singleJointCharacter(rest);
        const CharacterEvaluation evaluation(character);
        FrameEvaluator evaluator(evaluation);
        PosedFrame frame = evaluator.makeFrame();
        const FrameBounds bounds = evaluator.evaluate(nullptr, 0.0f, frame);
        QVERIFY(bounds.finite);
        QVERIFY(bounds.sphere.isFinite());
        QVERIFY(test::checkContainment(frame.selectedPositions(), bounds.sphere).empty());
    }

    void skinWithMoreJointsThanSixteenBits()
    {
        // 70,000 joints: a 16-bit joint count wraps to 4,464 and the joint matrices overflow their buffer.
        Transform rest;
        const Character character = singleJointCharacter(rest, 70000);
        const CharacterEvaluation evaluation(character);
        QCOMPARE(evaluation.maxJointCount(), std::size_t(70001));
        FrameEvaluator evaluator(evaluation);
        PosedFrame frame = evaluator.makeFrame();
        const FrameBounds bounds = evaluator.evaluate(nullptr, 0.0f, frame);
        QVERIFY(bounds.finite);
        // Vertex 1 (1, 0, 0) follows joint 65,535: the extra joint 65,534, which sits 65534 % 7 + 1 = 1 above
        // the first (its inverse bind is the identity, so the vertex moves by that much).
        const std::span<const float> p = frame.selectedPositions();
        QCOMPARE(p[3], 1.0f);
        QCOMPARE(p[4], float(65534 % 7 + 1));
        QCOMPARE(p[7], 1.0f); // vertex 2 (0, 1, 0) on joint 0 stays
    }

    void evaluateDoesNotDependOnOrder()
    {
        const Character character = test::evaluationCharacter(2, 3);
        const CharacterEvaluation evaluation(character);
        FrameEvaluator forwards(evaluation), jumping(evaluation);
        PosedFrame a = forwards.makeFrame(), b = jumping.makeFrame();
        for (float t : {0.1f, 0.2f, 0.3f})
            forwards.evaluate(&character.clips[0], t, a);
        jumping.evaluate(&character.clips[0], 0.9f, b);
        jumping.resetWarmStart();
        const FrameBounds fb = jumping.evaluate(&character.clips[0], 0.3f, b);
        QVERIFY(a.positions == b.positions);
        QCOMPARE(a.bounds.box.min, fb.box.min);
        QVERIFY(std::abs(a.bounds.sphere.radius - fb.sphere.radius) <= 1e-6f * fb.sphere.radius);
        QCOMPARE(b.serial, std::uint64_t(2));
    }
};

QTEST_GUILESS_MAIN(TestFrameEvaluator)
#include "test_frame_evaluator.moc"
