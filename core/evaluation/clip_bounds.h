#pragma once
// Clip bounds: one box and one exact minimal sphere that hold every vertex at every sampled time of a
// clip, for the selected skinned meshes and for the whole character, with each frame's own bounds.
//
// Exact without skinning frames twice in the common case. Each frame is skinned once (in parallel over
// frames); besides its own bounds it keeps its sphere's support points and a small "shell": the points
// farther than rho_f from its own sphere's centre c_f (at most a few thousand), every other point being
// provably within rho_f of c_f. The clip sphere C = (c, R) starts as the exact minimal sphere of all the
// frames' support points. A frame is certified without its points when its own sphere is inside C, or
// when its shell points are inside C and |c - c_f| + rho_f <= R. Shell points outside C join the working
// set (C is solved again, in rounds, until none is outside); only a frame that neither test certifies is
// skinned again and its points outside C absorbed (then every frame is checked again against the grown
// sphere), so the result is the exact minimal sphere of the union of the sampled frames' vertices, as a
// brute force over all of them would give (tests compare both).
//
// Deterministic for any thread count: frames are evaluated in fixed blocks of consecutive samples, each
// block starting its spheres cold, so no result depends on which thread ran which block.

#include "core/evaluation/frame_evaluator.h"

#include <span>
#include <stop_token>
#include <vector>

namespace rigscope {

struct ClipBoundsOptions {
    int threads = 0;      // worker threads; 0: one per hardware thread
    std::stop_token stop; // checked between frames: once requested, the result is returned cancelled
    // Shell points kept per frame; 0: automatic (up to 2,048, less over very many frames). Smaller shells
    // certify fewer frames, which are then skinned again: the result is the same, only slower (tests use
    // it to exercise that path).
    int shellPointsPerFrame = 0;
};

struct ClipBounds {
    std::vector<FrameBounds> frames; // one per sample time, in the order given
    Aabb box;                        // union of the frames' boxes (selected skinned meshes), world units
    Sphere sphere;                   // minimal sphere of every selected vertex at every sampled time
    BoundsPair character;            // the same for the whole character (skinned and attached rigid meshes)
    bool finite = true;              // false when some frame was not finite (then the spheres are unbounded)
    int reskinnedFrames = 0;         // frames skinned a second time to certify the spheres (statistics)
    int threads = 1;                 // worker threads used
    bool cancelled = false;          // options.stop was requested: the other fields are incomplete, discard them
};

// Evaluates `times` of `clip` (null: the rest pose, one frame per time) and the clip bounds. A stop request
// ends the work within a frame per thread and gives a result with `cancelled` set.
ClipBounds computeClipBounds(const CharacterEvaluation& evaluation, const FrameEvaluatorOptions& frameOptions,
                             const Clip* clip, std::span<const float> times, const ClipBoundsOptions& options = {});

} // namespace rigscope
