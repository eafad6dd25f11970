#pragma once
// The sample character's skin: one triangle mesh of tapered tubes and ellipsoids (torso, neck, head and
// nose, arms, palms, fingers, legs, feet), smooth normals, and skin weights blended across neighbouring
// joints (at most 4 per vertex, normalised to sum 1). Vertices are in the skeleton's rest pose.

#include "skeleton.h"

#include <glm/glm.hpp>
#include <glm/gtc/type_precision.hpp>

#include <cstdint>
#include <vector>

namespace sample {

struct BodyMesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::u16vec4> joints;   // indices into Skeleton::joints (= the skin's joint order)
    std::vector<glm::vec4> weights;     // sums to 1; unused slots have weight 0 and joint 0
    std::vector<std::uint32_t> indices; // triangles, counter-clockwise seen from outside
};

BodyMesh buildBodyMesh(const Skeleton& skeleton);

} // namespace sample
