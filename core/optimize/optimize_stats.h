#pragma once
// Statistics of a keyframe reduction, as plain structs (the CLI prints them, the GUI shows them).
//
// Keys. keysAfter, the removed* counts and percentKeysSaved are the mode's reduction rule applied to each
// track on its own, as the algorithm leaves it in memory (meep: exactly three.js's KeyframeTrack.optimize(),
// track for track). fileKeysAfter is what the written file stores for the track: the optimizer's last,
// byte-aware step (time_grid_sharing.h) may put a track back on the file's own keys, or on a time array it
// shares with other tracks, when its reduced keys would cost more bytes in the file. The two differ only
// then; both are reported in every mode.
//
// Bytes describe the written file, never the in-memory result. KeyframeOptimizer fills bytesBefore and
// bytesAfter with a per-track model of the sampler data (key times as 4-byte floats plus values at the
// output component size, for keysBefore and fileKeysAfter keys), which ignores sharing.
// measureExportBytes (core/optimize/optimized_export.h) replaces them with what is really in the files:
// the accessor data (count x element size) of each track's sampler input and output in the source and in
// the optimized file, an accessor shared by several tracks attributed to the FIRST track (file order:
// clips, then channels) that uses it, so that the tracks add up to the file's animation data exactly;
// padding and JSON are not counted. It also fills fileBytesBefore/fileBytesAfter, the sizes of the whole
// files. Every GUI and CLI figure comes from these structs.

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
    std::uint64_t keysAfter = 0;          // keys the reduction rule keeps (in memory)
    std::uint64_t fileKeysAfter = 0;      // keys the written file stores for the track
    std::uint64_t removedSameTime = 0;    // keys removed because of a neighbour at the same time
    std::uint64_t removedConstant = 0;    // keys removed inside a run of equal values
    std::uint64_t removedByTolerance = 0; // keys removed because interpolation reproduces them (lossy)
    // keysBefore - keysAfter == removedSameTime + removedConstant + removedByTolerance.
    std::uint64_t bytesBefore = 0; // bytes of the track's sampler data in the source file (times + values)
    std::uint64_t bytesAfter = 0;  // bytes of the track's sampler data in the written file (times + values)
    // Largest difference between the source curve and the curve the written file stores, in the path's
    // unit (file units for translation, scale factor, radians for rotation or file units when an error
    // distance is used, morph weight): 0 for lossless; measured for meep and lossy (keyframe_optimizer.h).
    double maxError = 0.0;
};

// Sums over tracks (or clips). maxError is the largest of the parts' (mixing units when paths differ: it
// is the worst number, not a physical quantity).
struct ReductionTotals {
    std::uint64_t tracks = 0;     // tracks
    std::uint64_t keysBefore = 0; // keys
    std::uint64_t keysAfter = 0;  // keys (TrackStats::keysAfter)
    std::uint64_t fileKeysAfter = 0; // keys (TrackStats::fileKeysAfter)
    std::uint64_t removedSameTime = 0;
    std::uint64_t removedConstant = 0;
    std::uint64_t removedByTolerance = 0;
    std::uint64_t bytesBefore = 0; // bytes in the source file (TrackStats::bytesBefore)
    std::uint64_t bytesAfter = 0;  // bytes in the written file (TrackStats::bytesAfter)
    double maxError = 0.0;

    void add(const TrackStats& track);
    void add(const ReductionTotals& other);
    double percentKeysSaved() const;  // percent (0..100) of keysBefore the rule removed (keysAfter); 0 if none
    double percentBytesSaved() const; // percent (0..100) of bytesBefore the file saves; 0 if there were none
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
    // is (or will be) written; 0 until measureExportBytes fills them. Not the sum of bytesAfter, which
    // counts animation accessor data only.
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
