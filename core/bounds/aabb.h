#pragma once
// Axis-aligned bounding box. A default-constructed box is empty (min > max) and absorbs any point.

#include <glm/glm.hpp>

#include <cmath>
#include <limits>
#include <span>

namespace rigscope {

struct Aabb {
    glm::vec3 min{std::numeric_limits<float>::max()};
    glm::vec3 max{-std::numeric_limits<float>::max()};

    bool isEmpty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
    void extend(const glm::vec3& p)
    {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    void extend(const Aabb& other)
    {
        min = glm::min(min, other.min);
        max = glm::max(max, other.max);
    }
    glm::vec3 center() const { return (min + max) * 0.5f; }
    glm::vec3 size() const { return max - min; }
};

// True when the box is non-empty and every coordinate of its corners is finite. A NaN coordinate never
// extends a box (min/max ignore it), so callers that must reject NaN check the points' own finiteness too.
inline bool isFinite(const Aabb& box)
{
    return !box.isEmpty() && std::isfinite(box.min.x) && std::isfinite(box.min.y) && std::isfinite(box.min.z) &&
           std::isfinite(box.max.x) && std::isfinite(box.max.y) && std::isfinite(box.max.z);
}

// Fraction [0, 1] of the points (3 floats each) outside `box` (0 for no points).
float fractionOutside(std::span<const float> xyz, const Aabb& box);

} // namespace rigscope
