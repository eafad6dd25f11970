#pragma once
// Statistics of a keyframe reduction, as plain structs (the CLI prints them, the GUI shows them).
// Bytes count what the sampler data occupies in the file: key times as 4-byte floats plus values at the
// component size of the sampler's output accessor (4 for float, 2 or 1 for normalized integers); padding
// and accessor/bufferView JSON are not counted. Each track counts its own times, even where the source file
// shares one input accessor between samplers (the export writes one per track, so bytesAfter is exact for
// the written file; bytesBefore may then exceed the source file's actual animation bytes).

#include "core/rig/character.h"

#include <cstdint>
#include <string>
#include <vector>

namespace rigscope {

struct TrackStats {
    int node = -1;        // target node index in the file
    std::string nodeName; // that node's name (may be empty)
    AnimationPath path = AnimationPath::Translation;
    Interpolation interpolation = Interpolation::Linear;
    std::uint64_t keysBefore = 0;         // keys
    std::uint64_t keysAfter = 0;          // keys
    std::uint64_t removedSameTime = 0;    // keys removed because of a neighbour at the same time
    std::uint64_t removedConstant = 0;    // keys removed inside a run of equal values
    std::uint64_t removedByTolerance = 0; // keys removed because interpolation reproduces them (lossy)
    std::uint64_t bytesBefore = 0;        // bytes (times + values)
    std::uint64_t bytesAfter = 0;         // bytes (times + values)
    // Largest difference between the curves before and after, in the path's unit (file units for
    // translation, scale factor, radians for rotation or file units when an error distance is used,
    // morph weight): 0 for lossless; measured for meep and lossy (see keyframe_optimizer.h).
    double maxError = 0.0;
};

// Sums over tracks (or clips). maxError is the largest of the parts' (mixing units when paths differ: it
// is the worst number, not a physical quantity).
struct ReductionTotals {
    std::uint64_t tracks = 0;     // tracks
    std::uint64_t keysBefore = 0; // keys
    std::uint64_t keysAfter = 0;  // keys
    std::uint64_t removedSameTime = 0;
    std::uint64_t removedConstant = 0;
    std::uint64_t removedByTolerance = 0;
    std::uint64_t bytesBefore = 0; // bytes
    std::uint64_t bytesAfter = 0;  // bytes
    double maxError = 0.0;

    void add(const TrackStats& track);
    void add(const ReductionTotals& other);
    double percentKeysSaved() const;  // percent (0..100) of keysBefore removed; 0 when there were none
    double percentBytesSaved() const; // percent (0..100) of bytesBefore saved; 0 when there were none
};

struct ClipStats {
    std::string name;
    std::vector<TrackStats> tracks; // in the clip's channel order
    ReductionTotals totals;
};

struct FileStats {
    std::vector<ClipStats> clips; // in file order
    ReductionTotals totals;
};

// Bytes of a track's sampler data: keys * 4 (float times) + keys * floatsPerKey * valueComponentBytes.
std::uint64_t trackBytes(std::uint64_t keys, std::uint64_t floatsPerKey, std::uint64_t valueComponentBytes);

} // namespace rigscope
