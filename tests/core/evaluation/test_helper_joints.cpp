// classifyHelperJoints on a synthetic rig: the far unweighted IK target (and the pole under it) are
// helpers; the weighted chain, its near unweighted end bone and the mesh node are not; a rig without any
// weight has no helpers; an unweighted joint above weighted ones is structure, not a helper.

#include "core/evaluation/helper_joints.h"
#include "tests/core/evaluation/chain_rig.h"

#include <QTest>

using namespace rigscope;
using test::ChainRig;

class TestHelperJoints : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void classifiesTheChainRig_data();
    void classifiesTheChainRig();
    void noWeightsNoHelpers();
    void unweightedStructureAboveTheChainIsNoHelper();
    void nearIkTargetIsNoHelper();
    void freeStandingRootIsAHelper();
    void leafUnderAnUnweightedControlRootIsAHelper();
    void unweightedChainUnderAWeightedBoneIsNoHelper();
};

void TestHelperJoints::classifiesTheChainRig_data()
{
    QTest::addColumn<int>("node");
    QTest::addColumn<bool>("helper");
    QTest::newRow("root (weighted)") << ChainRig::kRoot << false;
    QTest::newRow("chain1") << ChainRig::kChain1 << false;
    QTest::newRow("chain3") << ChainRig::kChain3 << false;
    QTest::newRow("end bone (unweighted, near)") << ChainRig::kEnd << false;
    QTest::newRow("IK target (unweighted, far)") << ChainRig::kIkTarget << true;
    QTest::newRow("pole under the IK target") << ChainRig::kPole << true;
    QTest::newRow("mesh node (no joint)") << ChainRig::kMeshNode << false;
}

void TestHelperJoints::classifiesTheChainRig()
{
    QFETCH(int, node);
    QFETCH(bool, helper);
    const ChainRig rig = test::makeChainRig();
    const CharacterEvaluation evaluation(rig.character);
    const std::vector<std::uint8_t> helpers = classifyHelperJoints(evaluation);
    QCOMPARE(helpers.size(), rig.character.nodes.size());
    QCOMPARE(bool(helpers[std::size_t(node)]), helper);
}

void TestHelperJoints::noWeightsNoHelpers()
{
    const ChainRig rig = test::makeChainRig(false);
    const CharacterEvaluation evaluation(rig.character);
    const std::vector<std::uint8_t> helpers = classifyHelperJoints(evaluation);
    QCOMPARE(std::count(helpers.begin(), helpers.end(), std::uint8_t(1)), 0);
}

void TestHelperJoints::unweightedStructureAboveTheChainIsNoHelper()
{
    // Move the chain 3 units up under an unweighted root: the root is far from nothing and carries weight
    // below it; chain1, far from that root now, still carries weight.
    ChainRig rig = test::makeChainRig();
    Character& c = rig.character;
    Node top;
    top.name = "Hips_structure";
    top.rest.translation = glm::vec3(0, -3, 0);
    top.children = {ChainRig::kRoot};
    c.nodes.push_back(top);
    const int topNode = int(c.nodes.size()) - 1;
    c.nodes[ChainRig::kRoot].parent = topNode;
    c.nodes[ChainRig::kRoot].rest.translation = glm::vec3(0, 3, 0);
    c.sceneRoots = {topNode, ChainRig::kMeshNode};
    c.skins[0].joints.push_back(topNode);
    c.skins[0].inverseBindMatrices.push_back(glm::translate(glm::mat4(1.0f), glm::vec3(0, 3, 0)));
    const CharacterEvaluation evaluation(c);
    const std::vector<std::uint8_t> helpers = classifyHelperJoints(evaluation);
    QCOMPARE(int(helpers[std::size_t(topNode)]), 0);
    QCOMPARE(int(helpers[ChainRig::kRoot]), 0);
    QCOMPARE(int(helpers[ChainRig::kIkTarget]), 1);
}

void TestHelperJoints::nearIkTargetIsNoHelper()
{
    // At 0.5 from the root it is within 2.5 bones (0.625): unweighted but not far, so not a helper.
    ChainRig rig = test::makeChainRig();
    rig.character.nodes[ChainRig::kIkTarget].rest.translation = glm::vec3(0, 0, 0.5f);
    const CharacterEvaluation evaluation(rig.character);
    const std::vector<std::uint8_t> helpers = classifyHelperJoints(evaluation);
    QCOMPARE(int(helpers[ChainRig::kIkTarget]), 0);
    QCOMPARE(int(helpers[ChainRig::kPole]), 0); // near its (unweighted, non-structural) parent
}

