#pragma once
// The exact (non-tolerance) keyframe reduction passes over one track's flat arrays, compacting in place.
// A track is `count` keys: times[0..count) (seconds) and values[0..count * stride) where `stride` is the
// floats of one key's record: the component count for STEP/LINEAR, 3 * components for CUBICSPLINE
// (in-tangent, value, out-tangent). Both passes keep the first key and return the new key count; the
// kept keys are moved to the front of both arrays (the tail past the new count is left unspecified).
// They never allocate and run in O(count * stride).

#include "core/rig/character.h"

#include <cstddef>
#include <cstdint>

namespace rigscope {

// Keys removed by a pass, by reason.
struct ReductionCounts {
    std::size_t sameTime = 0; // keys at the same time as a neighbour (see each pass for the exact rule)
    std::size_t constant = 0; // keys whose value equals their neighbours'
};

// The seed's optimizer, exactly as three.js's KeyframeTrack.optimize() behaves: keys 0 and count-1 are
// kept; an interior key i is dropped (sameTime) when times[i] == times[i+1], or i == 1 and
// times[1] == times[0]; otherwise, unless `smooth`, it is dropped (constant) when every one of its
// `stride` floats equals the same float of BOTH original neighbours i-1 and i+1 (not the last kept key).
// Comparisons are IEEE equality (0 == -0, NaN never equal), as JavaScript's !== on Float32Array data.
// For a CUBICSPLINE track pass smooth = true and stride = 3 * components (the whole record moves);
// see keyframe_optimizer.h for how this relates to three.js's GLTFLoader tracks.
std::size_t reduceMeep(float* times, float* values, std::size_t count, std::size_t stride, bool smooth,
                       ReductionCounts& removed);

// The lossless pass: the sampled curve (core/animation/pose.h sampleChannel) is unchanged at every time:
// bitwise for STEP tracks and LINEAR translation/scale/weights; within 4 ulps for LINEAR rotations and
// CUBICSPLINE, where the sampler evaluates (1-u)q + uq (then normalises) or h00 v + h01 v between two equal
// keys and the rounding depends on where in the segment the time falls (tests/core/optimize checks both).
//  - Same-time keys: the first and last key of a run of equal times are the left and right limits of a
//    jump and are kept; keys strictly inside such a run are never sampled and are dropped (sameTime); the
//    right key of a pair is dropped (sameTime) only when its value equals the left key's (a true duplicate;
//    for CUBICSPLINE the kept key takes the dropped key's out-tangent, the only one still used).
//  - Constant runs (constant): an interior key whose value equals both original neighbours' values
//    (LINEAR), or the previous key's value (STEP: the held value does not change at that key).
//    CUBICSPLINE: only when in addition the four tangents of the two segments around it (out of i-1,
//    in and out of i, in of i+1) are all zero, the one case where the merged Hermite segment provably
//    equals the two it replaces; other cubic keys are kept (a linear-consistent key cannot be proven
//    equal in float arithmetic).
//  - The last key is kept unless it is a true duplicate of the key before it at the same time.
// One pass, rules applied with the original neighbours: a STEP key that only becomes redundant after its
// same-time partner went (the left key of a duplicate pair) is kept.
// `components` is the value width (stride = components, or 3 * components for CUBICSPLINE).
std::size_t reduceLossless(float* times, float* values, std::size_t count, std::size_t components,
                           Interpolation interpolation, ReductionCounts& removed);

} // namespace rigscope
