// The exact minimal sphere (containment, optimality condition, brute force on small sets, warm start)
// and the engine approximations, on degenerate and random point sets.

#include "core/bounds/bounding_sphere.h"
#include "core/bounds/point_scan.h"
#include "tests/core/bounds/sphere_checks.h"

#include <QtTest>

#include <cmath>
#include <random>

using namespace rigscope;
using Points = std::vector<float>;
Q_DECLARE_METATYPE(Points)

namespace {

void add(Points& p, double x, double y, double z)
{
    p.insert(p.end(), {float(x), float(y), float(z)});
}

// `count` points uniform in the box of half extents `half` around the origin.
Points uniformBox(std::uint32_t seed, int count, glm::dvec3 half)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Points p;
    for (int i = 0; i < count; ++i) {
        const double x = u(random), y = u(random), z = u(random);
        add(p, half.x * x, half.y * y, half.z * z);
    }
    return p;
}

Points cospherical(std::mt19937& random, int count, glm::dvec3 c, double r)
{
    std::normal_distribution<double> normal;
    Points p;
    for (int i = 0; i < count; ++i) {
        glm::dvec3 d(normal(random), normal(random), normal(random));
        d = glm::normalize(d) * r + c;
        add(p, d.x, d.y, d.z);
    }
    return p;
}

void verifyExact(const Points& points, const Sphere& sphere, const MinimalSphereContext& context)
{
    const std::string contained = test::checkContainment(points, sphere);
    QVERIFY2(contained.empty(), contained.c_str());
    const std::string support = test::checkSupport(points, sphere, context.supportIndices());
    QVERIFY2(support.empty(), support.c_str());
}

} // namespace

