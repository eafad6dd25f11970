#pragma once
// The sample character's clips, baked at 30 fps the way DCC exporters bake them, redundancy included so
// that keyframe reduction has something to measure:
//   Walk (1.1 s loop): legs swing opposite, arms counter-swing, hips bob and sway; fingers, clavicles and
//       the forearm twist are keyed on every frame with identical values (constant runs); the foot IK
//       targets follow the ankles; the elbow poles are a STEP track.
//   Idle (3 s loop): breathing and a gentle sway; the pelvis translation is CUBICSPLINE (a key every
//       0.1 s); the head glances aside at 1.5 s through a cut (two keys 1 ms apart, different values);
//       the legs do not move (constant runs).
//   Wave (2 s): the right arm rises and waves with forearm twist; the right fingers open and close on a
//       STEP track.
// glTF requires strictly increasing key times, so "duplicate" keys are written the way exporters write
// a doubled frame: a second key 1 ms after a frame key, with the same value (a held key a reducer may
// drop). Every channel also gets its own copy of its time accessor, as many exporters do.

#include "skeleton.h"

#include <string>
#include <vector>

namespace sample {

enum class TrackPath { Translation, Rotation };
enum class TrackInterpolation { Step, Linear, CubicSpline };

struct Track {
    int joint = -1;
    TrackPath path = TrackPath::Rotation;
    TrackInterpolation interpolation = TrackInterpolation::Linear;
    std::vector<float> times; // seconds, strictly increasing
    // Rotations x, y, z, w; translations x, y, z. CUBICSPLINE: in-tangent, value, out-tangent per key.
    std::vector<float> values;
};

struct ClipData {
    std::string name;
    std::vector<Track> tracks;
};

constexpr int kFramesPerSecond = 30;
// The gap between a frame key and the extra key written right after it (a doubled frame or a cut).
constexpr float kSubFrameGap = 0.001f;

std::vector<ClipData> buildClips(const Skeleton& skeleton);

} // namespace sample
