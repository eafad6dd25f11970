#include "core/optimize/optimize_stats.h"

#include <algorithm>

namespace rigscope {

void ReductionTotals::add(const TrackStats& track)
{
    ++tracks;
    keysBefore += track.keysBefore;
    keysAfter += track.keysAfter;
    removedSameTime += track.removedSameTime;
    removedConstant += track.removedConstant;
    removedByTolerance += track.removedByTolerance;
    bytesBefore += track.bytesBefore;
    bytesAfter += track.bytesAfter;
    maxError = std::max(maxError, track.maxError);
}

void ReductionTotals::add(const ReductionTotals& other)
{
    tracks += other.tracks;
    keysBefore += other.keysBefore;
    keysAfter += other.keysAfter;
    removedSameTime += other.removedSameTime;
    removedConstant += other.removedConstant;
    removedByTolerance += other.removedByTolerance;
    bytesBefore += other.bytesBefore;
    bytesAfter += other.bytesAfter;
    maxError = std::max(maxError, other.maxError);
}

double ReductionTotals::percentKeysSaved() const
{
    return keysBefore == 0 ? 0.0 : 100.0 * double(keysBefore - keysAfter) / double(keysBefore);
}

double ReductionTotals::percentBytesSaved() const
{
    return bytesBefore == 0 ? 0.0 : 100.0 * double(bytesBefore - bytesAfter) / double(bytesBefore);
}

std::uint64_t trackBytes(std::uint64_t keys, std::uint64_t floatsPerKey, std::uint64_t valueComponentBytes)
{
    return keys * 4 + keys * floatsPerKey * valueComponentBytes;
}

} // namespace rigscope
