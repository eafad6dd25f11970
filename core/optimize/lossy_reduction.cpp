#include "core/optimize/lossy_reduction.h"

#include "core/animation/pose.h"
#include "core/optimize/track_error.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace rigscope {

namespace {

std::size_t recordFloats(const Channel& channel)
{
    const std::size_t c = static_cast<std::size_t>(channel.components);
    return channel.interpolation == Interpolation::CubicSpline ? 3 * c : c;
}

// Fractions of an input segment checked besides its keys (see the header for why these suffice or not).
std::span<const float> interiorChecks(const Channel& channel)
{
    static constexpr float kMid[] = {0.5f};
    static constexpr float kQuarters[] = {0.25f, 0.5f, 0.75f};
    if (channel.interpolation == Interpolation::CubicSpline)
        return kQuarters;
    if (channel.interpolation == Interpolation::Linear && channel.path == AnimationPath::Rotation)
        return kMid;
    return {};
}

} // namespace

LossyReducer::LossyReducer()
{
    m_candidate.times.resize(2);
    m_segment.times.resize(2);
}

void LossyReducer::loadSegment(Channel& scratch, const Channel& source, std::size_t a, std::size_t b) const
{
    const std::size_t stride = recordFloats(source);
    float* times = scratch.times.mutableData(); // the scratch channels own their storage: no copy
    times[0] = source.times[a];
    times[1] = source.times[b];
    const float* va = source.values.data() + a * stride;
    const float* vb = source.values.data() + b * stride;
    float* values = scratch.values.mutableData();
    std::copy(va, va + stride, values);
    std::copy(vb, vb + stride, values + stride);
}

double LossyReducer::spanError(const Channel& channel, std::size_t a, std::size_t b, double tolerance,
                               double errorDistance)
{
    loadSegment(m_candidate, channel, a, b);
    const std::span<const float> fractions = interiorChecks(channel);
    double worst = 0.0;
    for (std::size_t k = a; k < b; ++k) {
        const float t0 = channel.times[k];
        const float t1 = channel.times[k + 1];
        if (k > a) {
            // At an input key the input curve is that key's value: sample the candidate there.
            loadSegment(m_segment, channel, k, k + 1);
            sampleChannel(m_segment, t0, m_sampleA.data());
            sampleChannel(m_candidate, t0, m_sampleB.data());
            worst = std::max(worst, trackValueError(channel.path, channel.components, m_sampleA.data(),
                                                    m_sampleB.data(), errorDistance));
            if (!(worst <= tolerance))
                return worst;
        } else if (!fractions.empty()) {
            loadSegment(m_segment, channel, k, k + 1);
        }
        for (const float f : fractions) {
            const float t = t0 + f * (t1 - t0);
            sampleChannel(m_segment, t, m_sampleA.data());
            sampleChannel(m_candidate, t, m_sampleB.data());
            worst = std::max(worst, trackValueError(channel.path, channel.components, m_sampleA.data(),
                                                    m_sampleB.data(), errorDistance));
            if (!(worst <= tolerance))
                return worst;
        }
    }
    return worst;
}

std::size_t LossyReducer::reduce(Channel& channel, double tolerance, double errorDistance, double& maxError)
{
    assert(tolerance >= 0.0 && std::isfinite(tolerance));
    const std::size_t stride = recordFloats(channel);
    const std::size_t n = channel.keyCount();
    assert(channel.values.size() == n * stride);
    maxError = 0.0;
    if (n <= 2)
        return 0;
    for (Channel* scratch : {&m_candidate, &m_segment}) {
        scratch->path = channel.path;
        scratch->interpolation = channel.interpolation;
        scratch->components = channel.components;
        scratch->values.resize(2 * stride);
    }
    const std::size_t c = static_cast<std::size_t>(channel.components);
    if (m_sampleA.size() < c) {
        m_sampleA.resize(c);
        m_sampleB.resize(c);
    }

    float* times = channel.times.mutableData();
    float* values = channel.values.mutableData();
    std::size_t write = 1; // key 0 stays in slot 0
    std::size_t a = 0;
    std::size_t end = 0; // the left key of the next same-time pair after a (or n-1); a span never crosses it
    while (a + 1 < n) {
        if (end <= a) {
            // Found once per piece between jumps, so the scan costs O(n) over the whole track.
            end = a + 1;
            while (end + 1 < n && times[end] != times[end + 1])
                ++end;
        }
        if (times[a] == times[a + 1])
            end = a + 1;
        std::size_t good = a + 1;
        double goodError = 0.0;
        std::size_t bad = 0;
        for (std::size_t step = 2; good < end; step *= 2) {
            const std::size_t probe = std::min(a + step, end);
            const double e = spanError(channel, a, probe, tolerance, errorDistance);
            if (!(e <= tolerance)) {
                bad = probe;
                break;
            }
            good = probe;
            goodError = e;
        }
        if (bad != 0) {
            std::size_t lo = good;
            std::size_t hi = bad;
            while (hi - lo > 1) {
                const std::size_t mid = lo + (hi - lo) / 2;
                const double e = spanError(channel, a, mid, tolerance, errorDistance);
                if (e <= tolerance) {
                    lo = mid;
                    goodError = e;
                } else {
                    hi = mid;
                }
            }
            good = lo;
        }
        maxError = std::max(maxError, goodError);
        // Slot `write` <= good holds a key that no later check reads (they read keys >= good).
        if (write != good) {
            times[write] = times[good];
            std::copy(values + good * stride, values + (good + 1) * stride, values + write * stride);
        }
        ++write;
        a = good;
    }
    channel.times.resize(write);
    channel.values.resize(write * stride);
    return n - write;
}

} // namespace rigscope
