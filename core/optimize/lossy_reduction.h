#pragma once
// Tolerance-based keyframe removal for one track (the `lossy` mode's last pass).
//
// Contract: on return, the channel's curve differs from the curve it had on entry by at most `tolerance`
// (in the path's unit, see track_error.h) at every time the check looks at: every key of the input and,
// for LINEAR rotations and CUBICSPLINE tracks, points inside every input segment (the midpoint; for
// CUBICSPLINE the quarter points too). For LINEAR translation/scale/weights and STEP tracks those key checks
// are exact bounds: the difference of two piecewise-linear (or piecewise-constant) curves peaks at a key.
// The error is always measured against the input curve, never against the last kept key (unlike a greedy
// pass that compares each key with the last kept one and lets errors accumulate).
//
// Algorithm: from each kept key a, the span end b is pushed as far as possible by exponential probing
// (a+2, a+4, ...) then binary search between the last feasible and the first infeasible probe, each probe
// checked in O(b - a) against the input keys of the span. Total O(n log n) per track. Jumps (two keys at
// the same time) are kept and never spanned. Curves are evaluated with sampleChannel on two-key scratch
// channels, so the check interpolates exactly as playback does.
//
// Run it after the lossless pass (it assumes no constant/duplicate cleanup is needed, but is correct
// without it). The channel must be valid (values match keys); tolerance >= 0 and finite.

#include "core/rig/character.h"

#include <cstddef>
#include <vector>

namespace rigscope {

class LossyReducer {
public:
    LossyReducer();

    // Removes keys of `channel` in place (times/values shrink). Returns the number of keys removed and
    // sets maxError to the largest error found over the kept spans (0 when nothing was removed).
    std::size_t reduce(Channel& channel, double tolerance, double errorDistance, double& maxError);

private:
    void loadSegment(Channel& scratch, const Channel& source, std::size_t a, std::size_t b) const;
    // Largest error of replacing keys (a, b) by the single segment a..b, or a value > tolerance as soon as
    // one check exceeds it.
    double spanError(const Channel& channel, std::size_t a, std::size_t b, double tolerance, double errorDistance);

    Channel m_candidate;          // keys a and b
    Channel m_segment;            // keys k and k+1 of the input
    std::vector<float> m_sampleA; // one sampled value each (components floats)
    std::vector<float> m_sampleB;
};

} // namespace rigscope
