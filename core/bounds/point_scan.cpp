#include "core/bounds/point_scan.h"

#include <algorithm>
#include <cmath>
#include <limits>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define RIGSCOPE_SCAN_X86 1
#endif

namespace rigscope::detail {

namespace {

constexpr std::size_t kBlock = kScanBlock; // points per block (a multiple of 8)
static_assert(kBlock % 8 == 0);
// Relative slack for float rounding of a squared distance: three products, two sums and the subtraction
// cost a few 2^-24; 1e-5 is far above that and still skips all but a thin shell of points.
constexpr double kSlack = 1e-5;

float blockMaxScalar(const float* p, std::size_t count, const float* c)
{
    float best = 0.0f;
    for (std::size_t i = 0; i < count; ++i) {
        const float dx = p[3 * i] - c[0], dy = p[3 * i + 1] - c[1], dz = p[3 * i + 2] - c[2];
        best = std::max(best, dx * dx + dy * dy + dz * dz);
    }
    return best;
}

#if RIGSCOPE_SCAN_X86

// Eight points (24 floats) deinterleaved into x, y and z registers with five shuffles: points 0-3 go to
// the low 128-bit lanes, 4-7 to the high ones (the order of points does not matter to the callers).
__attribute__((target("avx2,fma"))) inline void deinterleave8(const float* p, __m256& x, __m256& y, __m256& z)
{
    const __m256 m03 = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(p)), _mm_loadu_ps(p + 12), 1);
    const __m256 m14 = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(p + 4)), _mm_loadu_ps(p + 16), 1);
    const __m256 m25 = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(p + 8)), _mm_loadu_ps(p + 20), 1);
    const __m256 xy = _mm256_shuffle_ps(m14, m25, _MM_SHUFFLE(2, 1, 3, 2));
    const __m256 yz = _mm256_shuffle_ps(m03, m14, _MM_SHUFFLE(1, 0, 2, 1));
    x = _mm256_shuffle_ps(m03, xy, _MM_SHUFFLE(2, 0, 3, 0));
    y = _mm256_shuffle_ps(yz, xy, _MM_SHUFFLE(3, 1, 2, 0));
    z = _mm256_shuffle_ps(yz, m25, _MM_SHUFFLE(3, 0, 3, 1));
}

__attribute__((target("avx2,fma"))) inline __m256 distance2x8(const float* p, __m256 cx, __m256 cy, __m256 cz)
{
    __m256 x, y, z;
    deinterleave8(p, x, y, z);
    x = _mm256_sub_ps(x, cx);
    y = _mm256_sub_ps(y, cy);
    z = _mm256_sub_ps(z, cz);
    return _mm256_fmadd_ps(z, z, _mm256_fmadd_ps(y, y, _mm256_mul_ps(x, x)));
}

__attribute__((target("avx2,fma"))) std::size_t countOutsideAvx2(const float* p, std::size_t groups, const float* lo,
                                                                 const float* hi)
{
    const __m256 lx = _mm256_set1_ps(lo[0]), ly = _mm256_set1_ps(lo[1]), lz = _mm256_set1_ps(lo[2]);
    const __m256 hx = _mm256_set1_ps(hi[0]), hy = _mm256_set1_ps(hi[1]), hz = _mm256_set1_ps(hi[2]);
    std::size_t outside = 0;
    for (std::size_t g = 0; g < groups; ++g) {
        __m256 x, y, z;
        deinterleave8(p + 24 * g, x, y, z);
        const __m256 out =
            _mm256_or_ps(_mm256_or_ps(_mm256_or_ps(_mm256_cmp_ps(x, lx, _CMP_LT_OQ), _mm256_cmp_ps(x, hx, _CMP_GT_OQ)),
                                      _mm256_or_ps(_mm256_cmp_ps(y, ly, _CMP_LT_OQ), _mm256_cmp_ps(y, hy, _CMP_GT_OQ))),
                         _mm256_or_ps(_mm256_cmp_ps(z, lz, _CMP_LT_OQ), _mm256_cmp_ps(z, hz, _CMP_GT_OQ)));
        outside += std::size_t(__builtin_popcount(unsigned(_mm256_movemask_ps(out))));
    }
    return outside;
}

__attribute__((target("avx2,fma"))) inline float horizontalMax(__m256 v)
{
    __m128 m = _mm_max_ps(_mm256_castps256_ps128(v), _mm256_extractf128_ps(v, 1));
    m = _mm_max_ps(m, _mm_movehl_ps(m, m));
    m = _mm_max_ss(m, _mm_shuffle_ps(m, m, 1));
    return _mm_cvtss_f32(m);
}

