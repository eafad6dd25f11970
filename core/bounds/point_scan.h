#pragma once
// The hot pass of the bounding-sphere code: which point of a large float set is farthest from a centre,
// exactly (in double), while reading most points only in float. Points are processed in blocks; a block
// whose largest float squared distance is below a threshold that provably keeps it inside is skipped, the
// others are measured again in double. With AVX2 (chosen at run time) eight points are deinterleaved and
// measured per step. Internal to core (the bounds and the clip bounds).

#include <cstddef>
#include <cstdint>
#include <span>

namespace rigscope::detail {

// Points per block of the scans (block maxima are kept per block of this many consecutive points).
constexpr std::size_t kScanBlock = 64;

// How many blocks a set of `points` points has.
constexpr std::size_t scanBlocks(std::size_t points)
{
    return (points + kScanBlock - 1) / kScanBlock;
}

struct ScanCenter {
    double c[3];   // the centre, absolute coordinates
    float cf[3];   // the centre rounded to float (what the float pass measures from)
    double offset; // |cf - c|
};

ScanCenter makeScanCenter(double x, double y, double z);

// The largest squared distance measured in float from cf (0 for no points).
float maxDistance2Float(std::span<const float> xyz, const ScanCenter& center);

// A float threshold such that a point whose float squared distance from cf is at or below it is, in exact
// arithmetic, strictly closer than sqrt(radius2) to c. Negative when no such guarantee exists.
float insideThreshold(double radius2, const ScanCenter& center);
// A float threshold that the float squared distance of the exactly farthest point certainly exceeds,
// given the largest float squared distance of the set.
float farthestThreshold(float maxFloat2, const ScanCenter& center);

// Among the points whose block's float maximum exceeds `threshold`, the one farthest from c, measured in
// double: returns its squared distance and sets `index`; -1 when every block is at or below the threshold.
// When `maxima` is given (scanBlocks(points) floats) it receives every block's float maximum.
double farthestAbove(std::span<const float> xyz, const ScanCenter& center, float threshold, std::uint32_t& index,
                     float* maxima = nullptr);

// True when no point of a block whose float maximum from cf (as farthestAbove measures it) is `blockMax`
// can have a float squared distance from cf above `threshold` (however the vector and scalar passes
// round): such a block can be skipped by a pass that looks for points beyond the threshold.
inline bool blockBelow(float blockMax, float threshold)
{
    // The passes differ by a few float roundings of the same sum (2^-22 relative at most); 1e-5 is far above.
    return blockMax < threshold * (1.0f - 1e-5f);
}

// Points with a coordinate below lo[k] or above hi[k] (an empty box, lo > hi, has every point outside).
std::size_t countOutside(std::span<const float> xyz, const float* lo, const float* hi);

// Copies to `out` (up to `capacity` points, xyz each) the points whose float squared distance from cf
// exceeds `threshold`, in input order. Returns how many it copied, or capacity + 1 when more points lie
// beyond the threshold than fit (then `out` holds the first `capacity` of them). With `maxima` (the block
// maxima farthestAbove measured from the same cf, scanBlocks(points) of them) the blocks that blockBelow()
// the threshold are not read.
std::size_t collectBeyond(std::span<const float> xyz, const float* cf, float threshold, float* out,
                          std::size_t capacity, std::span<const float> maxima = {});

// The exactly farthest point from c (squared distance, -1 for no points).
double farthestPoint(std::span<const float> xyz, const ScanCenter& center, std::uint32_t& index);

} // namespace rigscope::detail
