#include "core/picking/joint_picking.h"

#include <cmath>
#include <cstddef>

namespace rigscope {

int pickJoint(std::span<const int> jointNodes, std::span<const glm::mat4> world, const glm::mat4& viewProjection,
              glm::vec2 viewport, glm::vec2 cursor, float radiusPx)
{
    if (!(radiusPx > 0.0f) || !(viewport.x > 0.0f) || !(viewport.y > 0.0f))
        return -1;
    int best = -1;
    float bestDistance2 = radiusPx * radiusPx;
    float bestDepth = 0.0f;
    for (std::size_t j = 0; j < jointNodes.size(); ++j) {
        const int node = jointNodes[j];
        if (node < 0 || std::size_t(node) >= world.size())
            continue;
        const glm::vec4 clip = viewProjection * glm::vec4(glm::vec3(world[std::size_t(node)][3]), 1.0f);
        // w <= 0 is behind the eye; |z| > w is in front of the near plane or past the far plane.
        if (!(clip.w > 0.0f) || std::abs(clip.z) > clip.w)
            continue;
        const glm::vec3 ndc = glm::vec3(clip) / clip.w;
        // NDC y points up, pixel y down.
        const glm::vec2 pixel((ndc.x * 0.5f + 0.5f) * viewport.x, (0.5f - ndc.y * 0.5f) * viewport.y);
        const glm::vec2 d = pixel - cursor;
        const float distance2 = glm::dot(d, d);
        // Exactly on the radius counts as inside; at equal distance the nearer joint wins.
        if (distance2 < bestDistance2 || (distance2 == bestDistance2 && (best < 0 || ndc.z < bestDepth))) {
            best = int(j);
            bestDistance2 = distance2;
            bestDepth = ndc.z;
        }
    }
    return best;
}

} // namespace rigscope
