// collectBeyond, the shell pass of the clip bounds: the points beyond a threshold, in input order, with
// the vector kernel's groups of eight and the scalar tail agreeing, and overflow reported as capacity + 1;
// the block maxima farthestAbove keeps, and collectBeyond skipping blocks by them without changing a bit.

#include "core/bounds/point_scan.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace rigscope;

namespace {

std::vector<float> randomPoints(std::size_t count, std::uint32_t seed)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> coordinate(-1.0f, 1.0f);
    std::vector<float> xyz(3 * count);
    for (float& v : xyz)
        v = coordinate(random);
    return xyz;
}

// Indices of the points whose squared distance from c exceeds t, by a plain loop over the indices.
std::vector<std::size_t> beyond(const std::vector<float>& xyz, const float* c, float t)
{
    std::vector<std::size_t> indices;
    for (std::size_t i = 0; 3 * i < xyz.size(); ++i) {
        const double dx = xyz[3 * i] - c[0], dy = xyz[3 * i + 1] - c[1], dz = xyz[3 * i + 2] - c[2];
        if (dx * dx + dy * dy + dz * dz > double(t))
            indices.push_back(i);
    }
    return indices;
}

} // namespace

class TestPointScan : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void collectBeyondKeepsOrder_data()
    {
        QTest::addColumn<int>("count");
        QTest::addColumn<float>("threshold");
        QTest::newRow("no points") << 0 << 0.5f;
        QTest::newRow("tail only (7)") << 7 << 0.3f;
        QTest::newRow("one group (8)") << 8 << 0.3f;
        QTest::newRow("groups and a tail (1003)") << 1003 << 1.2f;
        QTest::newRow("nothing beyond") << 500 << 10.0f;
        QTest::newRow("everything beyond") << 64 << -1.0f;
    }
    void collectBeyondKeepsOrder()
    {
        QFETCH(int, count);
        QFETCH(float, threshold);
        const std::vector<float> xyz = randomPoints(std::size_t(count), 7);
        const float c[3] = {0.1f, -0.2f, 0.05f};
        const std::vector<std::size_t> expected = beyond(xyz, c, threshold);
        std::vector<float> out(xyz.size() + 3);
        const std::size_t got = detail::collectBeyond(xyz, c, threshold, out.data(), std::size_t(count));
        QCOMPARE(got, expected.size());
        for (std::size_t k = 0; k < expected.size(); ++k)
            for (int axis = 0; axis < 3; ++axis)
                QCOMPARE(out[3 * k + std::size_t(axis)], xyz[3 * expected[k] + std::size_t(axis)]);
    }

    void overflowIsCapacityPlusOne()
    {
        const std::vector<float> xyz = randomPoints(1003, 11);
        const float c[3] = {0.0f, 0.0f, 0.0f};
        const std::size_t beyondCount = beyond(xyz, c, 0.8f).size();
        QVERIFY(beyondCount > 10);
        std::vector<float> out(3 * beyondCount);
        // Exactly enough room is not an overflow; one point less is.
        QCOMPARE(detail::collectBeyond(xyz, c, 0.8f, out.data(), beyondCount), beyondCount);
        QCOMPARE(detail::collectBeyond(xyz, c, 0.8f, out.data(), beyondCount - 1), beyondCount);
        QCOMPARE(detail::collectBeyond(xyz, c, 0.8f, out.data(), 0), std::size_t(1));
    }

    // The maxima are every block's largest float squared distance (a plain loop agrees), and collecting with
    // them gives the same points in the same order, overflow included, for thresholds that skip no block,
    // some or all; maxima of the wrong length are ignored.
    void blockMaximaSkipNothingThatMatters()
    {
        // A cloud with a dense core and a few far points, so that most blocks lie well inside.
        std::vector<float> xyz = randomPoints(5003, 13);
        for (std::size_t i = 0; i < xyz.size(); ++i)
            xyz[i] *= (i / 3) % 97 == 0 ? 3.0f : 0.5f;
        const detail::ScanCenter center = detail::makeScanCenter(0.01, -0.02, 0.03);
        const std::size_t n = xyz.size() / 3, blocks = detail::scanBlocks(n);
        std::vector<float> maxima(blocks, -1.0f);
        std::uint32_t index = 0;
        detail::farthestAbove(xyz, center, 0.0f, index, maxima.data());
        for (std::size_t b = 0; b < blocks; ++b) {
            float expected = 0.0f;
            for (std::size_t i = b * detail::kScanBlock; i < std::min(n, (b + 1) * detail::kScanBlock); ++i) {
                const float dx = xyz[3 * i] - center.cf[0], dy = xyz[3 * i + 1] - center.cf[1],
                            dz = xyz[3 * i + 2] - center.cf[2];
                expected = std::max(expected, dx * dx + dy * dy + dz * dz);
            }
            QVERIFY(std::abs(maxima[b] - expected) <= 1e-6f * expected);
        }
        int skipping = 0;
        for (float threshold : {-1.0f, 0.1f, 0.5f, 0.74f, 2.0f, 30.0f}) {
            std::vector<float> plain(xyz.size()), skipped(xyz.size());
            const std::size_t a = detail::collectBeyond(xyz, center.cf, threshold, plain.data(), n);
            const std::size_t b = detail::collectBeyond(xyz, center.cf, threshold, skipped.data(), n, maxima);
            QCOMPARE(b, a);
            QVERIFY(std::equal(plain.begin(), plain.begin() + std::ptrdiff_t(3 * a), skipped.begin()));
            if (a > 1) {
                QCOMPARE(detail::collectBeyond(xyz, center.cf, threshold, skipped.data(), a - 1, maxima), a);
                QCOMPARE(detail::collectBeyond(xyz, center.cf, threshold, skipped.data(), a, maxima), a);
            }
            skipping += int(std::count_if(maxima.begin(), maxima.end(),
                                          [&](float m) { return detail::blockBelow(m, threshold); })) > 0;
            const std::span<const float> shortMaxima(maxima.data(), blocks - 1);
            QCOMPARE(detail::collectBeyond(xyz, center.cf, threshold, skipped.data(), n, shortMaxima), a);
        }
        QVERIFY(skipping >= 3); // the case is one where blocks really are skipped
    }
};

QTEST_GUILESS_MAIN(TestPointScan)
#include "test_point_scan.moc"
