#include "core/optimize/keyframe_optimizer.h"

#include "core/animation/pose.h"
#include "core/optimize/keyframe_reduction.h"
#include "core/optimize/track_error.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace rigscope {

namespace {

std::size_t recordFloats(const Channel& channel)
{
    const std::size_t c = static_cast<std::size_t>(channel.components);
    return channel.interpolation == Interpolation::CubicSpline ? 3 * c : c;
}

[[maybe_unused]] bool validTolerance(double t)
{
    return std::isfinite(t) && t >= 0.0;
}

} // namespace

const char* toString(OptimizeMode mode)
{
    switch (mode) {
    case OptimizeMode::Meep: return "meep";
    case OptimizeMode::Lossless: return "lossless";
    case OptimizeMode::Lossy: return "lossy";
    }
    return "?";
}

std::optional<OptimizeMode> parseOptimizeMode(std::string_view text)
{
    for (OptimizeMode mode : {OptimizeMode::Meep, OptimizeMode::Lossless, OptimizeMode::Lossy})
        if (text == toString(mode))
            return mode;
    return std::nullopt;
}

OptimizeTolerances OptimizeTolerances::fromLinear(double tolerance, double errorDistance)
{
    OptimizeTolerances t;
    t.translation = t.scale = t.weights = tolerance;
    t.errorDistance = errorDistance;
    t.rotation =
        errorDistance > 0.0 ? tolerance : (tolerance >= 2.0 ? std::numbers::pi : 2.0 * std::asin(tolerance / 2.0));
    return t;
}

double OptimizeTolerances::rotationFromAngle(double angleRadians, double errorDistance)
{
    return errorDistance > 0.0 ? 2.0 * errorDistance * std::sin(std::min(angleRadians, std::numbers::pi) / 2.0)
                               : angleRadians;
}

double OptimizeTolerances::forPath(AnimationPath path) const
{
    switch (path) {
    case AnimationPath::Translation: return translation;
    case AnimationPath::Rotation: return rotation;
    case AnimationPath::Scale: return scale;
    case AnimationPath::Weights: return weights;
    }
    return 0.0;
}

KeyframeOptimizer::KeyframeOptimizer(const OptimizeOptions& options) : m_options(options)
{
    const OptimizeTolerances& t = options.tolerances;
    assert(validTolerance(t.translation) && validTolerance(t.scale) && validTolerance(t.rotation) &&
           validTolerance(t.weights) && validTolerance(t.errorDistance));
    (void)t;
}

TrackStats KeyframeOptimizer::optimizeChannel(Channel& channel, int valueComponentBytes)
{
    const std::size_t stride = recordFloats(channel);
    assert(channel.components > 0 && channel.values.size() == channel.keyCount() * stride);
    TrackStats stats;
    stats.node = channel.targetNode;
    stats.path = channel.path;
    stats.interpolation = channel.interpolation;
    stats.keysBefore = channel.keyCount();

    const bool measure = m_options.mode == OptimizeMode::Meep;
    if (measure)
        m_original = channel;

    ReductionCounts removed;
    std::size_t count = 0;
    if (m_options.mode == OptimizeMode::Meep) {
        count = reduceMeep(channel.times.data(), channel.values.data(), channel.keyCount(), stride,
                           channel.interpolation == Interpolation::CubicSpline, removed);
    } else {
        count = reduceLossless(channel.times.data(), channel.values.data(), channel.keyCount(),
                               static_cast<std::size_t>(channel.components), channel.interpolation, removed);
    }
    channel.times.resize(count);
    channel.values.resize(count * stride);
    stats.removedSameTime = removed.sameTime;
    stats.removedConstant = removed.constant;

    if (m_options.mode == OptimizeMode::Lossy) {
        const OptimizeTolerances& t = m_options.tolerances;
        const double distance = channel.path == AnimationPath::Rotation ? t.errorDistance : 0.0;
        stats.removedByTolerance = m_lossy.reduce(channel, t.forPath(channel.path), distance, stats.maxError);
    }
    if (measure)
        stats.maxError = measureMaxError(m_original, channel);

    stats.keysAfter = channel.keyCount();
    const auto componentBytes = static_cast<std::uint64_t>(valueComponentBytes);
    stats.bytesBefore = trackBytes(stats.keysBefore, stride, componentBytes);
    stats.bytesAfter = trackBytes(stats.keysAfter, stride, componentBytes);
    return stats;
}

double KeyframeOptimizer::measureMaxError(const Channel& before, const Channel& after)
{
    const std::size_t n = before.keyCount();
    if (n == 0 || after.keyCount() == 0)
        return 0.0;
    const std::size_t c = static_cast<std::size_t>(before.components);
    m_sampleA.resize(c);
    m_sampleB.resize(c);
    const double distance = before.path == AnimationPath::Rotation ? m_options.tolerances.errorDistance : 0.0;
    double worst = 0.0;
    auto compareAt = [&](float t) {
        sampleChannel(before, t, m_sampleA.data());
        sampleChannel(after, t, m_sampleB.data());
        worst = std::max(worst,
                         trackValueError(before.path, before.components, m_sampleA.data(), m_sampleB.data(), distance));
    };
    std::uint32_t cursorBefore = 0;
    std::uint32_t cursorAfter = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const float t = before.times[k];
        sampleChannel(before, t, m_sampleA.data(), cursorBefore);
        sampleChannel(after, t, m_sampleB.data(), cursorAfter);
        worst = std::max(worst,
                         trackValueError(before.path, before.components, m_sampleA.data(), m_sampleB.data(), distance));
        if (k + 1 < n && before.times[k + 1] > t)
            compareAt(t + 0.5f * (before.times[k + 1] - t));
    }
    return worst;
}

ClipStats KeyframeOptimizer::optimizeClip(Clip& clip, std::span<const int> valueComponentBytes)
{
    assert(valueComponentBytes.empty() || valueComponentBytes.size() == clip.channels.size());
    ClipStats stats;
    stats.name = clip.name;
    stats.tracks.reserve(clip.channels.size());
    for (std::size_t i = 0; i < clip.channels.size(); ++i) {
        const int bytes = valueComponentBytes.empty() ? 4 : valueComponentBytes[i];
        stats.tracks.push_back(optimizeChannel(clip.channels[i], bytes));
        stats.totals.add(stats.tracks.back());
    }
    return stats;
}

FileStats KeyframeOptimizer::optimizeCharacter(Character& character,
                                               std::span<const std::vector<int>> valueComponentBytes)
{
    assert(valueComponentBytes.empty() || valueComponentBytes.size() == character.clips.size());
    FileStats stats;
    stats.clips.reserve(character.clips.size());
    for (std::size_t i = 0; i < character.clips.size(); ++i) {
        ClipStats clip = optimizeClip(character.clips[i], valueComponentBytes.empty()
                                                              ? std::span<const int>{}
                                                              : std::span<const int>(valueComponentBytes[i]));
        for (TrackStats& track : clip.tracks)
            if (track.node >= 0 && static_cast<std::size_t>(track.node) < character.nodes.size())
                track.nodeName = character.nodes[static_cast<std::size_t>(track.node)].name;
        stats.totals.add(clip.totals);
        stats.clips.push_back(std::move(clip));
    }
    return stats;
}

} // namespace rigscope
