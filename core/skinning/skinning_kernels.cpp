// The linear blend skinning kernels. Per vertex the four joint matrices are blended first (12 floats each,
// contiguous) and the blended 4x3 applied once: 4 x 12 multiply-adds plus 12 for the transform, against
// 4 x (12 + 3) when each joint transforms the point separately. Influences are sorted by decreasing weight
// at build time and every block of kSkinBlock vertices records its largest influence count, so each block
// runs a loop specialised for that count: zero weights past it are skipped without a branch per vertex
// (a per-vertex test of the weight mispredicts on meshes whose influence counts vary from vertex to
// vertex: 89 M vertices/s against 340 M on a random 50k mesh; measured, see the issue note).

#include "core/skinning/skinning.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define RIGSCOPE_SKINNING_X86 1
#endif

namespace rigscope {

namespace {

// The normal through the inverse transpose of the blended matrix's upper 3x3 (rows a, b, c, each the first
// three of four floats of `r`): M^-T n = ((b x c).n, (c x a).n, (a x b).n) / det, so the direction is the
// cofactor product scaled by the sign of the determinant; normalising removes the magnitude. This costs a
// few more multiplies than the plain 3x3 but keeps normals right under non-uniform and mirrored scales.
inline void skinNormalInverseTranspose(const float* r, float nx, float ny, float nz, float* out)
{
    const float* a = r;
    const float* b = r + 4;
    const float* c = r + 8;
    const float bc[3] = {b[1] * c[2] - b[2] * c[1], b[2] * c[0] - b[0] * c[2], b[0] * c[1] - b[1] * c[0]};
    const float ca[3] = {c[1] * a[2] - c[2] * a[1], c[2] * a[0] - c[0] * a[2], c[0] * a[1] - c[1] * a[0]};
    const float ab[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    const float det = a[0] * bc[0] + a[1] * bc[1] + a[2] * bc[2];
    const float n[3] = {bc[0] * nx + bc[1] * ny + bc[2] * nz, ca[0] * nx + ca[1] * ny + ca[2] * nz,
                        ab[0] * nx + ab[1] * ny + ab[2] * nz};
    const float length2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    const float scale = det != 0.0f && length2 > 0.0f ? std::copysign(1.0f / std::sqrt(length2), det) : 0.0f;
    out[0] = n[0] * scale;
    out[1] = n[1] * scale;
    out[2] = n[2] * scale;
}

// The kernels' box, made non-finite when any output coordinate was (so isFinite(box) tells the caller).
Aabb finishBox(const float* lo, const float* hi, float poison)
{
    Aabb box;
    box.min = glm::vec3(lo[0], lo[1], lo[2]) + poison;
    box.max = glm::vec3(hi[0], hi[1], hi[2]) + poison;
    return box;
}

struct KernelArgs {
    const float* positions;
    const float* normals;
    const std::uint16_t* joints;
    const float* weights;
    const float* matrices; // 12 floats per joint
    float* outPositions;
    float* outNormals;
    std::size_t count;
};

// `poison` accumulates value * 0 over every output coordinate: it stays 0 while they are finite and becomes
// NaN (sticky) at the first infinite or NaN one, which min/max alone would hide.
template <int K, bool WithNormals>
void skinRangePortable(const KernelArgs& a, std::size_t begin, std::size_t end, float* lo, float* hi, float& poison)
{
    for (std::size_t v = begin; v < end; ++v) {
        const std::uint16_t* j = a.joints + 4 * v;
        const float* w = a.weights + 4 * v;
        float r[12];
        const float* m = a.matrices + 12 * std::size_t(j[0]);
        for (int i = 0; i < 12; ++i)
            r[i] = w[0] * m[i];
        for (int k = 1; k < K; ++k) {
            m = a.matrices + 12 * std::size_t(j[k]);
            for (int i = 0; i < 12; ++i)
                r[i] += w[k] * m[i];
        }
        const float x = a.positions[3 * v], y = a.positions[3 * v + 1], z = a.positions[3 * v + 2];
        float* out = a.outPositions + 3 * v;
        for (int c = 0; c < 3; ++c) {
            const float value = r[4 * c] * x + r[4 * c + 1] * y + r[4 * c + 2] * z + r[4 * c + 3];
            out[c] = value;
            lo[c] = value < lo[c] ? value : lo[c];
            hi[c] = value > hi[c] ? value : hi[c];
            poison += value * 0.0f;
        }
        if constexpr (WithNormals)
            skinNormalInverseTranspose(r, a.normals[3 * v], a.normals[3 * v + 1], a.normals[3 * v + 2],
                                       a.outNormals + 3 * v);
    }
}

template <bool WithNormals> Aabb skinPortable(const SkinnedMeshData& mesh, const KernelArgs& a)
{
    float lo[3] = {std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
                   std::numeric_limits<float>::max()};
    float hi[3] = {-lo[0], -lo[1], -lo[2]};
    float poison = 0.0f;
    for (std::size_t b = 0; b * kSkinBlock < a.count; ++b) {
        const std::size_t begin = b * kSkinBlock, end = std::min(a.count, begin + kSkinBlock);
        switch (mesh.blockInfluences[b]) {
        case 1: skinRangePortable<1, WithNormals>(a, begin, end, lo, hi, poison); break;
        case 2: skinRangePortable<2, WithNormals>(a, begin, end, lo, hi, poison); break;
        case 3: skinRangePortable<3, WithNormals>(a, begin, end, lo, hi, poison); break;
        default: skinRangePortable<4, WithNormals>(a, begin, end, lo, hi, poison); break;
        }
    }
    return finishBox(lo, hi, poison);
}

#if RIGSCOPE_SKINNING_X86

template <int K, bool WithNormals>
__attribute__((target("avx2,fma"))) inline void skinRangeAvx2(const KernelArgs& a, std::size_t begin, std::size_t end,
                                                              __m128& lo, __m128& hi, __m128& poison)
{
    const __m128 one = _mm_set1_ps(1.0f);
    for (std::size_t v = begin; v < end; ++v) {
        const std::uint16_t* j = a.joints + 4 * v;
        const float* w = a.weights + 4 * v;
        const float* m = a.matrices + 12 * std::size_t(j[0]);
        __m256 wk = _mm256_broadcast_ss(w);
        __m256 r01 = _mm256_mul_ps(wk, _mm256_loadu_ps(m));
        __m128 r2 = _mm_mul_ps(_mm256_castps256_ps128(wk), _mm_loadu_ps(m + 8));
        for (int k = 1; k < K; ++k) {
            m = a.matrices + 12 * std::size_t(j[k]);
            wk = _mm256_broadcast_ss(w + k);
            r01 = _mm256_fmadd_ps(wk, _mm256_loadu_ps(m), r01);
            r2 = _mm_fmadd_ps(_mm256_castps256_ps128(wk), _mm_loadu_ps(m + 8), r2);
        }
        const bool last = v + 1 == a.count;
        const float* pin = a.positions + 3 * v;
        const __m128 p = last ? _mm_setr_ps(pin[0], pin[1], pin[2], 1.0f) : _mm_blend_ps(_mm_loadu_ps(pin), one, 8);
        const __m256 p2 = _mm256_insertf128_ps(_mm256_castps128_ps256(p), p, 1);
        const __m256 t01 = _mm256_mul_ps(r01, p2);
        const __m128 t2 = _mm_mul_ps(r2, p);
        const __m128 h01 = _mm_hadd_ps(_mm256_castps256_ps128(t01), _mm256_extractf128_ps(t01, 1));
        const __m128 result = _mm_hadd_ps(h01, _mm_hadd_ps(t2, t2)); // x', y', z', z'
        lo = _mm_min_ps(lo, result);
        hi = _mm_max_ps(hi, result);
        poison = _mm_fmadd_ps(result, _mm_setzero_ps(), poison);
        float* out = a.outPositions + 3 * v;
        if (!last) {
            _mm_storeu_ps(out, result);
        } else {
            alignas(16) float tail[4];
            _mm_store_ps(tail, result);
            out[0] = tail[0];
            out[1] = tail[1];
            out[2] = tail[2];
        }
        if constexpr (WithNormals) {
            alignas(32) float r[12];
            _mm256_store_ps(r, r01);
            _mm_store_ps(r + 8, r2);
            skinNormalInverseTranspose(r, a.normals[3 * v], a.normals[3 * v + 1], a.normals[3 * v + 2],
                                       a.outNormals + 3 * v);
        }
    }
}

// Rows 0 and 1 of the blended matrix live in one 256-bit register, row 2 in a 128-bit one; the three dot
// products with (x, y, z, 1) are finished with horizontal adds. The output is stored 4 floats at a time
// at a 12-byte stride (the fourth lane is overwritten by the next vertex), the last vertex by scalars,
// and the input is read 4 floats at a time except for the last vertex, so nothing past either array is
// touched.
template <bool WithNormals>
__attribute__((target("avx2,fma"))) Aabb skinAvx2(const SkinnedMeshData& mesh, const KernelArgs& a)
{
    __m128 lo = _mm_set1_ps(std::numeric_limits<float>::max());
    __m128 hi = _mm_set1_ps(-std::numeric_limits<float>::max());
    __m128 poison = _mm_setzero_ps();
    for (std::size_t b = 0; b * kSkinBlock < a.count; ++b) {
        const std::size_t begin = b * kSkinBlock, end = std::min(a.count, begin + kSkinBlock);
        switch (mesh.blockInfluences[b]) {
        case 1: skinRangeAvx2<1, WithNormals>(a, begin, end, lo, hi, poison); break;
        case 2: skinRangeAvx2<2, WithNormals>(a, begin, end, lo, hi, poison); break;
        case 3: skinRangeAvx2<3, WithNormals>(a, begin, end, lo, hi, poison); break;
        default: skinRangeAvx2<4, WithNormals>(a, begin, end, lo, hi, poison); break;
        }
    }
    alignas(16) float l[4], h[4], p[4];
    _mm_store_ps(l, lo);
    _mm_store_ps(h, hi);
    _mm_store_ps(p, poison);
    return finishBox(l, h, p[0] + p[1] + p[2]);
}

// GCC 12's avx512fintrin.h builds "undefined" registers from themselves (`__m512 __Y = __Y;`), which
// -Wmaybe-uninitialized reports in every caller of the intrinsics that use them; the values are never read.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

// Four vertices per step, each vertex's blended 4x3 matrix in one 512-bit register (12 of 16 lanes, the
// matrices read with masked loads, which never touch memory past the 12 floats). Each register is
// multiplied by its vertex's (x, y, z, 1) repeated per row; two shuffle-and-add stages sum the 4-lane
// groups of all four registers at once, leaving row r of the four vertices in group r, and one permute
// turns that into the output's x y z order: 12 floats, one masked store. Against the AVX2 kernel this
// halves the loads and multiply-adds of the blend and replaces twelve horizontal adds by six operations.
// The last (count % 4) vertices of a block go through the AVX2 kernel.
// Per 4-lane group of x and y: (x0+x1, x2+x3, y0+y1, y2+y3).
__attribute__((target("avx512f"))) inline __m512 pairSums(__m512 x, __m512 y)
{
    return _mm512_add_ps(_mm512_shuffle_ps(x, y, _MM_SHUFFLE(2, 0, 2, 0)),
                         _mm512_shuffle_ps(x, y, _MM_SHUFFLE(3, 1, 3, 1)));
}

template <int K>
__attribute__((target("avx512f,avx2,fma"))) inline void
skinRangeAvx512(const KernelArgs& a, std::size_t begin, std::size_t& end4, __m512& lo, __m512& hi, __m512& poison)
{
    constexpr __mmask16 kRows = 0x0FFF;
    const __m512 one = _mm512_set1_ps(1.0f);
    // Lane 4r + c of vertex q's position register: component c of its position (lane 3: the 1).
    const __m512i gather[4] = {_mm512_setr_epi32(0, 1, 2, 0, 0, 1, 2, 0, 0, 1, 2, 0, 0, 0, 0, 0),
                               _mm512_setr_epi32(3, 4, 5, 0, 3, 4, 5, 0, 3, 4, 5, 0, 0, 0, 0, 0),
                               _mm512_setr_epi32(6, 7, 8, 0, 6, 7, 8, 0, 6, 7, 8, 0, 0, 0, 0, 0),
                               _mm512_setr_epi32(9, 10, 11, 0, 9, 10, 11, 0, 9, 10, 11, 0, 0, 0, 0, 0)};
    // Output lane 3q + r takes row r of vertex q, which the sums hold in lane 4r + q.
    const __m512i scatter = _mm512_setr_epi32(0, 4, 8, 1, 5, 9, 2, 6, 10, 3, 7, 11, 12, 13, 14, 15);
    std::size_t v = begin;
    for (; v + 4 <= end4; v += 4) {
        const __m512 positions = _mm512_maskz_loadu_ps(kRows, a.positions + 3 * v);
        __m512 t[4];
        for (int q = 0; q < 4; ++q) {
            const std::uint16_t* j = a.joints + 4 * (v + std::size_t(q));
            const float* w = a.weights + 4 * (v + std::size_t(q));
            __m512 r =
                _mm512_mul_ps(_mm512_set1_ps(w[0]), _mm512_maskz_loadu_ps(kRows, a.matrices + 12 * std::size_t(j[0])));
            for (int k = 1; k < K; ++k)
                r = _mm512_fmadd_ps(_mm512_set1_ps(w[k]),
                                    _mm512_maskz_loadu_ps(kRows, a.matrices + 12 * std::size_t(j[k])), r);
            t[q] = _mm512_mul_ps(r, _mm512_mask_permutexvar_ps(one, 0x0777, gather[q], positions));
        }
        // Per 4-lane group: (a0+a1, a2+a3, b0+b1, b2+b3), then (a01+a23, b01+b23, c01+c23, d01+d23): the
        // AVX2 kernel's horizontal adds in the same order, so both kernels give the same bits.
        const __m512 sums = pairSums(pairSums(t[0], t[1]), pairSums(t[2], t[3]));
        lo = _mm512_mask_min_ps(lo, kRows, lo, sums);
        hi = _mm512_mask_max_ps(hi, kRows, hi, sums);
        poison = _mm512_fmadd_ps(sums, _mm512_setzero_ps(), poison);
        _mm512_mask_storeu_ps(a.outPositions + 3 * v, kRows, _mm512_permutexvar_ps(scatter, sums));
    }
    end4 = v;
}

// Permutation indices (for _mm512_permutex2var_ps) between 16 points stored x y z x y z... in three
// registers and the same points as one register per coordinate, in two steps each way.
struct RigidShuffles {
    alignas(64) std::int32_t split[3][2][16]; // coordinate c: (first 32 floats -> t), (t, last 16 -> c's values)
    alignas(64) std::int32_t join[3][2][16];  // output register k: (x, y -> u), (u, z -> floats 16k...16k+15)
};

constexpr RigidShuffles makeRigidShuffles()
{
    RigidShuffles s{};
    for (int c = 0; c < 3; ++c)
        for (int i = 0; i < 16; ++i) {
            const int source = 3 * i + c;
            s.split[c][0][i] = source < 32 ? source : 0;
            s.split[c][1][i] = source < 32 ? i : 16 + source - 32;
        }
    for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 16; ++l) {
            const int f = 16 * k + l, v = f / 3, component = f % 3;
            s.join[k][0][l] = component == 0 ? v : component == 1 ? 16 + v : 0;
            s.join[k][1][l] = component == 2 ? 16 + v : l;
        }
    return s;
}

constexpr RigidShuffles kRigidShuffles = makeRigidShuffles();

__attribute__((target("avx512f"))) inline __m512i index(const std::int32_t* lanes)
{
    return _mm512_load_si512(static_cast<const void*>(lanes));
}

// A rigid block (every vertex of weight 1 on one joint): sixteen vertices per step, one register per
// coordinate, transformed by the joint's matrix alone. Each output coordinate is computed as the blending
// kernels compute it for such a vertex (their blended matrix is 1 * M = M exactly): (m0 x + m1 y) +
// (m2 z + m3), products and sums rounded one by one (the _round_ forms are never fused into FMAs), so
// the positions and the box have the same bits. 12 multiplies and 9 adds per 16 vertices, against 4 x 12
// multiply-adds and a transform per vertex in the blending loop.
__attribute__((target("avx512f"))) inline void skinRigidBlockAvx512(const KernelArgs& a, std::size_t begin,
                                                                    __m512* lo, __m512* hi, __m512& poison)
{
    constexpr int kRound = _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC;
    const float* m = a.matrices + 12 * std::size_t(a.joints[4 * begin]);
    __m512 row[3][4];
    for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 4; ++k)
            row[r][k] = _mm512_set1_ps(m[4 * r + k]);
    for (std::size_t v = begin; v < begin + kSkinBlock; v += 16) {
        const float* in = a.positions + 3 * v;
        const __m512 first = _mm512_loadu_ps(in), second = _mm512_loadu_ps(in + 16), third = _mm512_loadu_ps(in + 32);
        __m512 p[3];
        for (int c = 0; c < 3; ++c) {
            const __m512 t = _mm512_permutex2var_ps(first, index(kRigidShuffles.split[c][0]), second);
            p[c] = _mm512_permutex2var_ps(t, index(kRigidShuffles.split[c][1]), third);
        }
        __m512 out[3];
        for (int r = 0; r < 3; ++r) {
            const __m512 xy = _mm512_add_round_ps(_mm512_mul_round_ps(row[r][0], p[0], kRound),
                                                  _mm512_mul_round_ps(row[r][1], p[1], kRound), kRound);
            const __m512 zw = _mm512_add_round_ps(_mm512_mul_round_ps(row[r][2], p[2], kRound), row[r][3], kRound);
            out[r] = _mm512_add_round_ps(xy, zw, kRound);
            lo[r] = _mm512_min_ps(lo[r], out[r]);
            hi[r] = _mm512_max_ps(hi[r], out[r]);
            poison = _mm512_fmadd_ps(out[r], _mm512_setzero_ps(), poison);
        }
        float* o = a.outPositions + 3 * v;
        for (int k = 0; k < 3; ++k) {
            const __m512 u = _mm512_permutex2var_ps(out[0], index(kRigidShuffles.join[k][0]), out[1]);
            _mm512_storeu_ps(o + 16 * k, _mm512_permutex2var_ps(u, index(kRigidShuffles.join[k][1]), out[2]));
        }
    }
}

__attribute__((target("avx512f,avx2,fma"))) Aabb skinAvx512(const SkinnedMeshData& mesh, const KernelArgs& a)
{
    __m512 lo = _mm512_set1_ps(std::numeric_limits<float>::max());
    __m512 hi = _mm512_set1_ps(-std::numeric_limits<float>::max());
    __m512 poison = _mm512_setzero_ps();
    __m128 tailLo = _mm_set1_ps(std::numeric_limits<float>::max());
    __m128 tailHi = _mm_set1_ps(-std::numeric_limits<float>::max());
    __m128 tailPoison = _mm_setzero_ps();
    __m512 rigidLo[3], rigidHi[3], rigidPoison = _mm512_setzero_ps();
    for (int r = 0; r < 3; ++r) {
        rigidLo[r] = _mm512_set1_ps(std::numeric_limits<float>::max());
        rigidHi[r] = _mm512_set1_ps(-std::numeric_limits<float>::max());
    }
    for (std::size_t b = 0; b * kSkinBlock < a.count; ++b) {
        const std::size_t begin = b * kSkinBlock, end = std::min(a.count, begin + kSkinBlock);
        if (mesh.blockRigid[b]) {
            skinRigidBlockAvx512(a, begin, rigidLo, rigidHi, rigidPoison);
            continue;
        }
        std::size_t done = begin + (end - begin) / 4 * 4;
        switch (mesh.blockInfluences[b]) {
        case 1:
            skinRangeAvx512<1>(a, begin, done, lo, hi, poison);
            skinRangeAvx2<1, false>(a, done, end, tailLo, tailHi, tailPoison);
            break;
        case 2:
            skinRangeAvx512<2>(a, begin, done, lo, hi, poison);
            skinRangeAvx2<2, false>(a, done, end, tailLo, tailHi, tailPoison);
            break;
        case 3:
            skinRangeAvx512<3>(a, begin, done, lo, hi, poison);
            skinRangeAvx2<3, false>(a, done, end, tailLo, tailHi, tailPoison);
            break;
        default:
            skinRangeAvx512<4>(a, begin, done, lo, hi, poison);
            skinRangeAvx2<4, false>(a, done, end, tailLo, tailHi, tailPoison);
            break;
        }
    }
    // Lane 4r + q holds row r: the box's coordinate r is the extreme of its group and of the tail's lane r.
    alignas(64) float l[16], h[16], p[16];
    alignas(16) float tl[4], th[4], tp[4];
    _mm512_store_ps(l, lo);
    _mm512_store_ps(h, hi);
    _mm512_store_ps(p, poison);
    _mm_store_ps(tl, tailLo);
    _mm_store_ps(th, tailHi);
    _mm_store_ps(tp, tailPoison);
    // The rigid blocks' extremes, one register per coordinate (GCC 12's _mm512_reduce_* trip -Wuninitialized).
    alignas(64) float rl[3][16], rh[3][16], rp[16];
    _mm512_store_ps(rp, rigidPoison);
    float boxLo[3], boxHi[3], sum = tp[0] + tp[1] + tp[2];
    for (int i = 0; i < 16; ++i)
        sum += rp[i];
    for (int r = 0; r < 3; ++r) {
        _mm512_store_ps(rl[r], rigidLo[r]);
        _mm512_store_ps(rh[r], rigidHi[r]);
        boxLo[r] = *std::min_element(rl[r], rl[r] + 16);
        boxHi[r] = *std::max_element(rh[r], rh[r] + 16);
        boxLo[r] = std::min(boxLo[r], tl[r]);
        boxHi[r] = std::max(boxHi[r], th[r]);
        for (int q = 0; q < 4; ++q) {
            boxLo[r] = std::min(boxLo[r], l[4 * r + q]);
            boxHi[r] = std::max(boxHi[r], h[4 * r + q]);
            sum += p[4 * r + q];
        }
    }
    return finishBox(boxLo, boxHi, sum);
}

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

SkinningKernel detectBestKernel()
{
    __builtin_cpu_init();
    if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma"))
        return SkinningKernel::Portable;
    return __builtin_cpu_supports("avx512f") ? SkinningKernel::Avx512 : SkinningKernel::Avx2;
}

#endif

KernelArgs makeArgs(const SkinnedMeshData& mesh, std::span<const JointMatrix4x3> jointMatrices,
                    std::span<float> outPositions, std::span<float> outNormals)
{
    return KernelArgs{mesh.positions.data(),        mesh.normals.data(), mesh.joints.data(), mesh.weights.data(),
                      &jointMatrices[0].rows[0][0], outPositions.data(), outNormals.data(),  mesh.vertexCount()};
}

void checkArguments(const SkinnedMeshData& mesh, std::span<const JointMatrix4x3> jointMatrices,
                    std::span<float> outPositions, std::span<float> outNormals)
{
    assert(jointMatrices.size() >= mesh.jointCount);
    assert(outPositions.size() == mesh.positions.size());
    assert(outNormals.empty() ||
           (outNormals.size() == mesh.positions.size() && mesh.normals.size() == outNormals.size()));
    assert(mesh.joints.size() == 4 * mesh.vertexCount() && mesh.weights.size() == 4 * mesh.vertexCount());
    assert(mesh.blockInfluences.size() == (mesh.vertexCount() + kSkinBlock - 1) / kSkinBlock);
    assert(mesh.blockRigid.size() == mesh.blockInfluences.size());
    (void)mesh;
    (void)jointMatrices;
    (void)outPositions;
    (void)outNormals;
}

} // namespace

