#pragma once
// Per-frame bounds over a clip, as plain contiguous arrays for plotting: at each sample time the radius of
// the exact minimal sphere of the selected skinned meshes and the fraction of their vertices outside the
// bind-pose box, both exactly as FrameEvaluator gives them for that time.
//
// Evaluated in time order with one FrameEvaluator (so its warm starts and key cursors help); the values do
// not depend on the order beyond the last bit of a sphere's rounding (see frame_evaluator.h). The arrays
// are sized once, before the first frame; nothing allocates per frame.

#include "core/evaluation/frame_evaluator.h"

#include <span>
#include <stop_token>
#include <vector>

namespace rigscope {

struct ClipSeries {
    std::vector<float> times;           // seconds into the clip, as given
    std::vector<float> sphereRadius;    // world units (metres for glTF); +infinity for a frame that is not finite
    std::vector<float> outsideBindPose; // fraction [0, 1] of the selected vertices outside the bind-pose box
    bool finite = true;                 // false when some frame was not finite
    bool cancelled = false;             // the stop token was requested: the arrays are incomplete, discard them

    std::size_t size() const { return times.size(); }
};

// Evaluates `clip` (null: the rest pose) at every time of `times` (seconds, any order; typically
// evenSampleTimes from core/animation/sample_times.h). `stop` is checked before each frame.
ClipSeries computeClipSeries(const CharacterEvaluation& evaluation, const FrameEvaluatorOptions& frameOptions,
                             const Clip* clip, std::span<const float> times, std::stop_token stop = {});

} // namespace rigscope
