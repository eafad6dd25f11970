// OrbitCamera: framing puts the box in view (in both projections), orbit clamps the pitch, zoom and pan move
// as documented, the preset view angles look along the documented axes, and the orthographic projection
// keeps the target's apparent size and maps depth without perspective.

#include "ui/viewport/orbit_camera.h"

#include <QTest>

#include <glm/gtc/matrix_transform.hpp>

using namespace rigscope;
using namespace rigscope::ui;

Q_DECLARE_METATYPE(glm::vec3)
Q_DECLARE_METATYPE(OrbitCamera::Projection)
Q_DECLARE_METATYPE(OrbitCamera::ViewAngle)

namespace {
glm::vec3 toNdc(const glm::mat4& viewProjection, const glm::vec3& point)
{
    const glm::vec4 clip = viewProjection * glm::vec4(point, 1.0f);
    return glm::vec3(clip) / clip.w;
}
} // namespace

class TestCamera : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void frameShowsTheWholeBox_data();
    void frameShowsTheWholeBox();
    void frameEmptyBox();
    void orbitClampsPitch();
    void zoomAndPan();
    void viewAnglesLookAlongTheirAxes_data();
    void viewAnglesLookAlongTheirAxes();
    void orthographicKeepsTheTargetSize();
    void orthographicHasNoPerspective();
};

void TestCamera::frameShowsTheWholeBox_data()
{
    QTest::addColumn<glm::vec3>("min");
    QTest::addColumn<glm::vec3>("max");
    QTest::addColumn<OrbitCamera::Projection>("projection");
    for (const auto projection : {OrbitCamera::Projection::Perspective, OrbitCamera::Projection::Orthographic}) {
        const char* name = projection == OrbitCamera::Projection::Perspective ? "perspective" : "orthographic";
        QTest::addRow("human %s", name) << glm::vec3(-0.5f, 0.0f, -0.2f) << glm::vec3(0.5f, 1.8f, 0.2f) << projection;
        QTest::addRow("centimetres %s", name) << glm::vec3(-50, 0, -20) << glm::vec3(50, 180, 20) << projection;
        QTest::addRow("tiny %s", name) << glm::vec3(1e-3f) << glm::vec3(2e-3f) << projection;
        QTest::addRow("flat %s", name) << glm::vec3(-1, 0, -1) << glm::vec3(1, 0, 1) << projection;
    }
}

void TestCamera::frameShowsTheWholeBox()
{
    QFETCH(glm::vec3, min);
    QFETCH(glm::vec3, max);
    QFETCH(OrbitCamera::Projection, projection);
    OrbitCamera camera;
    camera.setProjection(projection);
    camera.orbit(37.0f, -12.0f);
    camera.frame(Aabb{min, max});
    const glm::mat4 viewProjection = camera.projectionMatrix(4.0f / 3.0f) * camera.viewMatrix();
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 corner(i & 1 ? max.x : min.x, i & 2 ? max.y : min.y, i & 4 ? max.z : min.z);
        const glm::vec4 clip = viewProjection * glm::vec4(corner, 1.0f);
        QVERIFY(clip.w > 0.0f);
        const glm::vec3 ndc = glm::vec3(clip) / clip.w;
        QVERIFY2(std::abs(ndc.x) <= 1.0f && std::abs(ndc.y) <= 1.0f && ndc.z >= -1.0f && ndc.z <= 1.0f,
                 qPrintable(QStringLiteral("corner %1 at %2 %3 %4").arg(i).arg(ndc.x).arg(ndc.y).arg(ndc.z)));
    }
    QCOMPARE(camera.target(), (min + max) * 0.5f);
}

void TestCamera::frameEmptyBox()
{
    OrbitCamera camera;
    camera.frame(Aabb{});
    QCOMPARE(camera.target(), glm::vec3(0.0f));
    QVERIFY(camera.distance() > 1.0f && std::isfinite(camera.distance()));
}

