#pragma once
// Test characters for the evaluation suites: random rigs (tests/core/skinning/random_rig.h) with, on
// request, rigid meshes hung under joints and beside the character.

#include "core/rig/character.h"

#include <cstdint>

namespace rigscope::test {

// A random rig of `meshes` skinned meshes of `vertices` vertices each (12 joints, one clip).
Character evaluationCharacter(int meshes, std::uint32_t seed = 5, int vertices = 700);

// An evaluation character whose pose overflows: a vertex near the float limit under a joint scaled 10x, so
// its skinned position is infinite in every frame.
Character overflowingCharacter(std::uint32_t seed = 5);

// Adds an unskinned box of 8 corners (half-size `half`, offset `offset` in the node's space) on a new node
// under `parent` (-1: a scene root, carried by no joint). Returns the new node's index.
int addRigidBox(Character& character, int parent, const glm::vec3& offset, float half);

} // namespace rigscope::test
