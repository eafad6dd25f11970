#pragma once
// Statistics of a keyframe reduction, as plain structs (the CLI prints them, the GUI shows them).
//
// Bytes. KeyframeOptimizer fills bytesBefore/bytesAfter with a per-track model (key times as 4-byte floats
// plus values at the output component size), which ignores sharing. measureExportBytes
// (core/optimize/optimized_export.h) replaces them with what is really in the files: the accessor data of
// each track's sampler input and output in the source and in the optimized file, an accessor shared by
// several tracks attributed to the FIRST track (file order: clips, then channels) that uses it, so that
// the tracks add up to the file's animation data exactly; padding and JSON are not counted. It also fills
// fileBytesBefore/fileBytesAfter, the whole files. Every GUI and CLI figure comes from these structs.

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
    // The track keeps the file's own keys because its reduced keys would cost more bytes than sharing the
    // source's time array (time_grid_sharing.h); keysAfter == keysBefore then.
    bool keptSourceKeys = false;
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
    // Whole files, in bytes: the source on disk (with its external buffers) and the optimized file as it
    // is (or will be) written; 0 until measureExportBytes fills them.
    std::uint64_t fileBytesBefore = 0;
    std::uint64_t fileBytesAfter = 0;
    // The time arrays (input accessors) the optimized file will hold; 0 until measureExportBytes.
    std::uint64_t timeAccessorsBefore = 0;
    std::uint64_t timeAccessorsAfter = 0;

    // Re-sums every clip's totals from its tracks and the file's from its clips.
    void recomputeTotals();
    double percentFileBytesSaved() const; // percent of fileBytesBefore; 0 when unknown
};

// Bytes of a track's sampler data: keys * 4 (float times) + keys * floatsPerKey * valueComponentBytes.
std::uint64_t trackBytes(std::uint64_t keys, std::uint64_t floatsPerKey, std::uint64_t valueComponentBytes);

// A track's maxError as a person reads it, with its unit: metres for translations (glTF's unit), degrees for
// rotations (or metres when the rotation tolerance was an error distance), a factor for scales, a weight for
// morph weights. E.g. "0.00123 m", "0.0573°", "0.002 (scale factor)".
std::string formatMaxError(AnimationPath path, double maxError, bool rotationAsDistance);

// The largest error per path over `tracks`, each with its unit (formatMaxError), e.g. "translation 0.00123 m,
// rotation 0.0573°": totals never mix units into one number. "0 (exact)" when no track changed its curve.
std::string describeMaxErrors(const std::vector<TrackStats>& tracks, bool rotationAsDistance);

} // namespace rigscope