void TestCamera::orbitClampsPitch()
{
    OrbitCamera camera;
    camera.orbit(0.0f, 1e6f);
    QVERIFY(camera.pitch() < glm::radians(90.0f));
    const glm::mat4 view = camera.viewMatrix();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            QVERIFY(std::isfinite(view[c][r]));
    camera.orbit(0.0f, -2e6f);
    QVERIFY(camera.pitch() > -glm::radians(90.0f));
    const float yaw = camera.yaw();
    camera.orbit(100.0f, 0.0f);
    QVERIFY(camera.yaw() < yaw);
}

void TestCamera::zoomAndPan()
{
    OrbitCamera camera;
    camera.frame(Aabb{glm::vec3(-1), glm::vec3(1)});
    const float distance = camera.distance();
    camera.zoom(1.0f);
    QVERIFY(camera.distance() < distance);
    camera.zoom(-1.0f);
    QVERIFY(std::abs(camera.distance() - distance) < 1e-4f * distance);
    camera.zoom(-1e4f);
    QVERIFY(std::isfinite(camera.distance()));
    camera.zoom(1e4f);
    QVERIFY(camera.distance() > 0.0f);
    // Panning keeps the distance and moves the target in the view plane.
    OrbitCamera panned;
    const glm::vec3 eyeToTarget = panned.target() - panned.eye();
    panned.pan(10.0f, 0.0f, 500.0f);
    const glm::vec3 moved = panned.target() - OrbitCamera().target();
    QVERIFY(glm::length(moved) > 0.0f);
    QVERIFY(std::abs(glm::dot(moved, glm::normalize(eyeToTarget))) < 1e-4f);
    QVERIFY(panned.nearPlane() > 0.0f && panned.farPlane() > panned.nearPlane());
}

void TestCamera::viewAnglesLookAlongTheirAxes_data()
{
    QTest::addColumn<OrbitCamera::ViewAngle>("angle");
    QTest::addColumn<glm::vec3>("eyeDirection"); // from the target to the eye
    QTest::addColumn<glm::vec3>("screenUp");     // the world direction drawn upwards
    QTest::addColumn<glm::vec3>("screenRight");
    QTest::newRow("front") << OrbitCamera::ViewAngle::Front << glm::vec3(0, 0, 1) << glm::vec3(0, 1, 0)
                           << glm::vec3(1, 0, 0);
    QTest::newRow("side") << OrbitCamera::ViewAngle::Side << glm::vec3(1, 0, 0) << glm::vec3(0, 1, 0)
                          << glm::vec3(0, 0, -1);
    QTest::newRow("top") << OrbitCamera::ViewAngle::Top << glm::vec3(0, 1, 0) << glm::vec3(0, 0, -1)
                         << glm::vec3(1, 0, 0);
}

void TestCamera::viewAnglesLookAlongTheirAxes()
{
    QFETCH(OrbitCamera::ViewAngle, angle);
    QFETCH(glm::vec3, eyeDirection);
    QFETCH(glm::vec3, screenUp);
    QFETCH(glm::vec3, screenRight);
    OrbitCamera camera;
    camera.frame(Aabb{glm::vec3(-0.5f, 0.0f, -0.2f), glm::vec3(0.5f, 1.8f, 0.2f)});
    camera.orbit(55.0f, 20.0f); // somewhere else first: the preset must not depend on where the camera was
    const float distance = camera.distance();
    const glm::vec3 target = camera.target();
    camera.setViewAngle(angle);
    QCOMPARE(camera.distance(), distance);
    QCOMPARE(camera.target(), target);
    const glm::vec3 toEye = glm::normalize(camera.eye() - camera.target());
    QVERIFY2(glm::length(toEye - eyeDirection) < 1e-5f,
             qPrintable(QStringLiteral("%1 %2 %3").arg(toEye.x).arg(toEye.y).arg(toEye.z)));
    const glm::mat4 view = camera.viewMatrix();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            QVERIFY(std::isfinite(view[c][r]));
    const glm::mat4 viewProjection = camera.projectionMatrix(1.0f) * view;
    const glm::vec3 centre = toNdc(viewProjection, target);
    const glm::vec3 up = toNdc(viewProjection, target + screenUp * 0.1f) - centre;
    const glm::vec3 right = toNdc(viewProjection, target + screenRight * 0.1f) - centre;
    QVERIFY(up.y > 0.0f && std::abs(up.x) < 1e-4f);
    QVERIFY(right.x > 0.0f && std::abs(right.y) < 1e-4f);
    // Orbiting away from the pole works again (the Top view sits exactly on it).
    camera.orbit(0.0f, -30.0f);
    QVERIFY(std::abs(camera.pitch()) < glm::half_pi<float>());
    camera.setViewAngle(OrbitCamera::ViewAngle::ThreeQuarter);
    QCOMPARE(camera.yaw(), OrbitCamera().yaw());
    QCOMPARE(camera.pitch(), OrbitCamera().pitch());
}

