// pickJoint: hand-computed projections with an orthographic camera (pixel = world for a 200x100 view of
// x in [-100, 100], y in [-50, 50]) and a perspective one for depth and behind-the-camera cases.
#include "core/picking/joint_picking.h"

#include <glm/gtc/matrix_transform.hpp>

#include <QtTest>

#include <vector>

using namespace rigscope;

namespace {

glm::mat4 translation(float x, float y, float z)
{
    return glm::translate(glm::mat4(1.0f), glm::vec3(x, y, z));
}

// World x in [-100, 100] -> pixel 0..200, world y in [-50, 50] -> pixel 100..0; depth along -z.
const glm::mat4 kOrtho = glm::ortho(-100.0f, 100.0f, -50.0f, 50.0f, 0.1f, 100.0f);
const glm::vec2 kViewport(200.0f, 100.0f);

} // namespace

class TestJointPicking : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void picksNearestWithinRadius_data()
    {
        QTest::addColumn<float>("cursorX");
        QTest::addColumn<float>("cursorY");
        QTest::addColumn<float>("radius");
        QTest::addColumn<int>("expected");
        // Joint 0 at world (0,0) -> pixel (100,50); joint 1 at world (20,10) -> pixel (120,40).
        QTest::newRow("on joint 0") << 100.0f << 50.0f << 8.0f << 0;
        QTest::newRow("near joint 1") << 118.0f << 42.0f << 8.0f << 1;
        QTest::newRow("between, nearer joint 1") << 112.0f << 44.0f << 20.0f << 1;
        QTest::newRow("nothing within radius") << 150.0f << 50.0f << 8.0f << -1;
        QTest::newRow("exactly on the radius") << 108.0f << 50.0f << 8.0f << 0;
        QTest::newRow("y grows downwards") << 120.0f << 60.0f << 8.0f << -1; // world y -10, no joint there
    }
    void picksNearestWithinRadius()
    {
        QFETCH(float, cursorX);
        QFETCH(float, cursorY);
        QFETCH(float, radius);
        QFETCH(int, expected);
        const std::vector<glm::mat4> world{translation(0, 0, -10), translation(20, 10, -10)};
        const std::vector<int> joints{0, 1};
        QCOMPARE(pickJoint(joints, world, kOrtho, kViewport, {cursorX, cursorY}, radius), expected);
    }

    void returnsJointIndexNotNodeIndex()
    {
        // Joints are nodes 3 and 1; the joint at node 1 is under the cursor, so joint index 1 is returned.
        const std::vector<glm::mat4> world{translation(50, 0, -10), translation(0, 0, -10), translation(0, 0, -10),
                                           translation(-50, 0, -10)};
        const std::vector<int> joints{3, 1};
        QCOMPARE(pickJoint(joints, world, kOrtho, kViewport, {100, 50}, 5), 1);
    }

    void nearerWinsAtTheSamePixel()
    {
        const glm::mat4 perspective = glm::perspective(glm::radians(60.0f), 2.0f, 0.1f, 100.0f);
        const std::vector<glm::mat4> world{translation(0, 0, -20), translation(0, 0, -5)};
        const std::vector<int> joints{0, 1};
        QCOMPARE(pickJoint(joints, world, perspective, kViewport, {100, 50}, 5), 1);
    }

    void behindCameraOrClippedIsNeverPicked()
    {
        const glm::mat4 perspective = glm::perspective(glm::radians(60.0f), 2.0f, 0.1f, 100.0f);
        // Behind the eye (z > 0) a point can project onto the cursor with negative w.
        const std::vector<glm::mat4> world{translation(0, 0, 5), translation(0, 0, -500), translation(0, 0, -0.01f)};
        const std::vector<int> joints{0, 1, 2};
        QCOMPARE(pickJoint(joints, world, perspective, kViewport, {100, 50}, 50), -1);
    }

    void invalidInputPicksNothing_data()
    {
        QTest::addColumn<float>("radius");
        QTest::addColumn<float>("width");
        QTest::addColumn<int>("node");
        QTest::newRow("zero radius") << 0.0f << 200.0f << 0;
        QTest::newRow("negative radius") << -3.0f << 200.0f << 0;
        QTest::newRow("NaN radius") << std::nanf("") << 200.0f << 0;
        QTest::newRow("empty viewport") << 5.0f << 0.0f << 0;
        QTest::newRow("joint node out of range") << 5.0f << 200.0f << 7;
        QTest::newRow("negative joint node") << 5.0f << 200.0f << -1;
    }
    void invalidInputPicksNothing()
    {
        QFETCH(float, radius);
        QFETCH(float, width);
        QFETCH(int, node);
        const std::vector<glm::mat4> world{translation(0, 0, -10)};
        const std::vector<int> joints{node};
        QCOMPARE(pickJoint(joints, world, kOrtho, {width, 100.0f}, {100, 50}, radius), -1);
    }

    void emptySkeleton() { QCOMPARE(pickJoint({}, {}, kOrtho, kViewport, {100, 50}, 5), -1); }
};

QTEST_GUILESS_MAIN(TestJointPicking)
#include "test_joint_picking.moc"
