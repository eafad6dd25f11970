#include "core/bounds/bounding_sphere.h"

#include "core/bounds/point_scan.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <random>

namespace rigscope {

namespace {

// Squared distances are compared with a tolerance relative to the squared half-diagonal of the box, so
// that rounding in the support-set update never makes a point look outside forever. The scan tolerance
// is larger than the recursion's: a point the scan adds is one the recursion will really absorb.
constexpr double kRecursionTolerance = 1e-13;
constexpr double kScanTolerance = 1e-10;
constexpr double kDegenerateTolerance = 1e-20; // push of a point (nearly) in the affine hull of the support
constexpr std::size_t kWorkingSetLimit = 48;
constexpr int kPivotLimit = 64;

double dot3(const double* a, const double* b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// The smallest ball with 1 to 4 given points on its boundary, built point by point (Gaertner 1999): each
// new point contributes the component of (p - q0) orthogonal to the previous ones, and the centre moves
// along it. A push whose orthogonal component vanishes (p in the affine hull of the support) is refused.
class SupportBall {
public:
    void clear(double scale2)
    {
        m_size = 0;
        m_center[0] = m_center[1] = m_center[2] = 0.0;
        m_radius2 = -1.0;
        m_scale2 = scale2;
    }
    std::size_t size() const { return m_size; }
    const double* center() const { return m_center; }
    double radius2() const { return m_radius2; }
    double excess(const double* p) const
    {
        const double d[3] = {p[0] - m_center[0], p[1] - m_center[1], p[2] - m_center[2]};
        return dot3(d, d) - m_radius2;
    }

    bool push(const double* p)
    {
        const std::size_t m = m_size;
        if (m == 0) {
            std::copy(p, p + 3, m_q0);
            std::copy(p, p + 3, m_c[0]);
            m_r2[0] = 0.0;
        } else {
            double q[3] = {p[0] - m_q0[0], p[1] - m_q0[1], p[2] - m_q0[2]};
            double* v = m_v[m];
            std::copy(q, q + 3, v);
            for (std::size_t i = 1; i < m; ++i) {
                const double a = 2.0 * dot3(m_v[i], q) / m_z[i];
                for (int k = 0; k < 3; ++k)
                    v[k] -= a * m_v[i][k];
            }
            m_z[m] = 2.0 * dot3(v, v);
            if (m_z[m] <= kDegenerateTolerance * m_scale2)
                return false;
            const double d[3] = {p[0] - m_c[m - 1][0], p[1] - m_c[m - 1][1], p[2] - m_c[m - 1][2]};
            const double e = dot3(d, d) - m_r2[m - 1];
            const double f = e / m_z[m];
            for (int k = 0; k < 3; ++k)
                m_c[m][k] = m_c[m - 1][k] + f * v[k];
            m_r2[m] = m_r2[m - 1] + e * f / 2.0;
        }
        std::copy(m_c[m], m_c[m] + 3, m_center);
        m_radius2 = m_r2[m];
        ++m_size;
        return true;
    }
    void pop() { --m_size; }

private:
    std::size_t m_size = 0;
    double m_q0[3] = {};
    double m_v[4][3] = {};
    double m_z[4] = {};
    double m_c[4][3] = {};
    double m_r2[4] = {};
    double m_center[3] = {};
    double m_radius2 = -1.0;
    double m_scale2 = 1.0;
};

template <typename EntryT> struct MoveToFront {
    std::vector<EntryT>& list;
    SupportBall& ball;
    double tolerance;
    std::uint32_t stack[4] = {};
    std::uint32_t support[4] = {};
    std::size_t supportCount = 0;

    // Welzl's recursion over list[0, end) with the points of `ball` fixed on the boundary; a point found
    // outside is moved to the front so later passes meet the important points first.
    void run(std::size_t end)
    {
        if (ball.size() == 4)
            return;
        for (std::size_t i = 0; i < end; ++i) {
            if (ball.excess(list[i].p) <= tolerance)
                continue;
            if (!ball.push(list[i].p))
                continue;
            stack[ball.size() - 1] = list[i].index;
            supportCount = ball.size();
            std::copy(stack, stack + supportCount, support);
            run(i);
            ball.pop();
            std::rotate(list.begin(), list.begin() + static_cast<std::ptrdiff_t>(i),
                        list.begin() + static_cast<std::ptrdiff_t>(i) + 1);
        }
    }
};

Sphere finish(const double* origin, const double* center, double radius2, double farthest2)
{
    const double c[3] = {origin[0] + center[0], origin[1] + center[1], origin[2] + center[2]};
    Sphere sphere;
    sphere.center = glm::vec3(float(c[0]), float(c[1]), float(c[2]));
    // The float centre is off the double one by rounding; widen by that offset (triangle inequality),
    // then round the radius up, so containment holds from the centre actually returned.
    const double offset[3] = {double(sphere.center.x) - c[0], double(sphere.center.y) - c[1],
                              double(sphere.center.z) - c[2]};
    const double radius = std::sqrt(std::max(radius2, farthest2)) + std::sqrt(dot3(offset, offset));
    float r = float(radius);
    if (double(r) < radius)
        r = std::nextafter(r, std::numeric_limits<float>::infinity());
    sphere.radius = r;
    return sphere;
}

} // namespace

Aabb computeAabb(std::span<const float> xyz)
{
    assert(xyz.size() % 3 == 0);
    Aabb box;
    for (std::size_t i = 0; i + 2 < xyz.size(); i += 3)
        box.extend(glm::vec3(xyz[i], xyz[i + 1], xyz[i + 2]));
    return box;
}

void MinimalSphereContext::reset()
{
    m_warm = false;
    m_supportCount = 0;
    m_maximaValid = false;
}

void MinimalSphereContext::seed(std::span<const std::uint32_t> indices, std::size_t pointCount)
{
    m_supportCount = 0;
    for (std::uint32_t index : indices)
        if (index < pointCount && m_supportCount < 4)
            m_support[m_supportCount++] = index;
    m_lastPointCount = pointCount;
    m_warm = m_supportCount > 0;
    m_maximaValid = false;
}

Sphere computeMinimalSphere(std::span<const float> xyz, const Aabb& box, MinimalSphereContext& context)
{
    assert(xyz.size() % 3 == 0);
    const std::size_t n = xyz.size() / 3;
    context.m_lastScans = 0;
    context.m_lastFallback = false;
    context.m_maximaValid = false;
    if (n == 0) {
        context.m_supportCount = 0;
        context.m_warm = false;
        return {};
    }
    if (!isFinite(box)) {
        // Infinite or NaN coordinates have no minimal sphere, and the support-set updates would never settle
        // on them (every NaN point looks outside forever): report the set as unbounded instead of looping.
        context.m_supportCount = 0;
        context.m_warm = false;
        return unboundedSphere();
    }
    const glm::dvec3 boxCenter = (glm::dvec3(box.min) + glm::dvec3(box.max)) * 0.5;
    const double origin[3] = {boxCenter.x, boxCenter.y, boxCenter.z};
    const glm::dvec3 half = (glm::dvec3(box.max) - glm::dvec3(box.min)) * 0.5;
    const double scale2 = glm::dot(half, half);
    auto entry = [&](std::uint32_t i) {
        MinimalSphereContext::Entry e;
        for (int k = 0; k < 3; ++k)
            e.p[k] = double(xyz[3 * i + k]) - origin[k];
        e.index = i;
        return e;
    };
    if (scale2 == 0.0) {
        // All points equal: the box centre is the point itself.
        context.m_support[0] = 0;
        context.m_supportCount = 1;
        context.m_lastPointCount = n;
        context.m_warm = true;
        const double zero[3] = {0.0, 0.0, 0.0};
        return finish(origin, zero, 0.0, 0.0);
    }

    std::vector<MinimalSphereContext::Entry>& working = context.m_working;
    working.clear();
    if (context.m_warm && context.m_lastPointCount == n) {
        for (std::size_t s = 0; s < context.m_supportCount; ++s)
            working.push_back(entry(context.m_support[s]));
    } else {
        // Cold start: the points that touch the box (at most six).
        std::uint32_t extreme[6] = {0, 0, 0, 0, 0, 0};
        for (std::uint32_t i = 0; i < n; ++i)
            for (int k = 0; k < 3; ++k) {
                if (xyz[3 * i + k] < xyz[3 * extreme[2 * k] + k])
                    extreme[2 * k] = i;
                if (xyz[3 * i + k] > xyz[3 * extreme[2 * k + 1] + k])
                    extreme[2 * k + 1] = i;
            }
        std::sort(extreme, extreme + 6);
        for (int k = 0; k < 6; ++k)
            if (k == 0 || extreme[k] != extreme[k - 1])
                working.push_back(entry(extreme[k]));
    }

    SupportBall ball;
    MoveToFront<MinimalSphereContext::Entry> mtf{working, ball, kRecursionTolerance * scale2};
    context.m_blockMax.resize(detail::scanBlocks(n));
    double farthest2 = 0.0;
    std::uint32_t far = 0;
    // Solves the ball of the working set, then finds the point farthest outside it. Only points that may lie
    // outside are measured in double; the rest are provably inside.
    const auto solveAndScan = [&] {
        ball.clear(scale2);
        mtf.supportCount = 0;
        mtf.run(working.size());
        const detail::ScanCenter center = detail::makeScanCenter(
            origin[0] + ball.center()[0], origin[1] + ball.center()[1], origin[2] + ball.center()[2]);
        far = 0;
        farthest2 = detail::farthestAbove(xyz, center, detail::insideThreshold(ball.radius2(), center), far,
                                          context.m_blockMax.data());
        ++context.m_lastScans;
    };
    bool converged = false;
    for (int pivot = 0; pivot < kPivotLimit; ++pivot) {
        solveAndScan();
        if (farthest2 - ball.radius2() <= kScanTolerance * scale2) {
            converged = true;
            break;
        }
        // The support set alone defines the ball, so pruning to it keeps the radius increasing strictly.
        if (working.size() >= kWorkingSetLimit) {
            working.clear();
            for (std::size_t s = 0; s < mtf.supportCount; ++s)
                working.push_back(entry(mtf.support[s]));
        }
        working.insert(working.begin(), entry(far));
    }
    if (!converged) {
        // Expected linear time whatever the input: the recursion over every point, in a fixed-seed order.
        context.m_lastFallback = true;
        std::vector<std::uint32_t>& order = context.m_order;
        order.resize(n);
        for (std::uint32_t i = 0; i < n; ++i)
            order[i] = i;
        std::mt19937 random(0x5eed);
        for (std::size_t i = n - 1; i > 0; --i)
            std::swap(order[i], order[std::uniform_int_distribution<std::size_t>(0, i)(random)]);
        working.clear();
        for (std::uint32_t i : order)
            working.push_back(entry(i));
        solveAndScan();
    }
    std::copy(mtf.support, mtf.support + mtf.supportCount, context.m_support);
    context.m_supportCount = mtf.supportCount;
    context.m_lastPointCount = n;
    context.m_warm = true;
    // The last scan was from the final ball's centre, which finish() rounds to float as the scan did.
    context.m_maximaValid = true;
    return finish(origin, ball.center(), ball.radius2(), farthest2);
}

Sphere computeMinimalSphere(std::span<const float> xyz)
{
    MinimalSphereContext context;
    return computeMinimalSphere(xyz, computeAabb(xyz), context);
}

Sphere boxCenterSphere(std::span<const float> xyz, const Aabb& box)
{
    if (xyz.empty())
        return {};
    const glm::dvec3 c = (glm::dvec3(box.min) + glm::dvec3(box.max)) * 0.5;
    const double origin[3] = {0.0, 0.0, 0.0};
    const double center[3] = {c.x, c.y, c.z};
    std::uint32_t far = 0;
    const double farthest2 = detail::farthestPoint(xyz, detail::makeScanCenter(c.x, c.y, c.z), far);
    return finish(origin, center, 0.0, farthest2);
}

Sphere boxHalfDiagonalSphere(const Aabb& box)
{
    if (box.isEmpty())
        return {};
    const glm::dvec3 c = (glm::dvec3(box.min) + glm::dvec3(box.max)) * 0.5;
    const glm::dvec3 half = (glm::dvec3(box.max) - glm::dvec3(box.min)) * 0.5;
    const double origin[3] = {0.0, 0.0, 0.0};
    const double center[3] = {c.x, c.y, c.z};
    return finish(origin, center, glm::dot(half, half), 0.0);
}

Sphere incrementalGrowSphere(std::span<const float> xyz)
{
    assert(xyz.size() % 3 == 0);
    const std::size_t n = xyz.size() / 3;
    if (n == 0)
        return {};
    glm::dvec3 c(xyz[0], xyz[1], xyz[2]);
    double r = 0.0;
    for (std::size_t i = 1; i < n; ++i) {
        const glm::dvec3 p(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
        const glm::dvec3 d = p - c;
        const double length2 = glm::dot(d, d);
        if (length2 <= r * r)
            continue;
        const double length = std::sqrt(length2);
        const double grow = (length - r) * 0.5;
        c += d * (grow / length);
        r += grow;
    }
    // Rounding in the pass may leave a point a hair outside; the containment pass settles it.
    const double origin[3] = {0.0, 0.0, 0.0};
    const double center[3] = {c.x, c.y, c.z};
    std::uint32_t far = 0;
    return finish(origin, center, r * r, detail::farthestPoint(xyz, detail::makeScanCenter(c.x, c.y, c.z), far));
}

Sphere enclosingSphere(const Sphere& a, const Sphere& b)
{
    if (a.isEmpty())
        return b;
    if (b.isEmpty())
        return a;
    const glm::dvec3 ca(a.center), cb(b.center);
    const double d = glm::length(cb - ca);
    if (d + b.radius <= a.radius)
        return a;
    if (d + a.radius <= b.radius)
        return b;
    const double radius = (d + a.radius + b.radius) * 0.5;
    const glm::dvec3 c = ca + (cb - ca) * ((radius - a.radius) / d);
    const double origin[3] = {0.0, 0.0, 0.0};
    const double center[3] = {c.x, c.y, c.z};
    return finish(origin, center, radius * radius, 0.0);
}

} // namespace rigscope