void TestHelperJoints::freeStandingRootIsAHelper()
{
    ChainRig rig = test::makeChainRig();
    Character& c = rig.character;
    c.nodes[ChainRig::kRoot].children.erase(std::find(c.nodes[ChainRig::kRoot].children.begin(),
                                                      c.nodes[ChainRig::kRoot].children.end(), ChainRig::kIkTarget));
    c.nodes[ChainRig::kIkTarget].parent = -1;
    c.sceneRoots.push_back(ChainRig::kIkTarget);
    const CharacterEvaluation evaluation(c);
    const std::vector<std::uint8_t> helpers = classifyHelperJoints(evaluation);
    QCOMPARE(int(helpers[ChainRig::kIkTarget]), 1);
    QCOMPARE(int(helpers[ChainRig::kPole]), 1);
    QCOMPARE(int(helpers[ChainRig::kRoot]), 0);
}

void TestHelperJoints::leafUnderAnUnweightedControlRootIsAHelper()
{
    // The bundled sample's layout: an unweighted Root_Ctrl at the feet with the weighted hips 0.98 above it
    // and a foot IK target 0.13 from it. Near, but a control: a helper.
    ChainRig rig = test::makeChainRig();
    Character& c = rig.character;
    Node control;
    control.name = "Root_Ctrl";
    control.children = {ChainRig::kRoot};
    c.nodes.push_back(control);
    const int controlNode = int(c.nodes.size()) - 1;
    Node footIk;
    footIk.name = "Ft_IK_Lf";
    footIk.parent = controlNode;
    footIk.rest.translation = glm::vec3(0.1f, 0.08f, -0.02f);
    c.nodes.push_back(footIk);
    const int footIkNode = int(c.nodes.size()) - 1;
    c.nodes[std::size_t(controlNode)].children.push_back(footIkNode);
    c.nodes[ChainRig::kRoot].parent = controlNode;
    c.nodes[ChainRig::kRoot].rest.translation = glm::vec3(0, 0.98f, 0);
    c.sceneRoots = {controlNode, ChainRig::kMeshNode};
    for (const int node : {controlNode, footIkNode}) {
        c.skins[0].joints.push_back(node);
        c.skins[0].inverseBindMatrices.push_back(glm::mat4(1.0f));
    }
    const CharacterEvaluation evaluation(c);
    const std::vector<std::uint8_t> helpers = classifyHelperJoints(evaluation);
    QCOMPARE(int(helpers[std::size_t(footIkNode)]), 1);
    QCOMPARE(int(helpers[std::size_t(controlNode)]), 0); // it carries the weighted chain
    QCOMPARE(int(helpers[ChainRig::kRoot]), 0);
    QCOMPARE(int(helpers[ChainRig::kEnd]), 0);
}

void TestHelperJoints::unweightedChainUnderAWeightedBoneIsNoHelper()
{
    // A tail of three unweighted bones, 0.2 apart, under the weighted chain's tip: bones of the skeleton the
    // mesh does not use (yet), not controls. None of them is a helper.
    ChainRig rig = test::makeChainRig();
    Character& c = rig.character;
    int parent = ChainRig::kChain3;
    std::vector<int> tail;
    for (int i = 0; i < 3; ++i) {
        Node bone;
        bone.name = "tail_" + std::to_string(i);
        bone.parent = parent;
        bone.rest.translation = glm::vec3(0, 0.2f, 0);
        c.nodes.push_back(bone);
        const int node = int(c.nodes.size()) - 1;
        c.nodes[std::size_t(parent)].children.push_back(node);
        c.skins[0].joints.push_back(node);
        c.skins[0].inverseBindMatrices.push_back(glm::mat4(1.0f));
        tail.push_back(node);
        parent = node;
    }
    const CharacterEvaluation evaluation(c);
    const std::vector<std::uint8_t> helpers = classifyHelperJoints(evaluation);
    for (const int node : tail)
        QCOMPARE(int(helpers[std::size_t(node)]), 0);
    QCOMPARE(int(helpers[ChainRig::kIkTarget]), 1);
}

QTEST_APPLESS_MAIN(TestHelperJoints)
#include "test_helper_joints.moc"
