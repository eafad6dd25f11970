// OrbitCamera: framing puts the box in view, orbit clamps the pitch, zoom and pan move as documented.

#include "ui/viewport/orbit_camera.h"

#include <QtTest>

#include <glm/gtc/matrix_transform.hpp>

using namespace rigscope;
using namespace rigscope::ui;

Q_DECLARE_METATYPE(glm::vec3)

class TestCamera : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void frameShowsTheWholeBox_data();
    void frameShowsTheWholeBox();
    void frameEmptyBox();
    void orbitClampsPitch();
    void zoomAndPan();
};

void TestCamera::frameShowsTheWholeBox_data()
{
    QTest::addColumn<glm::vec3>("min");
    QTest::addColumn<glm::vec3>("max");
    QTest::newRow("human") << glm::vec3(-0.5f, 0.0f, -0.2f) << glm::vec3(0.5f, 1.8f, 0.2f);
    QTest::newRow("centimetres") << glm::vec3(-50, 0, -20) << glm::vec3(50, 180, 20);
    QTest::newRow("tiny") << glm::vec3(1e-3f) << glm::vec3(2e-3f);
    QTest::newRow("flat") << glm::vec3(-1, 0, -1) << glm::vec3(1, 0, 1);
}

void TestCamera::frameShowsTheWholeBox()
{
    QFETCH(glm::vec3, min);
    QFETCH(glm::vec3, max);
    OrbitCamera camera;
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

QTEST_MAIN(TestCamera)
#include "test_camera.moc"