// Block maxima of whole blocks (count a multiple of kBlock) into out[].
__attribute__((target("avx2,fma"))) void blockMaximaAvx2(const float* p, std::size_t blocks, const float* c, float* out)
{
    const __m256 cx = _mm256_set1_ps(c[0]), cy = _mm256_set1_ps(c[1]), cz = _mm256_set1_ps(c[2]);
    for (std::size_t b = 0; b < blocks; ++b) {
        const float* q = p + 3 * kBlock * b;
        __m256 m0 = distance2x8(q, cx, cy, cz);
        __m256 m1 = distance2x8(q + 24, cx, cy, cz);
        for (std::size_t i = 16; i < kBlock; i += 16) {
            m0 = _mm256_max_ps(m0, distance2x8(q + 3 * i, cx, cy, cz));
            m1 = _mm256_max_ps(m1, distance2x8(q + 3 * i + 24, cx, cy, cz));
        }
        out[b] = horizontalMax(_mm256_max_ps(m0, m1));
    }
}

// collectBeyond over whole groups of eight points; returns capacity + 1 on overflow.
__attribute__((target("avx2,fma"))) std::size_t collectBeyondAvx2(const float* p, std::size_t groups, const float* c,
                                                                  float threshold, float* out, std::size_t capacity)
{
    const __m256 cx = _mm256_set1_ps(c[0]), cy = _mm256_set1_ps(c[1]), cz = _mm256_set1_ps(c[2]);
    const __m256 t = _mm256_set1_ps(threshold);
    std::size_t stored = 0;
    for (std::size_t g = 0; g < groups; ++g) {
        const float* q = p + 24 * g;
        // deinterleave8 keeps the points in order, so bit k of the mask is point k of the group.
        unsigned mask = unsigned(_mm256_movemask_ps(_mm256_cmp_ps(distance2x8(q, cx, cy, cz), t, _CMP_GT_OQ)));
        for (; mask != 0; mask &= mask - 1) {
            if (stored == capacity)
                return capacity + 1;
            std::copy_n(q + 3 * unsigned(__builtin_ctz(mask)), 3, out + 3 * stored++);
        }
    }
    return stored;
}

bool hasAvx2()
{
    static const bool supported = [] {
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    }();
    return supported;
}

#endif

// Calls visit(blockIndex, blockMax) for every block, whole blocks in groups through the vector kernel.
template <typename Visit> void forEachBlockMax(std::span<const float> xyz, const ScanCenter& center, Visit&& visit)
{
    const std::size_t n = xyz.size() / 3;
    const std::size_t whole = n / kBlock;
    const float* p = xyz.data();
    std::size_t b = 0;
#if RIGSCOPE_SCAN_X86
    if (hasAvx2()) {
        constexpr std::size_t kGroup = 32;
        float maxima[kGroup];
        for (; b < whole; b += kGroup) {
            const std::size_t count = std::min(kGroup, whole - b);
            blockMaximaAvx2(p + 3 * kBlock * b, count, center.cf, maxima);
            for (std::size_t k = 0; k < count; ++k)
                visit(b + k, maxima[k]);
        }
        b = whole;
    }
#endif
    for (; b * kBlock < n; ++b) {
        const std::size_t begin = b * kBlock;
        visit(b, blockMaxScalar(p + 3 * begin, std::min(kBlock, n - begin), center.cf));
    }
}

} // namespace

ScanCenter makeScanCenter(double x, double y, double z)
{
    ScanCenter s{{x, y, z}, {float(x), float(y), float(z)}, 0.0};
    const double dx = double(s.cf[0]) - x, dy = double(s.cf[1]) - y, dz = double(s.cf[2]) - z;
    s.offset = std::sqrt(dx * dx + dy * dy + dz * dz);
    return s;
}

float maxDistance2Float(std::span<const float> xyz, const ScanCenter& center)
{
    float best = 0.0f;
    forEachBlockMax(xyz, center, [&](std::size_t, float m) { best = std::max(best, m); });
    return best;
}

float insideThreshold(double radius2, const ScanCenter& center)
{
    // d_exact <= d_cf + offset and d_cf^2 <= d_float^2 / (1 - slack): a float squared distance at most
    // (r - offset)^2 (1 - slack) is strictly inside r.
    const double r = std::sqrt(std::max(radius2, 0.0)) - center.offset;
    if (r <= 0.0)
        return -1.0f;
    float t = float(r * r * (1.0 - kSlack));
    if (double(t) > r * r * (1.0 - kSlack))
        t = std::nextafter(t, 0.0f);
    return t;
}

