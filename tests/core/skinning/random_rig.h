#pragma once
// Random rigged characters built directly as rig models (no file involved), for the skinning and bounds
// suites and benchmarks: a joint tree with random non-uniform TRS, one or more skinned primitives with
// random positions, normals and 1-4 influences per vertex (zero weights in random slots), and a clip
// that rotates and moves the joints. Deterministic for a given seed.

#include "core/rig/character.h"

#include <cstdint>

namespace rigscope::test {

struct RandomRigOptions {
    std::uint32_t seed = 1;
    int vertexCount = 1000; // per primitive
    int jointCount = 20;
    int primitiveCount = 1;
    int meshCount = 1; // skinned mesh nodes, all sharing the skin
    bool withNormals = true;
    bool withClip = true;
    int keyCount = 5; // keys per channel of the clip, over 1 second
};

Character makeRandomCharacter(const RandomRigOptions& options);

} // namespace rigscope::test
