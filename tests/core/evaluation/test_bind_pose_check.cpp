// The bind-pose check: agreement, float noise, and the explanation of each cause of disagreement.

#include "core/evaluation/bind_pose_check.h"
#include "tests/core/evaluation/evaluation_rigs.h"

#include <QTest>

#include <algorithm>

using namespace rigscope;

namespace {

BindPoseCheck check(const Character& character)
{
    const CharacterEvaluation evaluation(character);
    FrameEvaluator evaluator(evaluation);
    PosedFrame rest = evaluator.makeFrame();
    evaluator.evaluate(nullptr, 0.0f, rest);
    return checkBindPose(evaluation, rest);
}

int meshNode(const Character& character)
{
    return character.skinnedMeshNodes().front();
}

// The random rig's mesh node hangs under its root, which is moved: undo both, so the mesh node's world
// transform is the identity and the bind box is the stored shape, as an exporter that gets it right writes.
void neutraliseMeshNode(Character& character)
{
    const int mesh = meshNode(character);
    Transform neutral;
    const int parent = character.nodes[std::size_t(mesh)].parent;
    if (parent >= 0)
        neutral.translation = -character.nodes[std::size_t(parent)].rest.translation;
    character.nodes[std::size_t(mesh)].rest = neutral;
}

} // namespace

class TestBindPoseCheck : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void agreesWhenTheMeshNodeIsNeutral()
    {
        Character character = test::evaluationCharacter(1);
        neutraliseMeshNode(character);
        const BindPoseCheck result = check(character);
        QVERIFY2(result.agrees, result.explanation.c_str());
        QVERIFY(result.explanation.empty());
        QCOMPARE(result.outsideFraction, 0.0f);
        QVERIFY(std::abs(result.sizeRatio - 1.0f) < 1e-4f);
    }

    void explainsAScaledMeshNode()
    {
        // The random rig's mesh node is scaled by 2: the engine's bind box is twice the skinned mesh.
        const Character character = test::evaluationCharacter(1);
        const BindPoseCheck result = check(character);
        QVERIFY(!result.agrees);
        QVERIFY2(result.explanation.find("scale of 2") != std::string::npos, result.explanation.c_str());
        QVERIFY2(result.explanation.find("too large") != std::string::npos, result.explanation.c_str());
        QVERIFY(result.sizeRatio > 1.5f);
    }

    void explainsAScaledArmature()
    {
        // Mixamo's case: the mesh under an armature scaled 0.01 that the joints do not inherit.
        Character character = test::evaluationCharacter(1);
        const int mesh = meshNode(character);
        character.nodes[std::size_t(mesh)].rest = Transform{};
        const int root = character.nodes[std::size_t(mesh)].parent;
        Node armature;
        armature.name = "Armature";
        armature.parent = root;
        armature.rest.scale = glm::vec3(0.01f);
        armature.children = {mesh};
        character.nodes.push_back(armature);
        const int armatureIndex = int(character.nodes.size()) - 1;
        character.nodes[std::size_t(mesh)].parent = armatureIndex;
        std::vector<int>& siblings = character.nodes[std::size_t(root)].children;
        std::replace(siblings.begin(), siblings.end(), mesh, armatureIndex);
        const BindPoseCheck result = check(character);
        QVERIFY(!result.agrees);
        QVERIFY2(result.explanation.find("'Armature'") != std::string::npos, result.explanation.c_str());
        QVERIFY2(result.explanation.find("100 times too small") != std::string::npos, result.explanation.c_str());
        QVERIFY(result.outsideFraction > 0.9f);
    }

    void explainsAMovedMeshNode()
    {
        Character character = test::evaluationCharacter(1);
        neutraliseMeshNode(character);
        character.nodes[std::size_t(meshNode(character))].rest.translation += glm::vec3(0.0f, 0.0f, 40.0f);
        const BindPoseCheck result = check(character);
        QVERIFY(!result.agrees);
        QVERIFY2(result.explanation.find("is moved by") != std::string::npos, result.explanation.c_str());
    }

    void explainsStaleInverseBindMatrices()
    {
        Character character = test::evaluationCharacter(1);
        neutraliseMeshNode(character);
        character.skins[0].inverseBindMatrices[0][3] += glm::vec4(0.0f, 50.0f, 0.0f, 0.0f);
        const BindPoseCheck result = check(character);
        QVERIFY(!result.agrees);
        QVERIFY2(result.explanation.find("inverse bind") != std::string::npos, result.explanation.c_str());
    }

    void floatNoiseIsNotAFinding()
    {
        Character character = test::evaluationCharacter(1);
        neutraliseMeshNode(character);
        // A rest pose a hair off the bind shape: a joint moved by far less than a millionth of the mesh.
        character.nodes[std::size_t(character.skins[0].joints[0])].rest.translation += glm::vec3(1e-9f, 0.0f, 0.0f);
        const BindPoseCheck result = check(character);
        QVERIFY2(result.agrees, result.explanation.c_str());
        QCOMPARE(result.outsideFraction, 0.0f);
        QVERIFY(result.worstDistance <= result.tolerance);
    }
};

QTEST_GUILESS_MAIN(TestBindPoseCheck)
#include "test_bind_pose_check.moc"
