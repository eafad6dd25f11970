#pragma once
// The frame rate of a clip. glTF stores key times in seconds and no frame rate, but exporters bake clips
// at one: the dominant key interval (the most common spacing of consecutive keys over all channels) gives
// it back. A clip that shows none (no channel with two keys, or no interval shared by at least
// kMinDominantShare of them, as after an irregular reduction) falls back to a default rate, and says so.

#include "core/rig/character.h"

namespace rigscope {

inline constexpr double kDefaultFrameRate = 30.0;
inline constexpr double kMinDominantShare = 0.2;

struct ClipFrameRate {
    double fps = kDefaultFrameRate; // frames per second (> 0)
    bool derived = false;           // true: from the keys; false: the fallback
    double dominantShare = 0.0;     // fraction [0, 1] of the key intervals at the dominant spacing

    // The frame shown at `seconds` (the nearest frame; 0 for times <= 0).
    int frameAt(float seconds) const;
    // The time of frame `frame`, in seconds.
    float timeOf(int frame) const;
    // The last frame of a clip of `duration` seconds (the one at or just before its end).
    int lastFrame(float duration) const;
};

// Derives the rate from the key intervals. Rates within 0.01 fps of a whole number are snapped to it (key
// times are floats: 1/30 s spacing reads as 29.9999 fps); rates outside [1, 1000] fps fall back.
ClipFrameRate deriveClipFrameRate(const Clip& clip, double fallback = kDefaultFrameRate);

} // namespace rigscope
