#include "core/optimize/keyframe_reduction.h"

#include <cassert>

namespace rigscope {

namespace {

// A fixed stride lets the compiler unroll the per-key compare and copy; 0 means "use the runtime one".
template <std::size_t FixedStride> inline std::size_t strideOf(std::size_t runtime)
{
    return FixedStride != 0 ? FixedStride : runtime;
}

inline void copyRecord(float* dst, const float* src, std::size_t n)
{
    for (std::size_t j = 0; j < n; ++j)
        dst[j] = src[j];
}

inline bool equalFloats(const float* a, const float* b, std::size_t n)
{
    for (std::size_t j = 0; j < n; ++j)
        if (a[j] != b[j])
            return false;
    return true;
}

inline bool allZero(const float* a, std::size_t n)
{
    for (std::size_t j = 0; j < n; ++j)
        if (a[j] != 0.0f)
            return false;
    return true;
}

template <std::size_t FixedStride>
std::size_t meepImpl(float* times, float* values, std::size_t count, std::size_t runtimeStride, bool smooth,
                     ReductionCounts& removed)
{
    const std::size_t stride = strideOf<FixedStride>(runtimeStride);
    if (count <= 1)
        return count;
    const std::size_t last = count - 1;
    std::size_t write = 1;
    // equalPrevious: key i equals original key i-1 in every float; carried from the previous step's
    // "equals next" so each pair is compared once. Slot i-1 still holds the original key i-1: compaction
    // only writes slot `write` <= i, and slot i-1 is rewritten only with key i-1 itself.
    bool equalPrevious = equalFloats(values, values + stride, stride);
    for (std::size_t i = 1; i < last; ++i) {
        const float time = times[i];
        const float* v = values + i * stride;
        const bool equalNext = equalFloats(v, v + stride, stride);
        bool keep = false;
        if (time != times[i + 1] && (i != 1 || time != times[0])) {
            keep = smooth || !(equalPrevious && equalNext);
            if (!keep)
                ++removed.constant;
        } else {
            ++removed.sameTime;
        }
        equalPrevious = equalNext;
        if (keep) {
            if (i != write) {
                times[write] = time;
                copyRecord(values + write * stride, v, stride);
            }
            ++write;
        }
    }
    if (last != write) {
        times[write] = times[last];
        copyRecord(values + write * stride, values + last * stride, stride);
    }
    return write + 1;
}

// `Cubic` is a template parameter so that the LINEAR/STEP loop carries no CUBICSPLINE tests at all.
template <std::size_t FixedComponents, bool Cubic>
std::size_t losslessImpl(float* times, float* values, std::size_t count, std::size_t runtimeComponents,
                         Interpolation interpolation, ReductionCounts& removed)
{
    const std::size_t c = strideOf<FixedComponents>(runtimeComponents);
    constexpr bool cubic = Cubic;
    const std::size_t stride = cubic ? 3 * c : c;
    const std::size_t valueAt = cubic ? c : 0; // offset of the value inside a record
    const std::size_t outAt = 2 * c;           // offset of the out-tangent (CUBICSPLINE)
    if (count <= 1)
        return count;
    const std::size_t last = count - 1;
    std::size_t write = 1;
    // Reads at step i touch original keys i-1, i, i+1 (slots below `write` are never read except the last
    // kept key), writes touch slot `write` <= i or the last kept key's out-tangent: see the header's rules.
    // Whether key i's value equals original key i-1's, carried from the previous step (values of original
    // keys are never overwritten before they are read: merges only touch a kept key's out-tangent).
    bool equalPrevious = equalFloats(values + valueAt, values + stride + valueAt, c);
    for (std::size_t i = 1; i < last; ++i) {
        const float time = times[i];
        float* key = values + i * stride;
        const bool sameAsPrevious = time == times[i - 1];
        const bool sameAsNext = time == times[i + 1];
        const bool equalNext = equalFloats(key + valueAt, key + stride + valueAt, c);
        const bool equalBefore = equalPrevious;
        equalPrevious = equalNext;
        bool drop = false;
        if (sameAsPrevious) {
            // Rare in real clips: keep it branchy.
            if (sameAsNext) {
                drop = true; // strictly inside a run of equal times: no sample time reaches it
            } else {
                // The last kept key is the left key of this pair (it is at the same time, see header).
                float* partner = values + (write - 1) * stride;
                drop = equalFloats(partner + valueAt, key + valueAt, c);
                if (drop && cubic)
                    copyRecord(partner + outAt, key + outAt, c);
            }
            removed.sameTime += drop;
        } else {
            bool constant = !sameAsNext & equalBefore & ((interpolation == Interpolation::Step) | equalNext);
            if constexpr (cubic) {
                if (constant) {
                    const float* previous = key - stride;
                    const float* next = key + stride;
                    constant =
                        allZero(previous + outAt, c) && allZero(key, c) && allZero(key + outAt, c) && allZero(next, c);
                }
            }
            removed.constant += constant;
            drop = constant;
        }
        // As in meep: an unconditional write to slot `write` <= i, which only advances past a kept key. It
        // never touches the last kept key (slot write-1), whose out-tangent a merge may have just set.
        times[write] = time;
        copyRecord(values + write * stride, key, stride);
        write += !drop;
    }
    // The last key: dropped only as a true duplicate of the kept key at its time.
    const float* lastKey = values + last * stride;
    if (times[last] == times[last - 1] && equalFloats(values + (write - 1) * stride + valueAt, lastKey + valueAt, c)) {
        ++removed.sameTime;
        if (cubic)
            copyRecord(values + (write - 1) * stride + outAt, lastKey + outAt, c);
        return write;
    }
    if (last != write) {
        times[write] = times[last];
        copyRecord(values + write * stride, lastKey, stride);
    }
    return write + 1;
}

template <std::size_t FixedComponents>
std::size_t dispatchCubic(float* times, float* values, std::size_t count, std::size_t components,
                          Interpolation interpolation, ReductionCounts& removed)
{
    if (interpolation == Interpolation::CubicSpline)
        return losslessImpl<FixedComponents, true>(times, values, count, components, interpolation, removed);
    return losslessImpl<FixedComponents, false>(times, values, count, components, interpolation, removed);
}

} // namespace

std::size_t reduceMeep(float* times, float* values, std::size_t count, std::size_t stride, bool smooth,
                       ReductionCounts& removed)
{
    assert(stride > 0);
    assert(count == 0 || (times != nullptr && values != nullptr));
    switch (stride) {
    case 1: return meepImpl<1>(times, values, count, stride, smooth, removed);
    case 3: return meepImpl<3>(times, values, count, stride, smooth, removed);
    case 4: return meepImpl<4>(times, values, count, stride, smooth, removed);
    default: return meepImpl<0>(times, values, count, stride, smooth, removed);
    }
}

std::size_t reduceLossless(float* times, float* values, std::size_t count, std::size_t components,
                           Interpolation interpolation, ReductionCounts& removed)
{
    assert(components > 0);
    assert(count == 0 || (times != nullptr && values != nullptr));
    switch (components) {
    case 1: return dispatchCubic<1>(times, values, count, components, interpolation, removed);
    case 3: return dispatchCubic<3>(times, values, count, components, interpolation, removed);
    case 4: return dispatchCubic<4>(times, values, count, components, interpolation, removed);
    default: return dispatchCubic<0>(times, values, count, components, interpolation, removed);
    }
}

} // namespace rigscope
