#include "core/evaluation/rigid_transform.h"

#include <cassert>

namespace rigscope {

Aabb transformPoints(const glm::mat4& matrix, std::span<const float> in, std::span<float> out)
{
    assert(in.size() == out.size() && in.size() % 3 == 0);
    Aabb box;
    float poison = 0.0f; // value * 0 stays 0 for finite values and turns NaN, for good, at the first other one
    for (std::size_t i = 0; i + 2 < in.size(); i += 3) {
        const glm::vec3 p = glm::vec3(matrix * glm::vec4(in[i], in[i + 1], in[i + 2], 1.0f));
        out[i] = p.x;
        out[i + 1] = p.y;
        out[i + 2] = p.z;
        box.extend(p);
        poison += p.x * 0.0f + p.y * 0.0f + p.z * 0.0f;
    }
    box.min += poison;
    box.max += poison;
    return box;
}

} // namespace rigscope
