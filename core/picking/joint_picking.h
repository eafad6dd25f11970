#pragma once
// Picking a joint under the cursor: the viewport's click-to-select, kept in core so the math is tested
// without a GL context and the UI only forwards mouse positions.

#include <glm/glm.hpp>

#include <span>

namespace rigscope {

// The index into `jointNodes` of the joint whose projected world position is nearest to `cursor`, within
// `radiusPx`; -1 when none is. `world` holds every node's world matrix (jointNodes index into it; entries
// out of range are skipped). `viewProjection` maps world to clip space; `viewport` is the size in pixels;
// `cursor` is in pixels with the origin at the top left (Qt's convention). Joints behind the camera or
// outside the depth range are never picked. Of joints at the same pixel distance the nearer one wins.
int pickJoint(std::span<const int> jointNodes, std::span<const glm::mat4> world, const glm::mat4& viewProjection,
              glm::vec2 viewport, glm::vec2 cursor, float radiusPx);

} // namespace rigscope
