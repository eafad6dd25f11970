#include "tests/core/bounds/sphere_checks.h"

#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <cmath>

namespace rigscope::test {

std::vector<glm::dvec3> toPoints(std::span<const float> xyz)
{
    std::vector<glm::dvec3> points;
    for (std::size_t i = 0; i + 2 < xyz.size(); i += 3)
        points.emplace_back(xyz[i], xyz[i + 1], xyz[i + 2]);
    return points;
}

std::string checkContainment(std::span<const float> xyz, const Sphere& sphere)
{
    const std::vector<glm::dvec3> points = toPoints(xyz);
    if (points.empty())
        return sphere.isEmpty() ? std::string() : "non-empty sphere for no points";
    if (sphere.isEmpty())
        return "empty sphere for points";
    const glm::dvec3 c(sphere.center);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const double d = glm::length(points[i] - c);
        if (d > double(sphere.radius))
            return "point " + std::to_string(i) + " outside by " + std::to_string(d - sphere.radius);
    }
    return {};
}

double centerRounding(const Sphere& sphere)
{
    const double largest = std::max({std::abs(sphere.center.x), std::abs(sphere.center.y), std::abs(sphere.center.z)});
    return 2.0 * std::sqrt(3.0) * largest * std::ldexp(1.0, -24);
}

namespace {

// Solves the normal equations of min |sum l_i (s_i - s_0) - (c - s_0)| (Gram matrix of size m - 1).
bool barycentric(const std::vector<glm::dvec3>& s, const glm::dvec3& c, std::vector<double>& lambda)
{
    const std::size_t m = s.size();
    lambda.assign(m, 0.0);
    if (m == 1) {
        lambda[0] = 1.0;
        return true;
    }
    const std::size_t k = m - 1;
    double g[3][3] = {}, b[3] = {};
    for (std::size_t i = 0; i < k; ++i) {
        for (std::size_t j = 0; j < k; ++j)
            g[i][j] = glm::dot(s[i + 1] - s[0], s[j + 1] - s[0]);
        b[i] = glm::dot(s[i + 1] - s[0], c - s[0]);
    }
    // Gaussian elimination with partial pivoting.
    double x[3] = {};
    int order[3] = {0, 1, 2};
    for (std::size_t col = 0; col < k; ++col) {
        std::size_t pivot = col;
        for (std::size_t r = col + 1; r < k; ++r)
            if (std::abs(g[r][col]) > std::abs(g[pivot][col]))
                pivot = r;
        if (std::abs(g[pivot][col]) < 1e-300)
            return false;
        std::swap(g[pivot], g[col]);
        std::swap(b[pivot], b[col]);
        for (std::size_t r = col + 1; r < k; ++r) {
            const double f = g[r][col] / g[col][col];
            for (std::size_t q = col; q < k; ++q)
                g[r][q] -= f * g[col][q];
            b[r] -= f * b[col];
        }
    }
    (void)order;
    for (std::size_t i = k; i-- > 0;) {
        double sum = b[i];
        for (std::size_t q = i + 1; q < k; ++q)
            sum -= g[i][q] * x[q];
        x[i] = sum / g[i][i];
    }
    double rest = 1.0;
    for (std::size_t i = 0; i < k; ++i) {
        lambda[i + 1] = x[i];
        rest -= x[i];
    }
    lambda[0] = rest;
    return true;
}

} // namespace

std::string checkSupport(std::span<const float> xyz, const Sphere& sphere, std::span<const std::uint32_t> support,
                         double tolerance)
{
    const std::vector<glm::dvec3> points = toPoints(xyz);
    if (points.empty())
        return support.empty() ? std::string() : "support for no points";
    if (support.empty() || support.size() > 4)
        return "support of " + std::to_string(support.size()) + " points";
    glm::dvec3 lo(points[0]), hi(points[0]);
    for (const glm::dvec3& p : points) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const double scale = std::max(glm::length(hi - lo), 1e-30);
    const glm::dvec3 c(sphere.center);
    std::vector<glm::dvec3> s;
    for (std::uint32_t i : support) {
        if (i >= points.size())
            return "support index out of range";
        const double d = glm::length(points[i] - c);
        if (std::abs(d - sphere.radius) > tolerance * scale + 2.0 * centerRounding(sphere))
            return "support point " + std::to_string(i) + " off the boundary by " + std::to_string(d - sphere.radius);
        s.push_back(points[i]);
    }
    std::vector<double> lambda;
    if (!barycentric(s, c, lambda))
        return "degenerate support";
    glm::dvec3 rebuilt(0.0);
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (lambda[i] < -1e-6)
            return "centre outside the hull of the support (coordinate " + std::to_string(lambda[i]) + ")";
        rebuilt += lambda[i] * s[i];
    }
    if (glm::length(rebuilt - c) > tolerance * scale + 2.0 * centerRounding(sphere))
        return "centre not in the affine hull of the support";
    return {};
}

namespace {

// Smallest sphere through the points (centre in their affine hull); false when they are degenerate.
bool circumsphere(const std::vector<glm::dvec3>& s, glm::dvec3& center, double& radius)
{
    const std::size_t m = s.size();
    if (m == 1) {
        center = s[0];
        radius = 0.0;
        return true;
    }
    // centre = s0 + sum a_i (s_i - s0) with |c - s_i| = |c - s0|: 2 A^T A a = (|s_i - s0|^2)_i.
    const std::size_t k = m - 1;
    glm::dmat3 g(1.0);
    glm::dvec3 b(0.0);
    for (std::size_t i = 0; i < k; ++i) {
        for (std::size_t j = 0; j < k; ++j)
            g[j][i] = 2.0 * glm::dot(s[i + 1] - s[0], s[j + 1] - s[0]);
        b[i] = glm::dot(s[i + 1] - s[0], s[i + 1] - s[0]);
    }
    const double det = glm::determinant(g);
    double size2 = 0.0;
    for (std::size_t i = 1; i < m; ++i)
        size2 = std::max(size2, glm::dot(s[i] - s[0], s[i] - s[0]));
    if (size2 == 0.0 || !(std::abs(det) >= 1e-12 * std::pow(size2, double(k))))
        return false;
    const glm::dvec3 a = glm::inverse(g) * b;
    center = s[0];
    for (std::size_t i = 0; i < k; ++i)
        center += a[i] * (s[i + 1] - s[0]);
    radius = glm::length(center - s[0]);
    return std::isfinite(radius);
}

} // namespace

double bruteForceMinimalRadius(std::span<const float> xyz)
{
    const std::vector<glm::dvec3> p = toPoints(xyz);
    const std::size_t n = p.size();
    double best = std::numeric_limits<double>::infinity();
    std::vector<glm::dvec3> subset;
    auto consider = [&]() {
        glm::dvec3 c;
        double r = 0.0;
        if (!circumsphere(subset, c, r) || r >= best)
            return;
        for (const glm::dvec3& q : p)
            if (glm::length(q - c) > r * (1.0 + 1e-9) + 1e-12)
                return;
        best = r;
    };
    for (std::size_t a = 0; a < n; ++a) {
        subset = {p[a]};
        consider();
        for (std::size_t b = a + 1; b < n; ++b) {
            subset = {p[a], p[b]};
            consider();
            for (std::size_t c = b + 1; c < n; ++c) {
                subset = {p[a], p[b], p[c]};
                consider();
                for (std::size_t d = c + 1; d < n; ++d) {
                    subset = {p[a], p[b], p[c], p[d]};
                    consider();
                }
            }
        }
    }
    return best;
}

} // namespace rigscope::test
