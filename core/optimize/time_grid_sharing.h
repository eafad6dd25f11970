#pragma once
// Time-grid sharing: the byte-aware last step of KeyframeOptimizer (lossless and lossy modes).
//
// A glTF file pays for a time array once however many samplers read it. Reducing each channel on its own
// gives every channel its own time array, which can make the file LARGER than the source when the
// channels shared one input (300 channels on one input: 300 arrays of n - 1 keys instead of one of n).
// So, for every group of channels that shared one time array in the source (SharedFloats storage), this
// step chooses, by bytes, among three layouts:
//  - every channel keeps its own reduced keys;
//  - the channels use the source's time array with their source values (no error), except those whose
//    own keys cost less even when they pay for their own time array;
//  - (exact and lossy alike, LINEAR and STEP channels) the channels use the union of the group's reduced
//    key times with their source values at those times, if that keeps each within its tolerance
//    (measured by the caller's error function; lossless: the union only puts back keys that lie on the
//    curve), again except those whose own keys are cheaper.
// The layout with the fewest bytes (time arrays counted once per distinct content, values per channel)
// wins, so the animation data never exceeds the source's. Channels that change layout get new keys, and
// their TrackStats a new fileKeysAfter and maxError (what the file stores); keysAfter and the removed
// counts stay the reduction's (optimize_stats.h).

#include "core/optimize/optimize_stats.h"
#include "core/rig/character.h"

#include <functional>
#include <vector>

namespace rigscope {

struct GridMember {
    const Channel* original = nullptr; // the channel as imported (shares its times with the group)
    Channel* reduced = nullptr;        // the channel after reduction; replaced when its layout changes
    TrackStats* stats = nullptr;       // its statistics, updated to match
    int valueComponentBytes = 4;       // bytes of one value component in the written file
    double tolerance = 0.0;            // largest error allowed (0 for an exact mode)
};

// Measured error of `candidate` against `original`, in the path's unit (track_error.h).
using ChannelErrorFunction = std::function<double(const Channel& original, const Channel& candidate)>;

// Applies the choice above to every group of members whose originals share one time array. `exact`: the
// mode promises no error (the union layout is then taken without measuring, the curve being unchanged).
// `allowUnion` false limits the choice to own keys or the source's (meep: a track either has exactly
// three.js's keys or the file's own).
void shareTimeGrids(std::vector<GridMember>& members, bool exact, bool allowUnion, const ChannelErrorFunction& error);

} // namespace rigscope
