#include "core/animation/sample_times.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace rigscope {

std::vector<float> clipKeyTimes(const Clip& clip)
{
    std::vector<float> times;
    for (const Channel& channel : clip.channels)
        times.insert(times.end(), channel.times.begin(), channel.times.end());
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    return times;
}

std::vector<float> boundsSampleTimes(const Clip* clip)
{
    std::vector<float> times = clip ? clipKeyTimes(*clip) : std::vector<float>{};
    if (times.empty())
        times.push_back(0.0f); // a clip without keys poses the rest pose
    return times;
}

std::vector<float> nodeKeyTimes(const Clip& clip, int node)
{
    std::vector<float> times;
    for (const Channel& channel : clip.channels)
        if (channel.targetNode == node)
            times.insert(times.end(), channel.times.begin(), channel.times.end());
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    return times;
}

std::vector<float> evenSampleTimes(float duration, int count)
{
    assert(count >= 1);
    std::vector<float> times;
    times.reserve(static_cast<std::size_t>(count));
    if (count == 1) {
        times.push_back(0.0f);
        return times;
    }
    for (int i = 0; i < count; ++i)
        times.push_back(i + 1 == count ? duration : float(double(duration) * i / (count - 1)));
    return times;
}

std::vector<float> rateSampleTimes(float duration, double fps)
{
    assert(fps > 0.0);
    std::vector<float> times;
    // Frame i at i / fps, counted in integers so that rounding does not accumulate; a frame within a
    // millionth of a frame of the end is the end.
    const double frames = double(duration) * fps;
    const auto whole = static_cast<long long>(std::floor(frames + 1e-6));
    for (long long i = 0; i <= whole; ++i)
        times.push_back(float(double(i) / fps));
    if (times.back() < duration && double(duration) - double(times.back()) > 1e-6 / fps)
        times.push_back(duration);
    else
        times.back() = std::min(times.back(), duration);
    return times;
}

} // namespace rigscope