void TestCamera::orthographicKeepsTheTargetSize()
{
    // A segment at the target, across the view, covers the same part of the screen in both projections.
    OrbitCamera camera;
    camera.setViewAngle(OrbitCamera::ViewAngle::Front);
    camera.frame(Aabb{glm::vec3(-1), glm::vec3(1)});
    const auto screenWidth = [&camera] {
        const glm::mat4 viewProjection = camera.projectionMatrix(1.5f) * camera.viewMatrix();
        return toNdc(viewProjection, camera.target() + glm::vec3(0.5f, 0, 0)).x -
               toNdc(viewProjection, camera.target() - glm::vec3(0.5f, 0, 0)).x;
    };
    const float perspective = screenWidth();
    QVERIFY(!camera.isOrthographic());
    camera.setProjection(OrbitCamera::Projection::Orthographic);
    QVERIFY(camera.isOrthographic());
    const float orthographic = screenWidth();
    QVERIFY2(std::abs(orthographic - perspective) < 1e-4f,
             qPrintable(QStringLiteral("%1 vs %2").arg(orthographic).arg(perspective)));
    // Zooming in makes it larger in the orthographic view too.
    camera.zoom(2.0f);
    QVERIFY(screenWidth() > orthographic * 1.3f); // two notches: 1 / 0.85^2 = 1.38
}

void TestCamera::orthographicHasNoPerspective()
{
    OrbitCamera camera;
    camera.setViewAngle(OrbitCamera::ViewAngle::Front);
    camera.frame(Aabb{glm::vec3(-1), glm::vec3(1)});
    const auto sizeAtDepth = [&camera](float z) {
        const glm::mat4 viewProjection = camera.projectionMatrix(1.0f) * camera.viewMatrix();
        return toNdc(viewProjection, glm::vec3(0.5f, 0, z)).x - toNdc(viewProjection, glm::vec3(-0.5f, 0, z)).x;
    };
    QVERIFY(sizeAtDepth(0.9f) > sizeAtDepth(-0.9f) * 1.05f); // nearer is larger in perspective
    camera.setProjection(OrbitCamera::Projection::Orthographic);
    QVERIFY(std::abs(sizeAtDepth(0.9f) - sizeAtDepth(-0.9f)) < 1e-5f);
    // Geometry between the eye and the target, and even behind the eye, is not clipped.
    camera.zoom(20.0f);
    const glm::mat4 viewProjection = camera.projectionMatrix(1.0f) * camera.viewMatrix();
    for (const float z : {-1.0f, 0.0f, 1.0f}) {
        const glm::vec3 ndc = toNdc(viewProjection, glm::vec3(0, 0, z));
        QVERIFY2(ndc.z > -1.0f && ndc.z < 1.0f, qPrintable(QString::number(ndc.z)));
    }
}

QTEST_MAIN(TestCamera)
#include "test_camera.moc"
