// jointFramingBox: the joint, its child joints and the vertices it moves (above the weight threshold) are
// inside; vertices of other joints are not; a leaf without weights is grown to half its bone; a node that
// is no joint gives an empty box.

#include "core/evaluation/viewing.h"
#include "tests/core/evaluation/chain_rig.h"

#include <QTest>

using namespace rigscope;
using test::ChainRig;

namespace {

bool contains(const Aabb& box, const glm::vec3& p, float slack = 1e-5f)
{
    return glm::all(glm::greaterThanEqual(p, box.min - slack)) && glm::all(glm::lessThanEqual(p, box.max + slack));
}

struct Posed {
    ChainRig rig = test::makeChainRig();
    CharacterEvaluation evaluation{rig.character};
    FrameEvaluator evaluator{evaluation};
    PosedFrame frame = evaluator.makeFrame();
    Posed() { evaluator.evaluate(nullptr, 0.0f, frame); }
    glm::vec3 joint(int node) const { return glm::vec3(frame.world[std::size_t(node)][3]); }
    glm::vec3 vertex(std::size_t v) const
    {
        const std::span<const float> p = frame.skinnedPositions(0);
        return {p[3 * v], p[3 * v + 1], p[3 * v + 2]};
    }
};

} // namespace

class TestJointFraming : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void holdsTheJointItsChildrenAndItsVertices();
    void weightThresholdDecidesTheLightVertex();
    void leafWithoutWeightsIsGrownToHalfItsBone();
    void notAJointIsEmpty_data();
    void notAJointIsEmpty();
};

void TestJointFraming::holdsTheJointItsChildrenAndItsVertices()
{
    const Posed posed;
    const Aabb box = jointFramingBox(posed.evaluation, posed.frame, ChainRig::kChain1);
    QVERIFY(!box.isEmpty());
    QVERIFY(contains(box, posed.joint(ChainRig::kChain1)));
    QVERIFY(contains(box, posed.joint(ChainRig::kChain2)));
    QVERIFY(contains(box, posed.vertex(2)) && contains(box, posed.vertex(3))); // chain1's own two vertices
    QVERIFY(!contains(box, posed.vertex(6)));                                  // chain3's
    QVERIFY(!contains(box, posed.joint(ChainRig::kIkTarget)));
    // Much smaller than the whole character's box.
    const Aabb all = framingBox(posed.evaluation, posed.frame);
    QVERIFY(glm::length(box.size()) < 0.5f * glm::length(all.size()));
}

void TestJointFraming::weightThresholdDecidesTheLightVertex()
{
    const Posed posed;
    const glm::vec3 light = posed.vertex(8); // follows chain1 with weight 0.05
    QVERIFY(!contains(jointFramingBox(posed.evaluation, posed.frame, ChainRig::kChain1), light));
    QVERIFY(contains(jointFramingBox(posed.evaluation, posed.frame, ChainRig::kChain1, 0.01f), light));
    QVERIFY(contains(jointFramingBox(posed.evaluation, posed.frame, ChainRig::kRoot), light));
}

void TestJointFraming::leafWithoutWeightsIsGrownToHalfItsBone()
{
    const Posed posed;
    const Aabb box = jointFramingBox(posed.evaluation, posed.frame, ChainRig::kEnd);
    QVERIFY(contains(box, posed.joint(ChainRig::kEnd)));
    QVERIFY(glm::length(box.center() - posed.joint(ChainRig::kEnd)) < 1e-5f);
    // The end bone is 0.1 long: the box's half-diagonal is 0.05.
    QVERIFY2(std::abs(0.5f * glm::length(box.size()) - 0.05f) < 1e-4f,
             qPrintable(QString::number(glm::length(box.size()))));
}

void TestJointFraming::notAJointIsEmpty_data()
{
    QTest::addColumn<int>("node");
    QTest::newRow("none") << -1;
    QTest::newRow("the mesh node") << int(ChainRig::kMeshNode);
    QTest::newRow("past the last node") << 99;
}

void TestJointFraming::notAJointIsEmpty()
{
    QFETCH(int, node);
    const Posed posed;
    QVERIFY(jointFramingBox(posed.evaluation, posed.frame, node).isEmpty());
}

QTEST_APPLESS_MAIN(TestJointFraming)
#include "test_joint_framing.moc"
