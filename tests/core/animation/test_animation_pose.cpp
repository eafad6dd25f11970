// PoseEvaluator: rest pose, sampled poses and world matrices of small hierarchies worked out by hand.
#include "core/animation/pose.h"

#include <QtTest>

#include <glm/gtc/matrix_transform.hpp>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <vector>

// Counts heap allocations while `g_countAllocations` is set, to prove the per-frame calls allocate nothing.
static std::atomic<bool> g_countAllocations{false};
static std::atomic<int> g_allocations{0};

void* operator new(std::size_t size)
{
    if (g_countAllocations.load())
        ++g_allocations;
    if (void* p = std::malloc(size ? size : 1))
        return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept
{
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept
{
    std::free(p);
}

using namespace rigscope;

namespace {

Node makeNode(const char* name, int parent, glm::vec3 t = glm::vec3(0.0f), glm::quat r = glm::quat(1, 0, 0, 0),
              glm::vec3 s = glm::vec3(1.0f))
{
    Node n;
    n.name = name;
    n.parent = parent;
    n.rest.translation = t;
    n.rest.rotation = r;
    n.rest.scale = s;
    return n;
}

glm::quat rotZ(float degrees)
{
    return glm::angleAxis(glm::radians(degrees), glm::vec3(0, 0, 1));
}

void linkChildren(Character& c)
{
    for (Node& n : c.nodes)
        n.children.clear();
    for (int i = 0; i < static_cast<int>(c.nodes.size()); ++i)
        if (c.nodes[i].parent >= 0)
            c.nodes[c.nodes[i].parent].children.push_back(i);
}

// File order is deliberately not parent-first: node 0 is a grandchild, node 1 the root, node 2 its child.
//   root "Hip"   (1): T(1,0,0)
//   child "Spn"  (2): T(0,2,0) R(90 about z)
//   grand "Tip"  (0): T(1,0,0) S(2)
//   other root  (3): T(0,0,5), no children
Character makeChain()
{
    Character c;
    c.nodes.push_back(makeNode("Tip", 2, {1, 0, 0}, glm::quat(1, 0, 0, 0), glm::vec3(2.0f)));
    c.nodes.push_back(makeNode("Hip", -1, {1, 0, 0}));
    c.nodes.push_back(makeNode("Spn", 1, {0, 2, 0}, rotZ(90)));
    c.nodes.push_back(makeNode("Other", -1, {0, 0, 5}));
    linkChildren(c);
    c.sceneRoots = {1, 3};
    return c;
}

bool near(const glm::mat4& a, const glm::mat4& b, float tolerance = 1e-5f)
{
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row)
            if (std::abs(a[col][row] - b[col][row]) > tolerance)
                return false;
    return true;
}

// Columns given as in the math: x axis, y axis, z axis, translation.
glm::mat4 columns(glm::vec3 x, glm::vec3 y, glm::vec3 z, glm::vec3 t)
{
    return glm::mat4(glm::vec4(x, 0), glm::vec4(y, 0), glm::vec4(z, 0), glm::vec4(t, 1));
}

Channel channel(int node, AnimationPath path, std::vector<float> times, std::vector<float> values)
{
    Channel c;
    c.targetNode = node;
    c.path = path;
    c.interpolation = Interpolation::Linear;
    c.components = path == AnimationPath::Rotation ? 4 : 3;
    c.times = std::move(times);
    c.values = std::move(values);
    return c;
}

} // namespace

class TestAnimationPose : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void topologicalOrderIsParentFirst();
    void restWorldMatricesOfChain();
    void sampledPoseKeepsRestForUntargetedNodes();
    void sampledWorldMatrices();
    void ignoredChannels();
    void cursorPoseMatchesPlainPose();
    void matrixNodeUsesFileMatrix();
    void animatedMatrixNodeUsesTrs();
    void emptyCharacter();
    void perFrameCallsDoNotAllocate();
    void wrongSpanSizesAreIgnoredInRelease();
};