float farthestThreshold(float maxFloat2, const ScanCenter& center)
{
    // The farthest point q* from c is at least as far from cf as the float maximum's point minus 2 offset.
    const double d = std::sqrt(double(maxFloat2) / (1.0 + kSlack)) - 2.0 * center.offset;
    if (d <= 0.0)
        return -1.0f;
    float t = float(d * d * (1.0 - kSlack));
    if (double(t) > d * d * (1.0 - kSlack))
        t = std::nextafter(t, 0.0f);
    return t;
}

double farthestAbove(std::span<const float> xyz, const ScanCenter& center, float threshold, std::uint32_t& index,
                     float* maxima)
{
    const std::size_t n = xyz.size() / 3;
    const float* p = xyz.data();
    double best = -1.0;
    forEachBlockMax(xyz, center, [&](std::size_t b, float blockMax) {
        if (maxima)
            maxima[b] = blockMax;
        if (blockMax <= threshold)
            return;
        const std::size_t end = std::min(n, (b + 1) * kBlock);
        for (std::size_t i = b * kBlock; i < end; ++i) {
            const double dx = double(p[3 * i]) - center.c[0], dy = double(p[3 * i + 1]) - center.c[1],
                         dz = double(p[3 * i + 2]) - center.c[2];
            const double d2 = dx * dx + dy * dy + dz * dz;
            if (d2 > best) {
                best = d2;
                index = static_cast<std::uint32_t>(i);
            }
        }
    });
    return best;
}

std::size_t countOutside(std::span<const float> xyz, const float* lo, const float* hi)
{
    const std::size_t n = xyz.size() / 3;
    const float* p = xyz.data();
    std::size_t outside = 0, i = 0;
#if RIGSCOPE_SCAN_X86
    if (hasAvx2()) {
        outside = countOutsideAvx2(p, n / 8, lo, hi);
        i = n / 8 * 8;
    }
#endif
    for (; i < n; ++i) {
        const float x = p[3 * i], y = p[3 * i + 1], z = p[3 * i + 2];
        // Non-short-circuit ors keep the loop free of branches.
        outside += std::size_t((x < lo[0]) | (x > hi[0]) | (y < lo[1]) | (y > hi[1]) | (z < lo[2]) | (z > hi[2]));
    }
    return outside;
}

namespace {

// collectBeyond over points [begin, end), appending at out[3 * stored]; returns the new count, or
// capacity + 1 on overflow.
std::size_t collectRange(const float* p, std::size_t begin, std::size_t end, const float* cf, float threshold,
                         float* out, std::size_t stored, std::size_t capacity)
{
    std::size_t i = begin;
#if RIGSCOPE_SCAN_X86
    if (hasAvx2()) {
        const std::size_t groups = (end - begin) / 8;
        const std::size_t got = collectBeyondAvx2(p + 3 * begin, groups, cf, threshold, out + 3 * stored, capacity - stored);
        if (got > capacity - stored)
            return capacity + 1;
        stored += got;
        i = begin + 8 * groups;
    }
#endif
    for (; i < end; ++i) {
        const float dx = p[3 * i] - cf[0], dy = p[3 * i + 1] - cf[1], dz = p[3 * i + 2] - cf[2];
        if (dx * dx + dy * dy + dz * dz > threshold) {
            if (stored == capacity)
                return capacity + 1;
            std::copy_n(p + 3 * i, 3, out + 3 * stored++);
        }
    }
    return stored;
}

} // namespace

std::size_t collectBeyond(std::span<const float> xyz, const float* cf, float threshold, float* out,
                          std::size_t capacity, std::span<const float> maxima)
{
    const std::size_t n = xyz.size() / 3;
    if (maxima.size() != scanBlocks(n))
        return collectRange(xyz.data(), 0, n, cf, threshold, out, 0, capacity);
    // Runs of consecutive blocks that may hold points beyond the threshold, each in one call.
    std::size_t stored = 0;
    for (std::size_t b = 0; b < maxima.size();) {
        if (blockBelow(maxima[b], threshold)) {
            ++b;
            continue;
        }
        std::size_t e = b + 1;
        while (e < maxima.size() && !blockBelow(maxima[e], threshold))
            ++e;
        stored = collectRange(xyz.data(), b * kBlock, std::min(n, e * kBlock), cf, threshold, out, stored, capacity);
        if (stored > capacity)
            return stored;
        b = e;
    }
    return stored;
}

double farthestPoint(std::span<const float> xyz, const ScanCenter& center, std::uint32_t& index)
{
    if (xyz.empty())
        return -1.0;
    return farthestAbove(xyz, center, farthestThreshold(maxDistance2Float(xyz, center), center), index);
}

} // namespace rigscope::detail
