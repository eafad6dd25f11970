#include "core/optimize/optimize_stats.h"

#include <algorithm>
#include <cstdio>
#include <numbers>

namespace rigscope {

namespace {

// TrackStats and ReductionTotals name their counts alike; only the track count differs.
template <typename Counts> void addCounts(ReductionTotals& totals, const Counts& counts)
{
    totals.keysBefore += counts.keysBefore;
    totals.keysAfter += counts.keysAfter;
    totals.fileKeysAfter += counts.fileKeysAfter;
    totals.removedSameTime += counts.removedSameTime;
    totals.removedConstant += counts.removedConstant;
    totals.removedByTolerance += counts.removedByTolerance;
    totals.bytesBefore += counts.bytesBefore;
    totals.bytesAfter += counts.bytesAfter;
    totals.maxError = std::max(totals.maxError, counts.maxError);
}

} // namespace

void ReductionTotals::add(const TrackStats& track)
{
    ++tracks;
    addCounts(*this, track);
}

void ReductionTotals::add(const ReductionTotals& other)
{
    tracks += other.tracks;
    addCounts(*this, other);
}

double ReductionTotals::percentKeysSaved() const
{
    return keysBefore == 0 ? 0.0 : 100.0 * double(keysBefore - keysAfter) / double(keysBefore);
}

double ReductionTotals::percentBytesSaved() const
{
    return bytesBefore == 0 ? 0.0 : 100.0 * (double(bytesBefore) - double(bytesAfter)) / double(bytesBefore);
}

void FileStats::recomputeTotals()
{
    totals = {};
    for (ClipStats& clip : clips) {
        clip.totals = {};
        for (const TrackStats& track : clip.tracks)
            clip.totals.add(track);
        totals.add(clip.totals);
    }
}

double FileStats::percentFileBytesSaved() const
{
    if (fileBytesBefore == 0)
        return 0.0;
    return 100.0 * (double(fileBytesBefore) - double(fileBytesAfter)) / double(fileBytesBefore);
}

std::uint64_t trackBytes(std::uint64_t keys, std::uint64_t floatsPerKey, std::uint64_t valueComponentBytes)
{
    return keys * 4 + keys * floatsPerKey * valueComponentBytes;
}

std::string formatMaxError(AnimationPath path, double maxError, bool rotationAsDistance)
{
    const auto number = [](double value) {
        char text[32];
        std::snprintf(text, sizeof text, "%.3g", value);
        return std::string(text);
    };
    switch (path) {
    case AnimationPath::Translation: return number(maxError) + " m";
    case AnimationPath::Rotation:
        return rotationAsDistance ? number(maxError) + " m" : number(maxError * 180.0 / std::numbers::pi) + "\u00b0";
    case AnimationPath::Scale: return number(maxError) + " (scale factor)";
    case AnimationPath::Weights: return number(maxError) + " (weight)";
    }
    return number(maxError);
}

std::string describeMaxErrors(const std::vector<TrackStats>& tracks, bool rotationAsDistance)
{
    constexpr AnimationPath kPaths[] = {AnimationPath::Translation, AnimationPath::Rotation, AnimationPath::Scale,
                                        AnimationPath::Weights};
    std::string text;
    for (AnimationPath path : kPaths) {
        double worst = -1.0;
        for (const TrackStats& track : tracks)
            if (track.path == path)
                worst = std::max(worst, track.maxError);
        if (worst <= 0.0)
            continue; // absent, or reproduced exactly
        text += (text.empty() ? "" : ", ") + std::string(toString(path)) + " " +
                formatMaxError(path, worst, rotationAsDistance);
    }
    return text.empty() ? "0 (exact)" : text;
}

} // namespace rigscope