void TestAnimationPose::topologicalOrderIsParentFirst()
{
    const Character c = makeChain();
    const PoseEvaluator evaluator(c);
    QCOMPARE(evaluator.nodeCount(), std::size_t(4));
    const std::vector<int>& order = evaluator.topologicalOrder();
    QCOMPARE(order.size(), std::size_t(4));
    std::vector<int> position(4, -1);
    for (int i = 0; i < 4; ++i) {
        QVERIFY(position[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])] == -1); // each once
        position[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])] = i;
    }
    for (int i = 0; i < 4; ++i)
        if (c.nodes[static_cast<std::size_t>(i)].parent >= 0)
            QVERIFY(position[static_cast<std::size_t>(c.nodes[static_cast<std::size_t>(i)].parent)] <
                    position[static_cast<std::size_t>(i)]);
}

void TestAnimationPose::restWorldMatricesOfChain()
{
    const Character c = makeChain();
    const PoseEvaluator evaluator(c);
    std::vector<Transform> local(4);
    std::vector<glm::mat4> world(4);
    evaluator.restPose(local);
    evaluator.computeWorldMatrices(local, world);

    QVERIFY(near(world[1], columns({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 0})));
    // Hip * T(0,2,0) * Rz90: axes x -> +y, y -> -x; origin at (1,2,0).
    QVERIFY(near(world[2], columns({0, 1, 0}, {-1, 0, 0}, {0, 0, 1}, {1, 2, 0})));
    // Spn * T(1,0,0) * S(2): the offset (1,0,0) is rotated to (0,1,0); axes doubled.
    QVERIFY(near(world[0], columns({0, 2, 0}, {-2, 0, 0}, {0, 0, 2}, {1, 3, 0})));
    QVERIFY(near(world[3], columns({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 5})));
}

void TestAnimationPose::sampledPoseKeepsRestForUntargetedNodes()
{
    Character c = makeChain();
    Clip clip;
    clip.name = "Move";
    clip.channels.push_back(channel(1, AnimationPath::Translation, {0, 2}, {0, 0, 0, 4, 0, 0}));
    c.clips.push_back(clip);
    const PoseEvaluator evaluator(c);
    std::vector<Transform> local(4);
    evaluator.samplePose(c.clips[0], 1.0f, local);
    QCOMPARE(local[1].translation, glm::vec3(2, 0, 0));
    QCOMPARE(local[1].rotation, c.nodes[1].rest.rotation);
    QCOMPARE(local[1].scale, c.nodes[1].rest.scale);
    for (std::size_t i : {std::size_t(0), std::size_t(2), std::size_t(3)}) {
        QCOMPARE(local[i].translation, c.nodes[i].rest.translation);
        QCOMPARE(local[i].rotation, c.nodes[i].rest.rotation);
        QCOMPARE(local[i].scale, c.nodes[i].rest.scale);
    }
    // Sampling resets what a previous frame wrote: the span's old contents do not leak through.
    local[3].translation = glm::vec3(100.0f);
    evaluator.samplePose(c.clips[0], 1.0f, local);
    QCOMPARE(local[3].translation, glm::vec3(0, 0, 5));
}

