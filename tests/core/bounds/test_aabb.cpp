// Boxes: the fraction of points outside one, and finiteness.

#include "core/bounds/aabb.h"

#include <QTest>

#include <limits>

using namespace rigscope;
using Floats = std::vector<float>;
Q_DECLARE_METATYPE(Floats)

class TestAabb : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void fractionOutside_data()
    {
        QTest::addColumn<Floats>("points");
        QTest::addColumn<float>("expected");
        QTest::newRow("no points") << Floats{} << 0.0f;
        QTest::newRow("inside") << Floats{0, 0, 0} << 0.0f;
        QTest::newRow("on the faces") << Floats{1, 1, 1, -1, -1, -1, 1, 0, -1} << 0.0f;
        QTest::newRow("one of four outside") << Floats{0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 0} << 0.25f;
        QTest::newRow("each axis") << Floats{2, 0, 0, 0, -2, 0, 0, 0, 1.0001f} << 1.0f;
    }
    void fractionOutside()
    {
        QFETCH(Floats, points);
        QFETCH(float, expected);
        Aabb box;
        box.min = glm::vec3(-1.0f);
        box.max = glm::vec3(1.0f);
        QCOMPARE(rigscope::fractionOutside(points, box), expected);
        // An empty box has every point outside.
        if (!points.empty())
            QCOMPARE(rigscope::fractionOutside(points, Aabb{}), 1.0f);
    }

    void finiteness()
    {
        Aabb box;
        QVERIFY(!isFinite(box)); // empty
        box.extend(glm::vec3(1.0f, 2.0f, 3.0f));
        QVERIFY(isFinite(box));
        Aabb infinite = box;
        infinite.max.y = std::numeric_limits<float>::infinity();
        QVERIFY(!isFinite(infinite));
        Aabb nan = box;
        nan.min.z = std::numeric_limits<float>::quiet_NaN();
        QVERIFY(!isFinite(nan));
    }
};

QTEST_GUILESS_MAIN(TestAabb)
#include "test_aabb.moc"
