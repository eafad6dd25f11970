#pragma once
// Placing points by one matrix: the bind pose of a skinned mesh (its node's rest matrix) and the rigid
// meshes joints carry (their node's world matrix each frame). Internal to core/evaluation.

#include "core/bounds/aabb.h"

#include <glm/glm.hpp>

#include <span>

namespace rigscope {

// out = matrix * (in, 1) for every point (3 floats each; out.size() == in.size()). Returns the box of the
// results, made non-finite when any result coordinate is infinite or NaN (see isFinite(Aabb)).
Aabb transformPoints(const glm::mat4& matrix, std::span<const float> in, std::span<float> out);

} // namespace rigscope