SkinningKernel bestSkinningKernel()
{
#if RIGSCOPE_SKINNING_X86
    static const SkinningKernel best = detectBestKernel();
    return best;
#else
    return SkinningKernel::Portable;
#endif
}

bool skinningKernelAvailable(SkinningKernel kernel)
{
    return int(kernel) <= int(bestSkinningKernel());
}

const char* skinningKernelName(SkinningKernel kernel)
{
    switch (kernel) {
    case SkinningKernel::Portable: return "portable";
    case SkinningKernel::Avx2: return "avx2+fma";
    case SkinningKernel::Avx512: return "avx512f";
    }
    return "?";
}

Aabb computeSkinnedVerticesWith(SkinningKernel kernel, const SkinnedMeshData& mesh,
                                std::span<const JointMatrix4x3> jointMatrices, std::span<float> outPositions,
                                std::span<float> outNormals)
{
    assert(skinningKernelAvailable(kernel));
    checkArguments(mesh, jointMatrices, outPositions, outNormals);
    if (mesh.vertexCount() == 0)
        return {};
    const KernelArgs args = makeArgs(mesh, jointMatrices, outPositions, outNormals);
    const bool normals = !outNormals.empty();
    switch (kernel) {
#if RIGSCOPE_SKINNING_X86
    case SkinningKernel::Avx512:
        if (!normals) // the normals' inverse transpose is per vertex: the AVX2 kernel does it
            return skinAvx512(mesh, args);
        [[fallthrough]];
    case SkinningKernel::Avx2: return normals ? skinAvx2<true>(mesh, args) : skinAvx2<false>(mesh, args);
#endif
    default: return normals ? skinPortable<true>(mesh, args) : skinPortable<false>(mesh, args);
    }
}

Aabb computeSkinnedVertices(const SkinnedMeshData& mesh, std::span<const JointMatrix4x3> jointMatrices,
                            std::span<float> outPositions, std::span<float> outNormals)
{
    return computeSkinnedVerticesWith(bestSkinningKernel(), mesh, jointMatrices, outPositions, outNormals);
}

} // namespace rigscope
