#pragma once
// Which times of a clip to evaluate: its key times, evenly spaced samples, or a frame rate. Seconds.

#include "core/rig/character.h"

#include <vector>

namespace rigscope {

// Every key time of every channel of the clip, sorted, duplicates removed.
std::vector<float> clipKeyTimes(const Clip& clip);
// The times `rigscope-cli bounds` samples when no time option is given (and the GUI's clip bounds): the
// clip's key times, or time 0 when it has no keys or there is no clip (the rest pose).
std::vector<float> boundsSampleTimes(const Clip* clip);

// The key times of the clip's channels that target node `node` (its translation, rotation, scale), sorted,
// duplicates removed; empty when none does.
std::vector<float> nodeKeyTimes(const Clip& clip, int node);
// `count` times evenly spaced from 0 to `duration` inclusive (one sample: time 0). count >= 1.
std::vector<float> evenSampleTimes(float duration, int count);
// 0, 1/fps, 2/fps, ... up to `duration`, and `duration` itself when the rate does not land on it. fps > 0.
std::vector<float> rateSampleTimes(float duration, double fps);

} // namespace rigscope
