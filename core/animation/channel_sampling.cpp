#include "core/animation/pose.h"

#include <algorithm>
#include <cstring>
#include <cassert>
#include <cmath>

namespace rigscope {

namespace {

// Below this angle between two keys slerp's sin(theta) denominator loses precision; the spec's
// reference implementation switches to a normalised lerp there too.
constexpr float kSlerpParallelDot = 0.9995f;

bool valuesMatchKeys(const Channel& channel)
{
    const std::size_t perKey =
        static_cast<std::size_t>(channel.components) * (channel.interpolation == Interpolation::CubicSpline ? 3u : 1u);
    return channel.components > 0 && channel.values.size() == channel.keyCount() * perKey;
}

// Offset of key k's value element in `values` (CUBICSPLINE stores in-tangent, value, out-tangent).
std::size_t valueOffset(const Channel& channel, std::size_t key)
{
    const std::size_t c = static_cast<std::size_t>(channel.components);
    return channel.interpolation == Interpolation::CubicSpline ? (key * 3 + 1) * c : key * c;
}

// A rotation channel of the wrong width is a caller mistake; it is sampled like any vector, unnormalised.
bool isQuaternionChannel(const Channel& channel)
{
    return channel.path == AnimationPath::Rotation && channel.components == 4;
}

void normalizeQuaternion(float* q)
{
    const float length = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!(length > 0.0f) || !std::isfinite(length)) {
        // A zero or non-finite key cannot be a rotation; identity is the only neutral answer.
        q[0] = q[1] = q[2] = 0.0f;
        q[3] = 1.0f;
        return;
    }
    for (int i = 0; i < 4; ++i)
        q[i] /= length;
}

void copyKeyValue(const Channel& channel, std::size_t key, float* out)
{
    const float* v = channel.values.data() + valueOffset(channel, key);
    std::copy(v, v + channel.components, out);
    if (isQuaternionChannel(channel))
        normalizeQuaternion(out);
}

void slerp(const float* a, const float* b, float u, float* out)
{
    // Between two identical keys the rotation is that key at every u. Returning it exactly (rather than
    // a rounded weighted sum) keeps a constant segment bit-identical however it was split or merged,
    // which is what makes lossless keyframe reduction provably lossless.
    if (std::memcmp(a, b, 4 * sizeof(float)) == 0) {
        std::copy(a, a + 4, out);
        normalizeQuaternion(out);
        return;
    }
    float dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    // q and -q are the same rotation; going through the nearer one takes the shortest arc.
    const float sign = dot < 0.0f ? -1.0f : 1.0f;
    dot *= sign;
    float wa = 1.0f - u;
    float wb = u;
    if (dot < kSlerpParallelDot) {
        const float theta = std::acos(dot);
        const float sinTheta = std::sin(theta);
        wa = std::sin((1.0f - u) * theta) / sinTheta;
        wb = std::sin(u * theta) / sinTheta;
    }
    for (int i = 0; i < 4; ++i)
        out[i] = wa * a[i] + sign * wb * b[i];
    normalizeQuaternion(out);
}

// Interpolates between keys k and k+1; times[k] <= time < times[k+1].
void interpolate(const Channel& channel, std::size_t k, float time, float* out)
{
    const std::size_t c = static_cast<std::size_t>(channel.components);
    const float t0 = channel.times[k];
    const float td = channel.times[k + 1] - t0;
    const float u = (time - t0) / td;

    switch (channel.interpolation) {
    case Interpolation::Step: copyKeyValue(channel, k, out); return;
    case Interpolation::Linear: {
        const float* a = channel.values.data() + k * c;
        const float* b = a + c;
        if (isQuaternionChannel(channel)) {
            slerp(a, b, u, out);
            return;
        }
        for (std::size_t i = 0; i < c; ++i)
            out[i] = a[i] + u * (b[i] - a[i]);
        return;
    }
    case Interpolation::CubicSpline: {
        // Key k: [in-tangent a_k, value v_k, out-tangent b_k], each c floats.
        const float* v0 = channel.values.data() + (k * 3 + 1) * c;
        const float* b0 = v0 + c;
        const float* a1 = channel.values.data() + (k + 1) * 3 * c;
        const float* v1 = a1 + c;
        const float u2 = u * u;
        const float u3 = u2 * u;
        const float h00 = 2.0f * u3 - 3.0f * u2 + 1.0f;
        const float h10 = u3 - 2.0f * u2 + u;
        const float h01 = -2.0f * u3 + 3.0f * u2;
        const float h11 = u3 - u2;
        // A flat segment (equal values, zero tangents) is that value exactly, for the same reason as in slerp.
        bool flat = std::equal(v0, v0 + c, v1);
        for (std::size_t i = 0; flat && i < c; ++i)
            flat = b0[i] == 0.0f && a1[i] == 0.0f;
        if (flat) {
            std::copy(v0, v0 + c, out);
            if (isQuaternionChannel(channel))
                normalizeQuaternion(out);
            return;
        }
        // The file's tangents are per second; Hermite on the unit interval wants them per interval.
        for (std::size_t i = 0; i < c; ++i)
            out[i] = h00 * v0[i] + h10 * td * b0[i] + h01 * v1[i] + h11 * td * a1[i];
        if (isQuaternionChannel(channel))
            normalizeQuaternion(out);
        return;
    }
    }
}

// Handles clamping; returns true when `out` has been written and no interval search is needed.
bool sampleOutsideKeys(const Channel& channel, float time, float* out)
{
    const std::size_t n = channel.keyCount();
    // Written as !(time > first) so that a NaN time takes the first key instead of an invalid interval.
    if (n == 1 || !(time > channel.times.front())) {
        copyKeyValue(channel, 0, out);
        return true;
    }
    if (time >= channel.times.back()) {
        copyKeyValue(channel, n - 1, out);
        return true;
    }
    return false;
}

} // namespace

void sampleChannel(const Channel& channel, float time, float* out)
{
    assert(out != nullptr);
    assert(valuesMatchKeys(channel));
    if (channel.times.empty() || !valuesMatchKeys(channel))
        return;
    if (sampleOutsideKeys(channel, time, out))
        return;
    // times.front() < time < times.back(): the first key later than time exists and is not the first.
    const auto next = std::upper_bound(channel.times.begin(), channel.times.end(), time);
    interpolate(channel, static_cast<std::size_t>(next - channel.times.begin()) - 1, time, out);
}

void sampleChannel(const Channel& channel, float time, float* out, std::uint32_t& cursor)
{
    assert(out != nullptr);
    assert(valuesMatchKeys(channel));
    if (channel.times.empty() || !valuesMatchKeys(channel))
        return;
    if (sampleOutsideKeys(channel, time, out))
        return;
    const SharedFloats& times = channel.times;
    const std::size_t n = times.size();
    std::size_t k = cursor;
    // Try the remembered interval and the one after it (the usual case when playing forwards).
    if (!(k + 1 < n && times[k] <= time && time < times[k + 1])) {
        if (k + 2 < n && times[k + 1] <= time && time < times[k + 2])
            ++k;
        else
            k = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), time) - times.begin()) - 1;
    }
    cursor = static_cast<std::uint32_t>(k);
    interpolate(channel, k, time, out);
}

} // namespace rigscope
