#include "core/optimize/keyframe_optimizer.h"

#include "core/animation/pose.h"
#include "core/optimize/keyframe_reduction.h"
#include "core/optimize/output_quantization.h"
#include "core/optimize/time_grid_sharing.h"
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

    // The passes compact in place, so they run on m_work, whose storage this optimizer owns and reuses:
    // the channel's arrays may be shared with other channels (one sampler input), and are only replaced,
    // by exactly-sized new arrays, when keys were removed. An unreduced channel keeps sharing.
    const std::size_t n = channel.keyCount();
    m_work.path = channel.path;
    m_work.interpolation = channel.interpolation;
    m_work.components = channel.components;
    m_work.times.resize(n);
    m_work.values.resize(n * stride);
    std::copy(channel.times.begin(), channel.times.end(), m_work.times.mutableData());
    std::copy(channel.values.begin(), channel.values.end(), m_work.values.mutableData());

    ReductionCounts removed;
    std::size_t count = 0;
    if (m_options.mode == OptimizeMode::Meep) {
        count = reduceMeep(m_work.times.mutableData(), m_work.values.mutableData(), n, stride,
                           channel.interpolation == Interpolation::CubicSpline, removed);
    } else {
        count = reduceLossless(m_work.times.mutableData(), m_work.values.mutableData(), n,
                               static_cast<std::size_t>(channel.components), channel.interpolation, removed);
    }
    m_work.times.resize(count);
    m_work.values.resize(count * stride);
    stats.removedSameTime = removed.sameTime;
    stats.removedConstant = removed.constant;

    if (m_options.mode == OptimizeMode::Lossy) {
        const OptimizeTolerances& t = m_options.tolerances;
        const double distance = channel.path == AnimationPath::Rotation ? t.errorDistance : 0.0;
        stats.removedByTolerance = m_lossy.reduce(m_work, spanTolerance(channel), distance, stats.maxError);
    }
    if (m_options.mode == OptimizeMode::Meep)
        stats.maxError = measureMaxError(channel, m_work);
    if (m_work.keyCount() != n) {
        channel.times = std::vector<float>(m_work.times.begin(), m_work.times.end());
        channel.values = std::vector<float>(m_work.values.begin(), m_work.values.end());
    }

    stats.keysAfter = stats.fileKeysAfter = channel.keyCount();
    const auto componentBytes = static_cast<std::uint64_t>(valueComponentBytes);
    stats.bytesBefore = trackBytes(stats.keysBefore, stride, componentBytes);
    stats.bytesAfter = trackBytes(stats.fileKeysAfter, stride, componentBytes);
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

double KeyframeOptimizer::spanTolerance(const Channel& channel) const
{
    const OptimizeTolerances& t = m_options.tolerances;
    if (!m_options.quantize || !quantizableOutput(channel))
        return t.forPath(channel.path);
    const double distance = channel.path == AnimationPath::Rotation ? t.errorDistance : 0.0;
    return std::max(0.0, t.forPath(channel.path) - shortGridErrorBound(channel.path, channel.components, distance));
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
    const std::vector<Clip> original = character.clips; // shares every key array: no copy of the data
    FileStats stats;
    stats.clips.reserve(character.clips.size());
    for (std::size_t i = 0; i < character.clips.size(); ++i) {
        ClipStats clip = optimizeClip(character.clips[i], valueComponentBytes.empty()
                                                              ? std::span<const int>{}
                                                              : std::span<const int>(valueComponentBytes[i]));
        for (TrackStats& track : clip.tracks)
            if (track.node >= 0 && static_cast<std::size_t>(track.node) < character.nodes.size())
                track.nodeName = character.nodes[static_cast<std::size_t>(track.node)].name;
        stats.clips.push_back(std::move(clip));
    }
    auto componentBytes = [&](std::size_t c, std::size_t i) {
        return valueComponentBytes.empty() ? 4 : valueComponentBytes[c][i];
    };
    auto forEachChannel = [&](const auto& visit) {
        for (std::size_t c = 0; c < character.clips.size(); ++c)
            for (std::size_t i = 0; i < character.clips[c].channels.size(); ++i)
                visit(original[c].channels[i], character.clips[c].channels[i], stats.clips[c].tracks[i],
                      componentBytes(c, i));
    };
    {
        std::vector<GridMember> members;
        forEachChannel([&](const Channel& before, Channel& after, TrackStats& track, int bytes) {
            const double tolerance = m_options.mode == OptimizeMode::Lossy ? spanTolerance(before) : 0.0;
            members.push_back({&before, &after, &track, bytes, tolerance});
        });
        shareTimeGrids(members, m_options.mode != OptimizeMode::Lossy, m_options.mode != OptimizeMode::Meep,
                       [this](const Channel& a, const Channel& b) { return measureMaxError(a, b); });
    }
    forEachChannel([&](const Channel& before, Channel& after, TrackStats& track, int bytes) {
        if (m_options.quantize && quantizableOutput(after)) {
            quantizeToShortGrid(after);
            track.maxError = measureMaxError(before, after);
        }
        const std::uint64_t stride = recordFloats(after);
        track.bytesAfter = trackBytes(track.fileKeysAfter, stride, static_cast<std::uint64_t>(bytes));
    });
    stats.recomputeTotals();
    return stats;
}

} // namespace rigscope
