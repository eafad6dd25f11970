#include "core/bounds/aabb.h"

#include "core/bounds/point_scan.h"

namespace rigscope {

float fractionOutside(std::span<const float> xyz, const Aabb& box)
{
    const std::size_t n = xyz.size() / 3;
    if (n == 0)
        return 0.0f;
    const float lo[3] = {box.min.x, box.min.y, box.min.z}, hi[3] = {box.max.x, box.max.y, box.max.z};
    return float(double(detail::countOutside(xyz, lo, hi)) / double(n));
}

} // namespace rigscope
