// SharedArray (core/rig/shared_array.h): copies share storage until one is changed, and every mutating
// member unshares first, so a change through one copy never shows through another.
#include "core/rig/shared_array.h"

#include <glm/glm.hpp>

#include <QTest>

#include <functional>

using namespace rigscope;

using Mutation = std::function<void(SharedArray<glm::vec3>&)>;
Q_DECLARE_METATYPE(Mutation)

class TestSharedArray : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void copiesShareUntilChanged()
    {
        const SharedArray<glm::vec3> a(std::vector<glm::vec3>{{1, 2, 3}, {4, 5, 6}});
        const SharedArray<glm::vec3> b = a;
        QVERIFY(b.sharesStorageWith(a));
        QCOMPARE(b.data(), a.data());
        QCOMPARE(b.size(), std::size_t(2));
        QCOMPARE(b[1], glm::vec3(4, 5, 6));
        const SharedArray<glm::vec3> c(std::vector<glm::vec3>{{1, 2, 3}, {4, 5, 6}});
        QVERIFY(!c.sharesStorageWith(a));
        QVERIFY(c == a); // equal values in other storage
        QVERIFY(!SharedArray<glm::vec3>().sharesStorageWith(SharedArray<glm::vec3>()));
    }

    void everyMutationUnshares_data()
    {
        QTest::addColumn<Mutation>("mutation");
        QTest::addColumn<std::size_t>("size"); // of the changed copy
        QTest::addColumn<glm::vec3>("first");  // its element 0 (when size > 0)
        QTest::newRow("set") << Mutation([](auto& a) { a.set(0, glm::vec3(9)); }) << std::size_t(2) << glm::vec3(9);
        QTest::newRow("mutableData") << Mutation([](auto& a) { a.mutableData()[0].y = 9; }) << std::size_t(2)
                                     << glm::vec3(1, 9, 3);
        QTest::newRow("resize") << Mutation([](auto& a) { a.resize(3); }) << std::size_t(3) << glm::vec3(1, 2, 3);
        QTest::newRow("reserve") << Mutation([](auto& a) { a.reserve(100); }) << std::size_t(2) << glm::vec3(1, 2, 3);
        QTest::newRow("assign") << Mutation([](auto& a) { a.assign(1, glm::vec3(5)); }) << std::size_t(1)
                                << glm::vec3(5);
        QTest::newRow("push_back") << Mutation([](auto& a) { a.push_back(glm::vec3(0)); }) << std::size_t(3)
                                   << glm::vec3(1, 2, 3);
        QTest::newRow("emplace_back") << Mutation([](auto& a) { a.emplace_back(0.0f); }) << std::size_t(3)
                                      << glm::vec3(1, 2, 3);
        QTest::newRow("pop_back") << Mutation([](auto& a) { a.pop_back(); }) << std::size_t(1) << glm::vec3(1, 2, 3);
        QTest::newRow("insert list") << Mutation([](auto& a) { a.insert(a.begin(), {glm::vec3(7)}); }) << std::size_t(3)
                                     << glm::vec3(7);
        QTest::newRow("insert own range") << Mutation([](auto& a) { a.insert(a.begin(), a.end() - 1, a.end()); })
                                          << std::size_t(3) << glm::vec3(4, 5, 6);
        QTest::newRow("clear") << Mutation([](auto& a) { a.clear(); }) << std::size_t(0) << glm::vec3(0);
        QTest::newRow("assign vector") << Mutation([](auto& a) { a = std::vector<glm::vec3>{glm::vec3(8)}; })
                                       << std::size_t(1) << glm::vec3(8);
    }
    void everyMutationUnshares()
    {
        QFETCH(Mutation, mutation);
        QFETCH(std::size_t, size);
        QFETCH(glm::vec3, first);
        const std::vector<glm::vec3> original{{1, 2, 3}, {4, 5, 6}};
        const SharedArray<glm::vec3> kept(original);
        SharedArray<glm::vec3> changed = kept;
        mutation(changed);
        QVERIFY(!changed.sharesStorageWith(kept));
        QVERIFY(kept == original);
        QCOMPARE(changed.size(), size);
        if (size > 0)
            QCOMPARE(changed[0], first);
    }

    // An unshared array changes in place: no copy per change.
    void anUnsharedArrayChangesInPlace()
    {
        SharedArray<int> a(std::vector<int>{1, 2, 3});
        const int* before = a.data();
        a.set(1, 5);
        a.mutableData()[2] = 6;
        QCOMPARE(a.data(), before);
        QVERIFY(a == std::vector<int>({1, 5, 6}));
    }
};

QTEST_GUILESS_MAIN(TestSharedArray)
#include "test_shared_array.moc"
