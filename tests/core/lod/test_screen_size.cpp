// Projected sphere area (exact ellipse, orthographic circle, the engine's circle approximation) and the
// tick decision with hysteresis, on hand-computed cases and against numerical integration.

#include "core/lod/screen_size.h"

#include <QTest>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <numbers>

using namespace rigscope;

namespace {

Sphere sphereAt(glm::vec3 c, float r)
{
    Sphere s;
    s.center = c;
    s.radius = r;
    return s;
}

// The eye-space sphere's outline on the plane z = -1, by counting grid cells whose ray hits the sphere.
double integratedPlaneArea(glm::dvec3 c, double r, double half, int cells)
{
    const double step = 2.0 * half / cells;
    long long hits = 0;
    for (int i = 0; i < cells; ++i)
        for (int j = 0; j < cells; ++j) {
            const glm::dvec3 d(-half + (i + 0.5) * step, -half + (j + 0.5) * step, -1.0);
            const double along = glm::dot(c, d) / glm::dot(d, d);
            const glm::dvec3 closest = d * along;
            if (along > 0.0 && glm::dot(c - closest, c - closest) <= r * r)
                ++hits;
        }
    return double(hits) * step * step;
}

} // namespace

class TestScreenSize : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void onAxisCircle()
    {
        // 90 degree field of view, square: the plane z = -1 spans [-1, 1] -> 1000 pixels, 250000 px per unit area.
        const glm::mat4 projection = glm::perspective(glm::radians(90.0f), 1.0f, 0.1f, 100.0f);
        const ScreenSize size =
            projectedSphereArea(sphereAt({0, 0, -10}, 1), glm::mat4(1.0f), projection, {1000, 1000}, 0.1f);
        QVERIFY(!size.reachesBehind);
        // Tangent cone half angle asin(1/10): circle radius tan = 1/sqrt(99); area pi / 99 * 250000.
        QVERIFY(std::abs(size.areaPixels - 7933.3148) < 0.01);
        // The engine circle: radius 0.5 * 1 * 1 / 10 of the screen -> pi * 0.05^2 * 1e6.
        const double circle =
            circleApproximationArea(sphereAt({0, 0, -10}, 1), glm::mat4(1.0f), projection, {1000, 1000});
        QVERIFY(std::abs(circle - 7853.9816) < 0.01);
    }

    void lookAtCamera()
    {
        const glm::mat4 view = glm::lookAt(glm::vec3(0, 0, 10), glm::vec3(0), glm::vec3(0, 1, 0));
        const glm::mat4 projection = glm::perspective(glm::radians(90.0f), 1.0f, 0.1f, 100.0f);
        const ScreenSize size = projectedSphereArea(sphereAt({0, 0, 0}, 1), view, projection, {1000, 1000}, 0.1f);
        QVERIFY(std::abs(size.areaPixels - 7933.3148) < 0.01);
    }

    void aspectAndViewport()
    {
        // fovy 60, aspect 2: P00 = 1 / (2 tan 30), P11 = 1 / tan 30; pixels per unit area
        // = P00 * P11 * 1600 * 800 / 4 = 1.5 * 320000.
        const glm::mat4 projection = glm::perspective(glm::radians(60.0f), 2.0f, 0.1f, 100.0f);
        const ScreenSize size =
            projectedSphereArea(sphereAt({0, 0, -10}, 1), glm::mat4(1.0f), projection, {1600, 800}, 0.1f);
        QVERIFY(std::abs(size.areaPixels - std::numbers::pi / 99.0 * 480000.0) < 0.05);
    }

    void offAxisEllipse_data()
    {
        QTest::addColumn<double>("angle"); // degrees off the view axis, in the x-z plane
        QTest::addColumn<double>("distance");
        QTest::addColumn<double>("radius");
        QTest::newRow("10 degrees") << 10.0 << 10.0 << 0.5;
        QTest::newRow("24 degrees") << 24.0 << 10.0 << 0.5;
        QTest::newRow("40 degrees") << 40.0 << 10.0 << 0.5;
        QTest::newRow("near and large") << 30.0 << 3.0 << 1.5;
    }
    void offAxisEllipse()
    {
        QFETCH(double, angle);
        QFETCH(double, distance);
        QFETCH(double, radius);
        const double a = glm::radians(angle);
        const glm::vec3 c(float(distance * std::sin(a)), 0.0f, float(-distance * std::cos(a)));
        const glm::mat4 projection = glm::perspective(glm::radians(90.0f), 1.0f, 0.1f, 100.0f);
        const ScreenSize size =
            projectedSphereArea(sphereAt(c, float(radius)), glm::mat4(1.0f), projection, {1000, 1000}, 0.1f);
        QVERIFY(!size.reachesBehind);
        const double integrated = integratedPlaneArea(glm::dvec3(c), radius, 2.5, 1500) * 250000.0;
        QVERIFY2(std::abs(size.areaPixels - integrated) < 0.01 * integrated,
                 qPrintable(QStringLiteral("%1 vs %2").arg(size.areaPixels).arg(integrated)));
        // Far from the camera the circle is low by cos^3 of the angle.
        if (radius / distance < 0.1) {
            const double circle =
                circleApproximationArea(sphereAt(c, float(radius)), glm::mat4(1.0f), projection, {1000, 1000});
            const double ratio = circle / size.areaPixels;
            QVERIFY2(std::abs(ratio - std::pow(std::cos(a), 3.0)) < 0.01, qPrintable(QString::number(ratio)));
        }
    }

    void fortyDegreesByHand()
    {
        // c = (10 sin 40, 0, -10 cos 40), r = 0.5: pi r^2 sqrt(100 - 0.25) / (z^2 - 0.25)^1.5 * 250000.
        const double a = glm::radians(40.0);
        const double z = 10.0 * std::cos(a);
        const double expected = std::numbers::pi * 0.25 * std::sqrt(99.75) / std::pow(z * z - 0.25, 1.5) * 250000.0;
        QVERIFY(std::abs(expected - 4390.8) < 1.0);
        const glm::mat4 projection = glm::perspective(glm::radians(90.0f), 1.0f, 0.1f, 100.0f);
        const ScreenSize size = projectedSphereArea(sphereAt({float(10.0 * std::sin(a)), 0, float(-z)}, 0.5f),
                                                    glm::mat4(1.0f), projection, {1000, 1000}, 0.1f);
        QVERIFY(std::abs(size.areaPixels - expected) < 0.5);
    }

    void behind_data()
    {
        QTest::addColumn<float>("z");
        QTest::addColumn<float>("radius");
        QTest::addColumn<bool>("behind");
        QTest::newRow("behind the camera") << 5.0f << 1.0f << true;
        QTest::newRow("around the camera") << -0.5f << 1.0f << true;
        QTest::newRow("crossing the near plane") << -1.05f << 1.0f << true;
        QTest::newRow("touching the camera plane") << -1.0f << 1.0f << true;
        QTest::newRow("in front") << -2.0f << 1.0f << false;
    }
    void behind()
    {
        QFETCH(float, z);
        QFETCH(float, radius);
        QFETCH(bool, behind);
        const glm::mat4 projection = glm::perspective(glm::radians(90.0f), 1.0f, 0.1f, 100.0f);
        const ScreenSize size =
            projectedSphereArea(sphereAt({0, 0, z}, radius), glm::mat4(1.0f), projection, {1000, 1000}, 0.1f);
        QCOMPARE(size.reachesBehind, behind);
        // With a threshold nothing reaches, only a sphere reaching behind keeps or restarts the tick.
        AnimationLod lod;
        lod.thresholdPixels = 1e30;
        QCOMPARE(lod.update(size), behind);
        lod.ticking = false;
        QCOMPARE(lod.update(size), behind);
    }

    void orthographic()
    {
        // [-10, 10] onto 800 pixels: 40 pixels per unit, a unit circle is 1600 pi pixels anywhere on screen.
        const glm::mat4 projection = glm::ortho(-10.0f, 10.0f, -10.0f, 10.0f, 0.1f, 100.0f);
        for (const glm::vec3 c : {glm::vec3(0, 0, -5), glm::vec3(7, -3, -50)}) {
            const ScreenSize size = projectedSphereArea(sphereAt(c, 1), glm::mat4(1.0f), projection, {800, 800}, 0.1f);
            QVERIFY(!size.reachesBehind);
            QVERIFY(std::abs(size.areaPixels - 1600.0 * std::numbers::pi) < 1e-3);
        }
    }

    void scaledView()
    {
        // A view with a uniform scale of 2 doubles the eye-space radius and distance alike.
        const glm::mat4 view = glm::scale(glm::mat4(1.0f), glm::vec3(2.0f));
        const glm::mat4 projection = glm::perspective(glm::radians(90.0f), 1.0f, 0.1f, 100.0f);
        const ScreenSize size = projectedSphereArea(sphereAt({0, 0, -5}, 0.5f), view, projection, {1000, 1000}, 0.1f);
        QVERIFY(std::abs(size.areaPixels - 7933.3148) < 0.01);
    }

    void emptySphere()
    {
        const glm::mat4 projection = glm::perspective(glm::radians(90.0f), 1.0f, 0.1f, 100.0f);
        const ScreenSize size = projectedSphereArea(Sphere{}, glm::mat4(1.0f), projection, {1000, 1000}, 0.1f);
        QCOMPARE(size.areaPixels, 0.0);
        QVERIFY(!size.reachesBehind);
        QCOMPARE(circleApproximationArea(Sphere{}, glm::mat4(1.0f), projection, {1000, 1000}), 0.0);
    }

    void hysteresis_data()
    {
        QTest::addColumn<double>("threshold");
        QTest::addColumn<double>("hysteresis");
        QTest::addColumn<QVector<double>>("diameters"); // px; < 0: the sphere reaches behind
        QTest::addColumn<QVector<bool>>("ticks");
        QTest::newRow("default 32 px, 25%")
            << 32.0 << 0.25 << QVector<double>{100, 32, 31.9, 35, 39.9, 40, 33, 31, -1, 5}
            << QVector<bool>{true, true, false, false, false, true, true, false, true, false};
        QTest::newRow("no hysteresis") << 10.0 << 0.0 << QVector<double>{9, 10, 9.99, 10}
                                       << QVector<bool>{false, true, false, true};
        QTest::newRow("large hysteresis")
            << 10.0 << 1.0 << QVector<double>{5, 15, 19.9, 20, 10} << QVector<bool>{false, false, false, true, true};
    }
    void hysteresis()
    {
        QFETCH(double, threshold);
        QFETCH(double, hysteresis);
        QFETCH(QVector<double>, diameters);
        QFETCH(QVector<bool>, ticks);
        AnimationLod lod;
        lod.thresholdPixels = threshold;
        lod.hysteresis = hysteresis;
        QVERIFY(lod.ticking);
        for (qsizetype i = 0; i < diameters.size(); ++i) {
            ScreenSize size;
            size.diameterPixels = std::max(diameters[i], 0.0);
            // The decision reads the diameter, never the area (px^2): an area far above it changes nothing.
            size.areaPixels = 1e9;
            size.reachesBehind = diameters[i] < 0.0;
            QVERIFY2(lod.update(size) == ticks[i], qPrintable(QStringLiteral("frame %1").arg(i)));
            QCOMPARE(lod.ticking, ticks[i]);
        }
    }

    void defaults()
    {
        const AnimationLod lod;
        QCOMPARE(lod.thresholdPixels, 32.0);
        QVERIFY(lod.hysteresis > 0.0);
        QCOMPARE(lod.restartPixels(), 40.0);
    }

    void onAxisDiameter_data()
    {
        QTest::addColumn<double>("radius");
        QTest::addColumn<double>("distance");
        QTest::addColumn<double>("fovDegrees");
        QTest::addColumn<double>("height");
        QTest::addColumn<double>("diameter"); // px, by hand
        // 90 degrees: tan(45) = 1, the unit plane spans 500 px per unit; tan(asin(1/10)) = 1/sqrt(99).
        QTest::newRow("r 1 at 10, 90 deg, 1000 px") << 1.0 << 10.0 << 90.0 << 1000.0 << 1000.0 / std::sqrt(99.0);
        // 60 degrees: tan(30) = 1/sqrt(3); r 0.5 at 5: 0.5 / sqrt(24.75) * 400 * sqrt(3).
        QTest::newRow("r 0.5 at 5, 60 deg, 800 px")
            << 0.5 << 5.0 << 60.0 << 800.0 << 0.5 / std::sqrt(24.75) * 800.0 * std::sqrt(3.0);
        // 3-4-5: sqrt(25 - 9) = 4, so 3/4 of the half plane at 90 degrees.
        QTest::newRow("3-4-5, 90 deg, 600 px") << 3.0 << 5.0 << 90.0 << 600.0 << 2.0 * 0.75 * 300.0;
    }
    void onAxisDiameter()
    {
        QFETCH(double, radius);
        QFETCH(double, distance);
        QFETCH(double, fovDegrees);
        QFETCH(double, height);
        QFETCH(double, diameter);
        const double fov = fovDegrees * std::numbers::pi / 180.0;
        const double got = onAxisSphereDiameterPixels(radius, distance, fov, height);
        QVERIFY2(std::abs(got - diameter) < 1e-9 * diameter, qPrintable(QString::number(got, 'g', 17)));
        // The exact outline agrees: the projected area's equal-area diameter on the axis (square pixels).
        const glm::mat4 projection = glm::perspective(float(fov), 1.5f, 0.01f, 100.0f);
        const ScreenSize size = projectedSphereArea(sphereAt({0, 0, float(-distance)}, float(radius)), glm::mat4(1.0f),
                                                    projection, {float(1.5 * height), float(height)}, 0.01f);
        QVERIFY2(std::abs(size.diameterPixels - diameter) < 1e-4 * diameter,
                 qPrintable(QStringLiteral("%1 vs %2").arg(size.diameterPixels).arg(diameter)));
        QVERIFY(std::abs(size.areaPixels - std::numbers::pi * diameter * diameter / 4.0) < 1e-3 * size.areaPixels);
        // The stop distance inverts the diameter exactly.
        const double back = onAxisDistanceForDiameter(radius, diameter, fov, height);
        QVERIFY2(std::abs(back - distance) < 1e-12 * distance, qPrintable(QString::number(back, 'g', 17)));
    }

    void stopDistance()
    {
        // 32 px across a 1000 px view at 90 degrees: sqrt(d^2 - r^2) / r = 1000 / 32.
        const AnimationLod lod;
        const double fov = std::numbers::pi / 2.0;
        const double d = lod.stopDistance(0.9, fov, 1000.0);
        QVERIFY(std::abs(d - 0.9 * std::sqrt(1.0 + 31.25 * 31.25)) < 1e-12);
        QVERIFY(std::abs(onAxisSphereDiameterPixels(0.9, d, fov, 1000.0) - 32.0) < 1e-9);
        // Just inside it the sphere is ticked, just beyond it it stops.
        AnimationLod nearer, farther;
        ScreenSize size;
        size.diameterPixels = onAxisSphereDiameterPixels(0.9, d * 0.999, fov, 1000.0);
        QVERIFY(nearer.update(size));
        size.diameterPixels = onAxisSphereDiameterPixels(0.9, d * 1.001, fov, 1000.0);
        QVERIFY(!farther.update(size));
        // Inside the sphere the outline is unbounded.
        QVERIFY(std::isinf(onAxisSphereDiameterPixels(1.0, 0.5, fov, 1000.0)));
        QVERIFY(std::isinf(onAxisSphereDiameterPixels(1.0, 1.0, fov, 1000.0)));
    }
};

QTEST_GUILESS_MAIN(TestScreenSize)
#include "test_screen_size.moc"
