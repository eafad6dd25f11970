#pragma once
// KeyframeOptimizer: removes redundant keys from a character's clips, in place, and reports what it did.
//
// Modes (keyframe_reduction.h and lossy_reduction.h state the exact rules):
//  - Meep: the seed's optimizer, the rule three.js's KeyframeTrack.optimize() applies. It treats a
//    CUBICSPLINE track as "smooth" (no value test: only same-time keys go) and moves whole
//    [in, value, out] records. Note: three.js's own GLTFLoader gives CUBICSPLINE tracks a custom
//    interpolant, so there getInterpolation() is not "smooth" and optimize() compares whole records
//    (value size = values.length / times.length = 3 * components); we follow the rule (smooth =
//    CUBICSPLINE), which only differs on cubic tracks whose records repeat exactly.
//    Meep is not lossless: dropping the earlier of two same-time keys turns a jump into a ramp.
//  - Lossless: the sampled curve is unchanged at every time (see keyframe_reduction.h).
//  - Lossy: lossless first, then every key that interpolation reproduces within the path's tolerance.
//
// maxError (TrackStats): Lossless reports 0 (by construction, tested by sampling). Lossy reports the
// largest error its checks measured on the kept spans. Meep measures it afterwards by sampling both
// curves at every original key time and segment midpoint.
//
// Caller mistakes (asserted): channels whose values do not match their keys, negative or NaN tolerances.

#include "core/optimize/lossy_reduction.h"
#include "core/optimize/optimize_stats.h"
#include "core/rig/character.h"

#include <optional>
#include <span>
#include <string_view>

namespace rigscope {

enum class OptimizeMode : std::uint8_t { Meep, Lossless, Lossy };

const char* toString(OptimizeMode mode); // "meep", "lossless", "lossy"
std::optional<OptimizeMode> parseOptimizeMode(std::string_view text);

// Lossy tolerances, per path. All must be finite and >= 0.
struct OptimizeTolerances {
    double translation = 1e-4; // file units (metres)
    double scale = 1e-4;       // scale factor
    // Radians when errorDistance == 0; otherwise file units of displacement at errorDistance.
    double rotation = 1e-4;
    double weights = 1e-4;      // morph target weight
    double errorDistance = 0.0; // file units; > 0 measures rotation error as the chord 2 d sin(angle / 2)

    // The documented derivation of a single "--tolerance T": T for translation, scale and weights; for
    // rotation T itself when errorDistance > 0 (a displacement), else the angle whose chord at unit
    // distance is T, 2 asin(T / 2) radians (pi for T >= 2).
    static OptimizeTolerances fromLinear(double tolerance, double errorDistance = 0.0);
    // A rotation tolerance given as an angle (radians), in the unit `rotation` uses for this errorDistance.
    static double rotationFromAngle(double angleRadians, double errorDistance);

    double forPath(AnimationPath path) const;
};

struct OptimizeOptions {
    OptimizeMode mode = OptimizeMode::Lossless;
    OptimizeTolerances tolerances; // used by Lossy only
    // Round rotation and [-1, 1] weight outputs to normalized SHORT (output_quantization.h), so that the
    // character holds what an export with ExportSettings::quantize writes. Lossy budgets the rounding
    // (its span tolerance is lowered by shortGridErrorBound); maxError is then measured on the rounded
    // curve against the input, in every mode. optimizeCharacter only.
    bool quantize = false;
};

class KeyframeOptimizer {
public:
    explicit KeyframeOptimizer(const OptimizeOptions& options);

    const OptimizeOptions& options() const { return m_options; }

    // Reduces one channel in place. valueComponentBytes: the size of one value component in the file
    // (4 for float; 1 or 2 for normalized integer outputs), for the byte statistics only.
    TrackStats optimizeChannel(Channel& channel, int valueComponentBytes = 4);

    // Every channel of the clip. valueComponentBytes: one entry per channel, or empty for all floats.
    // Node names are left empty (a clip does not know its character).
    ClipStats optimizeClip(Clip& clip, std::span<const int> valueComponentBytes = {});

    // Every clip of the character, with node names filled in. valueComponentBytes[clip][channel], or empty.
    // Then the byte-aware time-grid sharing (time_grid_sharing.h) over the channels that shared a time
    // array on import, and the rounding of options().quantize. The character then holds what the file
    // will store: in meep mode each track either exactly three.js's keys or, when those would cost more
    // bytes than sharing, the file's own. TrackStats::keysAfter stays the rule's result either way;
    // fileKeysAfter is the character's (optimize_stats.h).
    FileStats optimizeCharacter(Character& character, std::span<const std::vector<int>> valueComponentBytes = {});

private:
    double measureMaxError(const Channel& before, const Channel& after);
    double spanTolerance(const Channel& channel) const;

    OptimizeOptions m_options;
    LossyReducer m_lossy;
    Channel m_work; // the channel being reduced (storage owned and reused from channel to channel)
    std::vector<float> m_sampleA;
    std::vector<float> m_sampleB;
};

} // namespace rigscope
