#include "core/animation/clip_frame_rate.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace rigscope {

int ClipFrameRate::frameAt(float seconds) const
{
    if (!(seconds > 0.0f))
        return 0;
    return int(std::lround(double(seconds) * fps));
}

float ClipFrameRate::timeOf(int frame) const
{
    return float(double(std::max(frame, 0)) / fps);
}

int ClipFrameRate::lastFrame(float duration) const
{
    if (!(duration > 0.0f))
        return 0;
    // A frame within a thousandth of a frame of the end is the end (float key times).
    return int(std::floor(double(duration) * fps + 1e-3));
}

ClipFrameRate deriveClipFrameRate(const Clip& clip, double fallback)
{
    ClipFrameRate result;
    result.fps = fallback;
    // Intervals bucketed at 0.01 fps of the rate they imply; a bucket and its two neighbours count
    // together, so float noise that straddles a bucket edge still adds up.
    std::map<long long, std::pair<std::size_t, double>> buckets; // bucket -> (count, sum of intervals)
    std::size_t intervals = 0;
    for (const Channel& channel : clip.channels) {
        for (std::size_t k = 1; k < channel.times.size(); ++k) {
            const double dt = double(channel.times[k]) - double(channel.times[k - 1]);
            if (!(dt > 1e-6) || !std::isfinite(dt))
                continue;
            auto& bucket = buckets[std::llround(100.0 / dt)];
            ++bucket.first;
            bucket.second += dt;
            ++intervals;
        }
    }
    if (intervals == 0)
        return result;
    std::size_t bestCount = 0;
    double bestSum = 0.0;
    for (const auto& [key, value] : buckets) {
        std::size_t count = value.first;
        double sum = value.second;
        for (const long long neighbour : {key - 1, key + 1}) {
            const auto it = buckets.find(neighbour);
            if (it != buckets.end())
                count += it->second.first, sum += it->second.second;
        }
        if (count > bestCount)
            bestCount = count, bestSum = sum;
    }
    result.dominantShare = double(bestCount) / double(intervals);
    double fps = double(bestCount) / bestSum;
    if (std::abs(fps - std::round(fps)) < 0.01)
        fps = std::round(fps);
    if (result.dominantShare < kMinDominantShare || fps < 1.0 || fps > 1000.0)
        return result;
    result.fps = fps;
    result.derived = true;
    return result;
}

} // namespace rigscope
