#pragma once
// Quantised sampler outputs (`--quantize`): glTF 2.0 core (3.11, animation samplers) allows rotation and
// morph-weight outputs as normalized BYTE/SHORT (times, translations and scales stay float). RigScope writes
// normalized SHORT, decoded as max(c / 32767, -1). The optimizer rounds the kept values to that grid
// (quantizeToShortGrid) so the character holds exactly what the file will, and its measured error includes
// the rounding; the exporter then encodes them exactly. One rule decides which channels qualify, for both.

#include "core/rig/character.h"

namespace rigscope {

// Rotation, or weights whose values all lie in [-1, 1] (a normalized SHORT cannot hold more).
bool quantizableOutput(const Channel& channel);

// Rounds every value to the nearest c / 32767 (c in [-32767, 32767]). No-op unless quantizableOutput.
void quantizeToShortGrid(Channel& channel);

// Largest error rounding to the SHORT grid can add, in the path's unit (see track_error.h): for a rotation,
// the angle (radians; or the chord at errorDistance when > 0) between a unit quaternion and one whose four
// components each moved by at most half a step; for weights, the length of a half step on every component.
double shortGridErrorBound(AnimationPath path, int components, double errorDistance);

} // namespace rigscope
