#include "core/optimize/output_quantization.h"

#include <algorithm>
#include <cmath>

namespace rigscope {

namespace {

constexpr float kShortScale = 32767.0f;
constexpr double kHalfStep = 0.5 / 32767.0;

} // namespace

bool quantizableOutput(const Channel& channel)
{
    if (channel.path == AnimationPath::Rotation)
        return true;
    if (channel.path != AnimationPath::Weights)
        return false;
    return std::all_of(channel.values.begin(), channel.values.end(), [](float v) { return v >= -1.0f && v <= 1.0f; });
}

void quantizeToShortGrid(Channel& channel)
{
    if (!quantizableOutput(channel) || channel.values.empty())
        return;
    float* values = channel.values.mutableData();
    const std::size_t n = channel.values.size();
    for (std::size_t i = 0; i < n; ++i) {
        const float c = std::clamp(std::round(values[i] * kShortScale), -kShortScale, kShortScale);
        values[i] = c / kShortScale;
    }
}

double shortGridErrorBound(AnimationPath path, int components, double errorDistance)
{
    if (path == AnimationPath::Rotation) {
        // Four components off by half a step move the quaternion by a chord of at most 2 half steps;
        // renormalising a quaternion that close to unit length changes that by far less than 1 %. The
        // rotation angle is 4 asin(chord / 2) (track_error.h).
        const double angle = 4.0 * std::asin(std::min(1.0, 1.01 * kHalfStep));
        return errorDistance > 0.0 ? 2.0 * errorDistance * std::sin(angle * 0.5) : angle;
    }
    if (path == AnimationPath::Weights)
        return std::sqrt(double(std::max(components, 1))) * kHalfStep;
    return 0.0;
}

} // namespace rigscope
