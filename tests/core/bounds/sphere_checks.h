#pragma once
// Independent checks of a claimed minimal bounding sphere, for the bounds suites.

#include "core/bounds/bounding_sphere.h"

#include <glm/glm.hpp>

#include <span>
#include <string>
#include <vector>

namespace rigscope::test {

std::vector<glm::dvec3> toPoints(std::span<const float> xyz);

// Empty string when every point is inside `sphere` (distance from its float centre, in double, <= radius).
std::string checkContainment(std::span<const float> xyz, const Sphere& sphere);

// How far rounding the centre to float may have moved it (the returned radius absorbs that much).
double centerRounding(const Sphere& sphere);

// Empty string when the support points lie on the boundary (within tolerance * scale) and the centre lies
// in their convex hull (barycentric coordinates >= -1e-6); the boundary tolerance also allows for the
// rounding of the centre to float: the optimality condition of the minimal sphere.
std::string checkSupport(std::span<const float> xyz, const Sphere& sphere, std::span<const std::uint32_t> support,
                         double tolerance = 1e-5);

// The minimal sphere by brute force (every subset of 1 to 4 points, smallest circumscribed sphere that
// contains all points); radius only. For small sets.
double bruteForceMinimalRadius(std::span<const float> xyz);

} // namespace rigscope::test
