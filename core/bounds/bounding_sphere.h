#pragma once
// Bounding spheres of point sets given as flat float arrays (x, y, z per point): the exact minimal
// sphere, and the approximations engines use, for comparison.
//
// The exact sphere is Welzl's move-to-front recursion with Gaertner's incremental support-set update
// (stable on degenerate sets: equal, collinear, coplanar and cospherical points), wrapped in a pivoting
// loop: the minimal sphere of a small working set is computed, the whole set is scanned for the farthest
// point outside it, that point joins the working set, until none lies outside. The last scan is the
// containment check, so every input point is inside the returned sphere (in double precision, measured
// from the returned float centre). Coordinates are taken relative to the box centre and computed in
// double. A MinimalSphereContext keeps the support points of the previous call: an animated mesh changes
// little between frames, so they are an excellent first working set (the warm start). When the pivoting
// loop runs unusually long it falls back to the move-to-front recursion over the whole set in a
// fixed-seed shuffled order (expected linear time), so the result is deterministic either way.

#include "core/bounds/aabb.h"

#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace rigscope {

struct Sphere {
    glm::vec3 center{0.0f};
    float radius = -1.0f; // negative: empty (no points)

    bool isEmpty() const { return radius < 0.0f; }
    // False for the sphere of a point set with an infinite or NaN coordinate (see unboundedSphere()).
    bool isFinite() const
    {
        return std::isfinite(radius) && std::isfinite(center.x) && std::isfinite(center.y) && std::isfinite(center.z);
    }
};

// What the sphere functions return for points with a non-finite coordinate: centre 0, radius +infinity.
inline Sphere unboundedSphere()
{
    return Sphere{glm::vec3(0.0f), std::numeric_limits<float>::infinity()};
}

// The box of the points (empty for no points). xyz.size() must be a multiple of 3.
Aabb computeAabb(std::span<const float> xyz);

// Scratch and warm-start state for computeMinimalSphere; reuse one per point set that changes over time
// (e.g. per skinned mesh). Not thread-safe; cheap to keep. Buffers grow to the largest set seen and are
// then reused without allocation.
class MinimalSphereContext {
public:
    // Forgets the warm start (the next call starts cold).
    void reset();
    // Replaces the warm start by fixed point indices (up to 4 are kept; indices not below pointCount are
    // dropped): the next call on a set of pointCount points starts its working set there. A start that
    // depends on nothing but the seed keeps the result a function of the point set alone, as reset() does,
    // at a fraction of a cold start's cost when the seed's points are near the sphere's boundary (the
    // support points of another pose of the same mesh: a character's extremities stay its extremities).
    void seed(std::span<const std::uint32_t> indices, std::size_t pointCount);

    // Indices (into the last point set) of the support points of the last sphere: 0 to 4 points on its
    // boundary whose convex hull contains its centre; the sphere is the minimal one of these points.
    std::span<const std::uint32_t> supportIndices() const { return {m_support, m_supportCount}; }
    // Full scans of the point set made by the last call (1 when the warm start was already right).
    int lastScans() const { return m_lastScans; }
    // True when the last call needed the whole-set move-to-front fallback.
    bool lastUsedFallback() const { return m_lastFallback; }
    // The last call's final scan: the largest float squared distance from the returned sphere's centre in
    // each block of detail::kScanBlock consecutive points (empty when that call made no scan). A later pass
    // over the same points from that centre can skip the blocks that cannot matter to it (the clip
    // bounds' shells: on Xbot most of a frame's blocks lie well inside its sphere).
    std::span<const float> lastBlockMaxima() const
    {
        return m_maximaValid ? std::span<const float>(m_blockMax) : std::span<const float>{};
    }

private:
    friend Sphere computeMinimalSphere(std::span<const float>, const Aabb&, MinimalSphereContext&);
    struct Entry {
        double p[3];
        std::uint32_t index;
    };
    std::vector<Entry> m_working;
    std::vector<std::uint32_t> m_order; // fallback shuffle
    std::vector<float> m_blockMax;      // per block of the last scan
    bool m_maximaValid = false;
    std::uint32_t m_support[4] = {0, 0, 0, 0};
    std::size_t m_supportCount = 0;
    std::size_t m_lastPointCount = 0;
    bool m_warm = false;
    int m_lastScans = 0;
    bool m_lastFallback = false;
};

// The exact minimal bounding sphere of the points. `box` must be the points' box (computeAabb, or the box
// computeSkinnedVertices returns). Empty sphere for no points; radius 0 for one distinct point; the
// unboundedSphere() when the box is not finite (a point with an infinite or NaN coordinate), at once.
Sphere computeMinimalSphere(std::span<const float> xyz, const Aabb& box, MinimalSphereContext& context);
// Convenience: computes the box and uses a fresh context (cold start).
Sphere computeMinimalSphere(std::span<const float> xyz);

// Engine approximations (all contain every point; none is minimal in general):
// centre of the box, radius the largest distance of a point from it.
Sphere boxCenterSphere(std::span<const float> xyz, const Aabb& box);
// centre of the box, radius half its diagonal (Babylon.js builds its BoundingSphere from min/max this way).
Sphere boxHalfDiagonalSphere(const Aabb& box);
// one incremental pass in point order (three.js's SkinnedMesh.computeBoundingSphere: start with the first
// point and radius 0; for each point outside, move the centre towards it by half the missing distance and
// grow the radius by the same amount, so the new sphere just touches the point and the far side of the old).
Sphere incrementalGrowSphere(std::span<const float> xyz);

// The smallest sphere containing both spheres (either may be empty).
Sphere enclosingSphere(const Sphere& a, const Sphere& b);

} // namespace rigscope