class TestBoundingSphere : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void degenerate_data()
    {
        QTest::addColumn<Points>("points");
        QTest::addColumn<double>("radius"); // expected exact radius, < 0: not known in closed form
        QTest::addColumn<QVector<double>>("center");
        std::mt19937 random(7);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        Points p;
        QTest::newRow("empty") << Points{} << -1.0 << QVector<double>{};
        p = {};
        add(p, 1.5, -2, 3);
        QTest::newRow("one point") << p << 0.0 << QVector<double>{1.5, -2, 3};
        p = {};
        for (int i = 0; i < 50; ++i)
            add(p, -4, 0.25, 9);
        QTest::newRow("all equal") << p << 0.0 << QVector<double>{-4, 0.25, 9};
        p = {};
        add(p, 0, 0, 0);
        add(p, 2, 0, 0);
        QTest::newRow("two points") << p << 1.0 << QVector<double>{1, 0, 0};
        p = {};
        for (int i = 0; i <= 40; ++i)
            add(p, 1 + 0.1 * i, 2 + 0.2 * i, 3 - 0.1 * i);
        // From (1, 2, 3) to (5, 10, -1): half of sqrt(16 + 64 + 16).
        QTest::newRow("collinear") << p << std::sqrt(96.0) / 2 << QVector<double>{3, 6, 1};
        p = {};
        for (int i = 0; i < 500; ++i) {
            const double a = u(random), b = u(random);
            add(p, a, b, 0.5 * a - 0.25 * b); // plane through the origin
        }
        QTest::newRow("coplanar") << p << -1.0 << QVector<double>{};
        p = {};
        for (int x = 0; x < 2; ++x)
            for (int y = 0; y < 2; ++y)
                for (int z = 0; z < 2; ++z)
                    add(p, x * 2.0, y * 4.0, z * 4.0);
        QTest::newRow("box corners (cospherical, coplanar faces)") << p << 3.0 << QVector<double>{1, 2, 2};
        p = cospherical(random, 2000, glm::dvec3(3, -1, 2), 2.0);
        QTest::newRow("cospherical") << p << -1.0 << QVector<double>{};
        Points dup = cospherical(random, 30, glm::dvec3(0.0), 1.0);
        p = {};
        for (int i = 0; i < 4; ++i)
            p.insert(p.end(), dup.begin(), dup.end());
        QTest::newRow("duplicates") << p << -1.0 << QVector<double>{};
        p = {};
        add(p, 0, 0, 0);
        add(p, 4, 0, 0);
        add(p, 2, 0.5, 0);
        QTest::newRow("obtuse triangle") << p << 2.0 << QVector<double>{2, 0, 0};
        p = {};
        add(p, 1, 0, 0);
        add(p, -0.5, std::sqrt(3.0) / 2, 0);
        add(p, -0.5, -std::sqrt(3.0) / 2, 0);
        QTest::newRow("equilateral triangle") << p << 1.0 << QVector<double>{0, 0, 0};
        p = {};
        add(p, 1, 1, 1);
        add(p, 1, -1, -1);
        add(p, -1, 1, -1);
        add(p, -1, -1, 1);
        QTest::newRow("regular tetrahedron") << p << std::sqrt(3.0) << QVector<double>{0, 0, 0};
        p = {};
        for (int i = 0; i < 1000; ++i)
            add(p, 10000.0 + 0.001 * u(random), -20000.0 + 0.001 * u(random), 5000.0 + 0.001 * u(random));
        QTest::newRow("far from the origin, tiny") << p << -1.0 << QVector<double>{};
        p = {};
        for (int x = -3; x <= 3; ++x)
            for (int y = -3; y <= 3; ++y)
                for (int z = -3; z <= 3; ++z)
                    add(p, x, y, z);
        QTest::newRow("integer grid") << p << std::sqrt(27.0) << QVector<double>{0, 0, 0};
    }
    void degenerate()
    {
        QFETCH(Points, points);
        QFETCH(double, radius);
        QFETCH(QVector<double>, center);
        MinimalSphereContext context;
        const Aabb box = computeAabb(points);
        const Sphere sphere = computeMinimalSphere(points, box, context);
        verifyExact(points, sphere, context);
        if (points.empty()) {
            QVERIFY(sphere.isEmpty());
            QVERIFY(box.isEmpty());
            QVERIFY(boxCenterSphere(points, box).isEmpty());
            QVERIFY(boxHalfDiagonalSphere(box).isEmpty());
            QVERIFY(incrementalGrowSphere(points).isEmpty());
            return;
        }
        const double scale = std::max(1.0, double(glm::length(box.size())));
        if (radius >= 0.0)
            QVERIFY2(std::abs(sphere.radius - radius) <= 1e-5 * scale,
                     qPrintable(QStringLiteral("radius %1, expected %2").arg(sphere.radius).arg(radius)));
        if (!center.isEmpty())
            QVERIFY(glm::length(glm::dvec3(sphere.center) - glm::dvec3(center[0], center[1], center[2])) <=
                    1e-5 * scale);
        if (points.size() / 3 <= 60)
            QVERIFY(std::abs(sphere.radius - test::bruteForceMinimalRadius(points)) <= 1e-5 * scale);

        // Every approximation contains every point and is at least as large as the exact sphere.
        const Sphere approximations[] = {boxCenterSphere(points, box), boxHalfDiagonalSphere(box),
                                         incrementalGrowSphere(points)};
        for (const Sphere& s : approximations) {
            const std::string contained = test::checkContainment(points, s);
            QVERIFY2(contained.empty(), contained.c_str());
            QVERIFY(s.radius >= sphere.radius - test::centerRounding(sphere) - test::centerRounding(s));
        }
        // The box-based ones are centred on the box; the half-diagonal is known in closed form.
        const glm::vec3 boxCenter = box.center();
        QVERIFY(glm::length(approximations[0].center - boxCenter) <= 1e-6f * float(scale));
        QVERIFY(std::abs(approximations[1].radius - 0.5f * glm::length(box.size())) <= 1e-6f * float(scale));
    }

    void randomSets_data()
    {
        QTest::addColumn<int>("distribution");
        QTest::newRow("cube") << 0;
        QTest::newRow("ball") << 1;
        QTest::newRow("gaussian") << 2;
        QTest::newRow("clusters") << 3;
        QTest::newRow("flat") << 4;
        QTest::newRow("on a sphere") << 5;
        QTest::newRow("integer lattice") << 6;
    }
    // Thousands of random sets per distribution: containment and the optimality condition on all of
    // them, brute force agreement on the small ones.
    void randomSets()
    {
        QFETCH(int, distribution);
        std::mt19937 random(1000 + distribution);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        std::normal_distribution<double> normal;
        std::uniform_int_distribution<int> sizes(1, 120);
        MinimalSphereContext context;
        int bruteForced = 0;
        for (int set = 0; set < 700; ++set) {
            const int n = set < 200 ? 1 + set % 9 : sizes(random);
            Points p;
            const glm::dvec3 offset(100.0 * u(random), 100.0 * u(random), 100.0 * u(random));
            const double scale = std::pow(10.0, 3.0 * u(random));
            for (int i = 0; i < n; ++i) {
                glm::dvec3 q;
                switch (distribution) {
                case 0: q = glm::dvec3(u(random), u(random), u(random)); break;
                case 1:
                    do
                        q = glm::dvec3(u(random), u(random), u(random));
                    while (glm::length(q) > 1.0);
                    break;
                case 2: q = glm::dvec3(normal(random), normal(random), normal(random)); break;
                case 3:
                    q = glm::dvec3(double(i % 3), 0.0, double(i % 2)) +
                        0.01 * glm::dvec3(u(random), u(random), u(random));
                    break;
                case 4: q = glm::dvec3(u(random), u(random), 0.0); break;
                case 5: q = glm::normalize(glm::dvec3(normal(random), normal(random), normal(random)) + 1e-9); break;
                default:
                    q = glm::dvec3(std::round(3 * u(random)), std::round(3 * u(random)), std::round(3 * u(random)));
                    break;
                }
                q = q * scale + offset;
                add(p, q.x, q.y, q.z);
            }
            context.reset();
            const Sphere sphere = computeMinimalSphere(p, computeAabb(p), context);
            const std::string contained = test::checkContainment(p, sphere);
            QVERIFY2(contained.empty(), qPrintable(QStringLiteral("set %1: %2").arg(set).arg(contained.c_str())));
            const std::string support = test::checkSupport(p, sphere, context.supportIndices());
            QVERIFY2(support.empty(), qPrintable(QStringLiteral("set %1: %2").arg(set).arg(support.c_str())));
            if (n <= 12) {
                ++bruteForced;
                const double expected = test::bruteForceMinimalRadius(p);
                QVERIFY2(std::abs(sphere.radius - expected) <= 1e-5 * (scale + glm::length(offset) * 1e-2),
                         qPrintable(QStringLiteral("set %1: %2 vs %3").arg(set).arg(sphere.radius).arg(expected)));
            }
        }
        QVERIFY(bruteForced >= 200);
    }

    // A deforming set evaluated frame after frame: the warm-started result equals the cold one and needs
    // fewer scans of the set.
    void warmStart()
    {
        const Points base = uniformBox(3, 20000, {1.0, 2.0, 0.5});
        MinimalSphereContext warm;
        int warmScans = 0, coldScans = 0;
        Points frame(base.size());
        for (int f = 0; f < 60; ++f) {
            const double t = f * 0.05;
            for (std::size_t i = 0; i < base.size(); i += 3) {
                frame[i] = float(base[i] * (1.0 + 0.3 * std::sin(t)) + 0.2 * t);
                frame[i + 1] = float(base[i + 1] * std::cos(0.5 * t) - base[i + 2] * std::sin(0.5 * t));
                frame[i + 2] = float(base[i + 1] * std::sin(0.5 * t) + base[i + 2] * std::cos(0.5 * t));
            }
            const Aabb box = computeAabb(frame);
            const Sphere a = computeMinimalSphere(frame, box, warm);
            warmScans += warm.lastScans();
            verifyExact(frame, a, warm);
            MinimalSphereContext cold;
            const Sphere b = computeMinimalSphere(frame, box, cold);
            coldScans += cold.lastScans();
            QVERIFY(std::abs(a.radius - b.radius) <= 1e-5f * b.radius);
            QVERIFY(glm::length(a.center - b.center) <= 1e-4f * b.radius);
        }
        QVERIFY2(warmScans < coldScans, qPrintable(QStringLiteral("%1 vs %2").arg(warmScans).arg(coldScans)));
    }

    // A warm start from a set of another size is ignored, not misread.
    void warmStartAcrossSizes()
    {
        Points a, b;
        add(a, 0, 0, 0);
        add(a, 1, 0, 0);
        add(a, 0, 5, 0);
        add(b, 3, 3, 3);
        add(b, -3, 3, 3);
        MinimalSphereContext context;
        const Sphere first = computeMinimalSphere(a, computeAabb(a), context);
        QVERIFY(test::checkContainment(a, first).empty());
        const Sphere second = computeMinimalSphere(b, computeAabb(b), context);
        QVERIFY(std::abs(second.radius - 3.0f) < 1e-5f);
        verifyExact(b, second, context);
        const Sphere empty = computeMinimalSphere(Points{}, Aabb{}, context);
        QVERIFY(empty.isEmpty());
        QVERIFY(context.supportIndices().empty());
    }

    // A seeded start gives the exact sphere whatever the seed: good indices (another pose's support),
    // poor ones (interior points), indices past the set (dropped) and none (a cold start); the same seed
    // gives the same bits every time, and good indices settle in one scan.
    void seededStart()
    {
        const Points p = uniformBox(5, 8000, {1.0, 1.5, 0.5});
        const std::uint32_t n = std::uint32_t(p.size() / 3);
        const Aabb box = computeAabb(p);
        MinimalSphereContext cold;
        const Sphere reference = computeMinimalSphere(p, box, cold);
        const std::vector<std::uint32_t> support(cold.supportIndices().begin(), cold.supportIndices().end());
        const std::vector<std::vector<std::uint32_t>> seeds = {
            support, {0, 1, 2}, {n, n + 7, 1}, {}, {0, 1, 2, 3, 4, 5, 6}};
        for (const std::vector<std::uint32_t>& seed : seeds) {
            MinimalSphereContext context;
            context.seed(seed, n);
            const Sphere a = computeMinimalSphere(p, box, context);
            verifyExact(p, a, context);
            QVERIFY(std::abs(a.radius - reference.radius) <= 1e-5f * reference.radius);
            context.seed(seed, n);
            const Sphere b = computeMinimalSphere(p, box, context);
            QCOMPARE(b.radius, a.radius);
            QCOMPARE(b.center, a.center);
        }
        MinimalSphereContext fromSupport;
        fromSupport.seed(support, n);
        const Sphere seeded = computeMinimalSphere(p, box, fromSupport);
        QCOMPARE(fromSupport.lastScans(), 1);
        // The final scan's block maxima are kept, measured from the returned centre: none exceeds the
        // radius (in float, with its rounding); a new seed forgets them.
        QCOMPARE(fromSupport.lastBlockMaxima().size(), detail::scanBlocks(n));
        for (float m : fromSupport.lastBlockMaxima())
            QVERIFY(m <= seeded.radius * seeded.radius * (1.0f + 1e-5f));
        fromSupport.seed(support, n);
        QVERIFY(fromSupport.lastBlockMaxima().empty());
        // A seed for a set of another size is not used on this one.
        MinimalSphereContext otherSize;
        otherSize.seed(support, n + 1);
        QVERIFY(computeMinimalSphere(p, box, otherSize).radius > 0.0f);
        verifyExact(p, computeMinimalSphere(p, box, otherSize), otherSize);
    }

    void deterministic()
    {
        const Points p = uniformBox(11, 5000, {1.0, 1.0, 1.0});
        const Sphere a = computeMinimalSphere(p);
        const Sphere b = computeMinimalSphere(p);
        QCOMPARE(a.radius, b.radius);
        QCOMPARE(a.center, b.center);
    }

    void incrementalGrowByHand()
    {
        // (0,0,0) r 0; (2,0,0): centre (1,0,0) r 1; (1,3,0) is 3 away: grow by 1 towards it: centre (1,1,0)
        // r 2; (1,-3,0) is 4 away: grow by 1: centre (1,0,0) r 3. The exact sphere is the same here, but
        // adding (3,0,0) first... order matters: (1,3),(1,-3),(0,0) gives r 3 too, while the minimal
        // sphere of a spread set is smaller than the pass's result, as the random case below shows.
        Points p;
        add(p, 0, 0, 0);
        add(p, 2, 0, 0);
        add(p, 1, 3, 0);
        add(p, 1, -3, 0);
        const Sphere grow = incrementalGrowSphere(p);
        QVERIFY(std::abs(grow.radius - 3.0f) < 1e-6f);
        QVERIFY(glm::length(grow.center - glm::vec3(1, 0, 0)) < 1e-6f);

        std::mt19937 random(5);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        Points ball;
        while (ball.size() < 3 * 2000) {
            const glm::dvec3 q(u(random), u(random), u(random));
            if (glm::length(q) <= 1.0)
                add(ball, q.x, q.y, q.z);
        }
        const Sphere loose = incrementalGrowSphere(ball);
        const Sphere exact = computeMinimalSphere(ball);
        QVERIFY(test::checkContainment(ball, loose).empty());
        QVERIFY2(loose.radius > exact.radius * 1.01f,
                 qPrintable(QStringLiteral("%1 vs %2").arg(loose.radius).arg(exact.radius)));
    }

    void enclosing_data()
    {
        QTest::addColumn<QVector<double>>("a"); // cx cy cz r (r < 0: empty)
        QTest::addColumn<QVector<double>>("b");
        QTest::addColumn<QVector<double>>("expected");
        QTest::newRow("both empty") << QVector<double>{0, 0, 0, -1} << QVector<double>{0, 0, 0, -1}
                                    << QVector<double>{0, 0, 0, -1};
        QTest::newRow("first empty") << QVector<double>{0, 0, 0, -1} << QVector<double>{1, 2, 3, 4}
                                     << QVector<double>{1, 2, 3, 4};
        QTest::newRow("second empty") << QVector<double>{1, 2, 3, 4} << QVector<double>{0, 0, 0, -1}
                                      << QVector<double>{1, 2, 3, 4};
        QTest::newRow("nested") << QVector<double>{0, 0, 0, 5} << QVector<double>{1, 0, 0, 2}
                                << QVector<double>{0, 0, 0, 5};
        QTest::newRow("nested other way")
            << QVector<double>{1, 0, 0, 2} << QVector<double>{0, 0, 0, 5} << QVector<double>{0, 0, 0, 5};
        QTest::newRow("equal") << QVector<double>{1, 1, 1, 1} << QVector<double>{1, 1, 1, 1}
                               << QVector<double>{1, 1, 1, 1};
        QTest::newRow("apart") << QVector<double>{0, 0, 0, 1} << QVector<double>{4, 0, 0, 1}
                               << QVector<double>{2, 0, 0, 3};
        QTest::newRow("overlapping") << QVector<double>{0, 0, 0, 2} << QVector<double>{0, 2, 0, 1}
                                     << QVector<double>{0, 0.5, 0, 2.5};
    }
    void enclosing()
    {
        QFETCH(QVector<double>, a);
        QFETCH(QVector<double>, b);
        QFETCH(QVector<double>, expected);
        auto make = [](const QVector<double>& v) {
            Sphere s;
            s.center = glm::vec3(float(v[0]), float(v[1]), float(v[2]));
            s.radius = float(v[3]);
            return s;
        };
        const Sphere result = enclosingSphere(make(a), make(b));
        const Sphere e = make(expected);
        QCOMPARE(result.isEmpty(), e.isEmpty());
        if (e.isEmpty())
            return;
        QVERIFY(std::abs(result.radius - e.radius) < 1e-5f);
        QVERIFY(glm::length(result.center - e.center) < 1e-5f);
    }

    void aabbOfPoints()
    {
        Points p;
        QVERIFY(computeAabb(p).isEmpty());
        add(p, 1, -2, 3);
        Aabb box = computeAabb(p);
        QCOMPARE(box.min, glm::vec3(1, -2, 3));
        QCOMPARE(box.max, glm::vec3(1, -2, 3));
        add(p, -1, 5, 3);
        box = computeAabb(p);
        QCOMPARE(box.min, glm::vec3(-1, -2, 3));
        QCOMPARE(box.max, glm::vec3(1, 5, 3));
    }
};

QTEST_GUILESS_MAIN(TestBoundingSphere)
#include "test_bounding_sphere.moc"