void TestAnimationPose::sampledWorldMatrices()
{
    Character c = makeChain();
    Clip clip;
    // Over 1 s: Spn turns from 90 to 0 degrees about z, Tip's scale goes from 2 to 1, Hip moves up by 1.
    const glm::quat r0 = rotZ(90);
    clip.channels.push_back(channel(2, AnimationPath::Rotation, {0, 1}, {r0.x, r0.y, r0.z, r0.w, 0, 0, 0, 1}));
    clip.channels.push_back(channel(0, AnimationPath::Scale, {0, 1}, {2, 2, 2, 1, 1, 1}));
    clip.channels.push_back(channel(1, AnimationPath::Translation, {0, 1}, {1, 0, 0, 1, 1, 0}));
    c.clips.push_back(clip);
    const PoseEvaluator evaluator(c);
    std::vector<Transform> local(4);
    std::vector<glm::mat4> world(4);
    evaluator.samplePose(c.clips[0], 1.0f, local);
    evaluator.computeWorldMatrices(local, world);
    QVERIFY(near(world[1], columns({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0})));
    QVERIFY(near(world[2], columns({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 3, 0})));
    QVERIFY(near(world[0], columns({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {2, 3, 0})));

    // Half way: Spn at 45 degrees, Tip scale 1.5, Hip at (1, 0.5, 0).
    evaluator.samplePose(c.clips[0], 0.5f, local);
    evaluator.computeWorldMatrices(local, world);
    const float h = std::sqrt(0.5f);
    QVERIFY(near(world[2], columns({h, h, 0}, {-h, h, 0}, {0, 0, 1}, {1, 2.5f, 0})));
    QVERIFY(
        near(world[0], columns({1.5f * h, 1.5f * h, 0}, {-1.5f * h, 1.5f * h, 0}, {0, 0, 1.5f}, {1 + h, 2.5f + h, 0})));
}

void TestAnimationPose::ignoredChannels()
{
    Character c = makeChain();
    Clip clip;
    Channel weights = channel(0, AnimationPath::Weights, {0, 1}, {0, 1, 1, 0});
    weights.components = 2;
    clip.channels.push_back(weights);
    clip.channels.push_back(channel(-1, AnimationPath::Translation, {0}, {9, 9, 9}));
    clip.channels.push_back(channel(99, AnimationPath::Translation, {0}, {9, 9, 9}));
    clip.channels.push_back(channel(1, AnimationPath::Translation, {}, {}));
    Channel wrongComponents = channel(2, AnimationPath::Rotation, {0}, {9, 9, 9});
    wrongComponents.components = 3;
    clip.channels.push_back(wrongComponents);
    c.clips.push_back(clip);
    const PoseEvaluator evaluator(c);
    std::vector<Transform> sampled(4);
    std::vector<Transform> rest(4);
    evaluator.samplePose(c.clips[0], 0.5f, sampled);
    evaluator.restPose(rest);
    for (std::size_t i = 0; i < 4; ++i) {
        QCOMPARE(sampled[i].translation, rest[i].translation);
        QCOMPARE(sampled[i].rotation, rest[i].rotation);
        QCOMPARE(sampled[i].scale, rest[i].scale);
    }
}

void TestAnimationPose::cursorPoseMatchesPlainPose()
{
    Character c = makeChain();
    Clip clip;
    std::vector<float> times;
    std::vector<float> values;
    for (int k = 0; k < 31; ++k) {
        times.push_back(static_cast<float>(k) / 30.0f);
        values.insert(values.end(), {std::sin(k * 0.3f), std::cos(k * 0.2f), 0.1f * static_cast<float>(k)});
    }
    clip.channels.push_back(channel(2, AnimationPath::Translation, times, values));
    clip.channels.push_back(channel(0, AnimationPath::Scale, {0, 1}, {1, 1, 1, 2, 3, 4}));
    c.clips.push_back(clip);
    const PoseEvaluator evaluator(c);
    std::vector<Transform> plain(4);
    std::vector<Transform> cursored(4);
    std::vector<std::uint32_t> cursors(2, 0);
    for (int frame = -3; frame < 70; ++frame) {
        const float t = static_cast<float>(frame) / 60.0f;
        evaluator.samplePose(c.clips[0], t, plain);
        evaluator.samplePose(c.clips[0], t, cursored, cursors);
        for (std::size_t i = 0; i < 4; ++i) {
            QCOMPARE(cursored[i].translation, plain[i].translation);
            QCOMPARE(cursored[i].scale, plain[i].scale);
        }
    }
}

void TestAnimationPose::matrixNodeUsesFileMatrix()
{
    Character c = makeChain();
    // A sheared matrix cannot be a TRS: the world matrix must be built from the matrix itself.
    Node& tip = c.nodes[0];
    tip.hasMatrix = true;
    tip.restMatrix = columns({1, 0, 0}, {0.5f, 1, 0}, {0, 0, 1}, {0, 1, 0});
    tip.rest = Transform{}; // what a decomposition might give; must not be used
    const PoseEvaluator evaluator(c);
    QVERIFY(evaluator.usesFileMatrix(0));
    QVERIFY(!evaluator.usesFileMatrix(1));
    std::vector<Transform> local(4);
    std::vector<glm::mat4> world(4);
    evaluator.restPose(local);
    evaluator.computeWorldMatrices(local, world);
    // Spn (x -> +y, y -> -x, origin (1,2,0)) * M.
    QVERIFY(near(world[0], columns({0, 1, 0}, {-1, 0.5f, 0}, {0, 0, 1}, {0, 2, 0})));
}

void TestAnimationPose::animatedMatrixNodeUsesTrs()
{
    Character c = makeChain();
    c.nodes[3].hasMatrix = true;
    c.nodes[3].restMatrix = columns({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 5});
    Clip clip;
    clip.channels.push_back(channel(3, AnimationPath::Translation, {0}, {7, 0, 0}));
    c.clips.push_back(clip);
    const PoseEvaluator evaluator(c);
    QVERIFY(!evaluator.usesFileMatrix(3));
    std::vector<Transform> local(4);
    std::vector<glm::mat4> world(4);
    evaluator.samplePose(c.clips[0], 0.0f, local);
    evaluator.computeWorldMatrices(local, world);
    QVERIFY(near(world[3], columns({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {7, 0, 0})));
}

void TestAnimationPose::emptyCharacter()
{
    const Character c;
    const PoseEvaluator evaluator(c);
    QCOMPARE(evaluator.nodeCount(), std::size_t(0));
    QVERIFY(evaluator.topologicalOrder().empty());
    std::vector<Transform> local;
    std::vector<glm::mat4> world;
    evaluator.restPose(local);
    evaluator.samplePose(Clip{}, 1.0f, local);
    evaluator.computeWorldMatrices(local, world);
}

void TestAnimationPose::perFrameCallsDoNotAllocate()
{
    Character c = makeChain();
    Clip clip;
    const glm::quat r0 = rotZ(90);
    clip.channels.push_back(
        channel(2, AnimationPath::Rotation, {0, 1, 2}, {r0.x, r0.y, r0.z, r0.w, 0, 0, 0, 1, 0, 0, 0, 1}));
    clip.channels.push_back(channel(0, AnimationPath::Scale, {0, 1}, {2, 2, 2, 1, 1, 1}));
    Channel cubic = channel(1, AnimationPath::Translation, {0, 1}, std::vector<float>(18, 0.5f));
    cubic.interpolation = Interpolation::CubicSpline;
    clip.channels.push_back(cubic);
    c.clips.push_back(clip);
    const PoseEvaluator evaluator(c);
    std::vector<Transform> local(4);
    std::vector<glm::mat4> world(4);
    std::vector<std::uint32_t> cursors(3, 0);

    g_allocations = 0;
    g_countAllocations = true;
    for (int frame = 0; frame < 90; ++frame) {
        const float t = static_cast<float>(frame) / 30.0f;
        evaluator.samplePose(c.clips[0], t, local);
        evaluator.samplePose(c.clips[0], t, local, cursors);
        evaluator.computeWorldMatrices(local, world);
    }
    g_countAllocations = false;
    QCOMPARE(g_allocations.load(), 0);
}

void TestAnimationPose::wrongSpanSizesAreIgnoredInRelease()
{
#ifdef NDEBUG
    // Caller mistakes (asserted in debug builds); release builds must not write out of bounds.
    const Character c = makeChain();
    const PoseEvaluator evaluator(c);
    std::vector<Transform> local(4);
    evaluator.restPose(local);
    std::vector<glm::mat4> shortWorld(2, glm::mat4(0.0f));
    evaluator.computeWorldMatrices(local, shortWorld);
    QCOMPARE(shortWorld[0], glm::mat4(0.0f));
    std::vector<Transform> shortLocal(2);
    evaluator.restPose(shortLocal); // writes only what fits
    QCOMPARE(shortLocal[1].translation, glm::vec3(1, 0, 0));
    evaluator.samplePose(Clip{}, 0.0f, shortLocal);
    std::vector<std::uint32_t> noCursors;
    Clip oneChannel;
    oneChannel.channels.push_back(channel(1, AnimationPath::Translation, {0}, {3, 3, 3}));
    evaluator.samplePose(oneChannel, 0.0f, local, noCursors); // too few cursors: the channel is skipped
    QCOMPARE(local[1].translation, glm::vec3(1, 0, 0));
#else
    QSKIP("caller mistakes are assertions in debug builds");
#endif
}

QTEST_GUILESS_MAIN(TestAnimationPose)
#include "test_animation_pose.moc"
