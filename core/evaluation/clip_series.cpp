#include "core/evaluation/clip_series.h"

#include <limits>

namespace rigscope {

ClipSeries computeClipSeries(const CharacterEvaluation& evaluation, const FrameEvaluatorOptions& frameOptions,
                             const Clip* clip, std::span<const float> times, std::stop_token stop)
{
    ClipSeries series;
    series.times.assign(times.begin(), times.end());
    series.sphereRadius.assign(times.size(), 0.0f);
    series.outsideBindPose.assign(times.size(), 0.0f);
    if (times.empty())
        return series;
    FrameEvaluator evaluator(evaluation, frameOptions);
    PosedFrame frame = evaluator.makeFrame();
    for (std::size_t i = 0; i < times.size(); ++i) {
        if (stop.stop_requested()) {
            series.cancelled = true;
            return series;
        }
        const FrameBounds& bounds = evaluator.evaluate(clip, times[i], frame);
        // An empty selection has no sphere: radius 0, as the readout says "no skinned mesh".
        series.sphereRadius[i] = !bounds.finite            ? std::numeric_limits<float>::infinity()
                                 : bounds.sphere.isEmpty() ? 0.0f
                                                           : bounds.sphere.radius;
        series.outsideBindPose[i] = bounds.outsideBindPose;
        series.finite = series.finite && bounds.finite;
    }
    return series;
}

} // namespace rigscope
