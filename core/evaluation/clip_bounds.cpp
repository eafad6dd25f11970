#include "core/evaluation/clip_bounds.h"

#include "core/bounds/point_scan.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <thread>

namespace rigscope {

namespace {

constexpr std::size_t kBlockFrames = 16;           // frames per deterministic block (warm start within a block)
constexpr float kShellStart = 0.75f;               // points beyond this fraction of a frame's radius are shell
constexpr std::size_t kShellPointBudget = 4000000; // shell points kept over all frames, per target
constexpr std::size_t kMaxShellPerFrame = 2048;
// Frames of more points than kExactHistogramPoints take their threshold from a sample aimed at half the
// budget: they keep about 512 points with this cap. A cap of 512 (about 256 points) certified too few
// frames: the 446k-vertex character's 600 frames skinned 224 frames twice instead of 90.
constexpr std::size_t kMaxShellPerSampledFrame = 1024;
constexpr std::size_t kMinShellPerFrame = 16;
// Float squared distances from a float centre carry a relative error below 4 * 2^-24; widening rho by a
// millionth keeps "every unstored point is within rho" true in exact arithmetic.
constexpr double kDistanceSlack = 1e-6;

// A std::vector of floats that resize() leaves uninitialised: the shells are written before they are read,
// and zeroing megabytes of them first would only cost page faults.
template <typename T> struct UninitialisedAllocator : std::allocator<T> {
    template <typename U> struct rebind {
        using other = UninitialisedAllocator<U>;
    };
    template <typename U> void construct(U* p) noexcept { ::new (static_cast<void*>(p)) U; }
    template <typename U, typename... Args> void construct(U* p, Args&&... args)
    {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};
using PointBuffer = std::vector<float, UninitialisedAllocator<float>>;

// The shells of one point set (the selected meshes, or the whole character) over every frame, packed
// densely into one buffer: at each block a worker continues in its current chunk while a block's largest
// shells still fit, else it takes the next chunk (one block's worth), so the buffer never overflows and
// memory is touched only where shells are written. Fixed slots of the largest shell per frame were mostly
// unwritten, and the heap's huge pages (app/common/large_page_allocation.cpp) cleared the gaps all the
// same. One buffer, allocated once by the calling thread, so the workers allocate nothing per block.
struct ShellCursor {
    float* at = nullptr;
    float* end = nullptr;
};

struct ShellStore {
    std::size_t perFrame = 0;         // shell points kept at most per frame
    std::size_t chunkFloats = 0;      // one block's largest shells
    PointBuffer storage;              // a chunk per block at most
    std::atomic<std::size_t> used{0}; // floats of `storage` handed out in chunks
    std::vector<const float*> points; // per frame: its shell (in storage, or in `redone`)
    std::vector<std::uint32_t> count; // per frame
    std::vector<double> rho;          // per frame: every point not in the shell is within rho of the centre
    std::vector<glm::vec3> center;    // per frame: the frame's own sphere centre
    PointBuffer support;              // per frame: the support points of its own sphere (up to 4, 12 floats)
    std::vector<std::uint8_t> supportCount;
    std::vector<std::unique_ptr<float[]>> redone; // shells taken anew for frames skinned again

    void resize(std::size_t frames, std::size_t blocks, std::size_t shell)
    {
        perFrame = shell;
        chunkFloats = 3 * shell * kBlockFrames;
        storage.resize(chunkFloats * blocks); // not zeroed: only what the shells write is ever read
        points.assign(frames, nullptr);
        count.assign(frames, 0);
        rho.assign(frames, 0.0);
        center.assign(frames, glm::vec3(0.0f));
        support.resize(12 * frames);
        supportCount.assign(frames, 0);
    }

    // Called by a worker at the start of each block.
    void beginBlock(ShellCursor& cursor)
    {
        if (std::size_t(cursor.end - cursor.at) >= chunkFloats)
            return;
        cursor.at = storage.data() + used.fetch_add(chunkFloats, std::memory_order_relaxed);
        cursor.end = cursor.at + chunkFloats;
    }

    std::span<const float> shell(std::size_t f) const { return {points[f], 3 * std::size_t(count[f])}; }
};

void recordSupport(std::span<const float> xyz, std::span<const std::uint32_t> support, std::size_t f, ShellStore& store)
{
    float* out = store.support.data() + 12 * f;
    for (std::size_t s = 0; s < support.size(); ++s)
        std::copy_n(xyz.data() + 3 * std::size_t(support[s]), 3, out + 3 * s);
    store.supportCount[f] = std::uint8_t(support.size());
}

constexpr std::size_t kShellBins = 64;
using Scratch = std::vector<std::uint32_t>; // kShellBins + 1 histogram bins
// Above this many points the histogram is taken over one group of 8 points in every kSampleStride groups.
constexpr std::size_t kExactHistogramPoints = 16384;
constexpr std::size_t kSampleStride = 16;

// Writes to `out` (room for store.perFrame points) the points of `xyz` farthest from `sphere`'s centre as
// frame f's shell, and records where it is, its size, rho and centre in `store`. Returns the floats written.
// A histogram of the squared distances (bins linear in d^2 between kShellStart^2 r^2 and r^2) picks the
// lowest threshold expected to keep the shell within its budget, then one vectorised pass copies the points
// beyond it. On large frames the histogram is a 1/16 sample, so the threshold aims at half the budget.
// Neither the sampling nor rounding at a bin edge can make the result wrong: whatever the threshold, every
// point not stored is within it (rho), which is all the certificate needs; a shell that overflows
// certifies nothing, and its frame is skinned again at certification.
// `maxima`: the block maxima of the scan that gave `sphere` (MinimalSphereContext::lastBlockMaxima), or
// empty; the blocks they put wholly inside the histogram's range are not read, and neither are the blocks
// wholly inside the threshold (the same points and bins either way).
std::size_t collectShell(std::span<const float> xyz, const Sphere& sphere, std::span<const float> maxima,
                         std::size_t f, ShellStore& store, float* out, Scratch& bins)
{
    store.points[f] = out;
    if (sphere.isEmpty()) {
        // No points: nothing to certify (rho = -infinity passes any test).
        store.count[f] = 0;
        store.rho[f] = -std::numeric_limits<double>::infinity();
        store.center[f] = sphere.center;
        return 0;
    }
    const float c[3] = {sphere.center.x, sphere.center.y, sphere.center.z};
    const float r2 = sphere.radius * sphere.radius;
    const float low = kShellStart * kShellStart * r2;
    const float binWidth = (r2 - low) / float(kShellBins);
    const float perBin = binWidth > 0.0f ? 1.0f / binWidth : 0.0f;
    const std::size_t n = xyz.size() / 3;
    const bool sampled = n > kExactHistogramPoints;
    const std::size_t groupStep = sampled ? 8 * kSampleStride : 1, groupSize = sampled ? 8 : 1;
    if (maxima.size() != detail::scanBlocks(n))
        maxima = {};
    std::uint32_t* counts = bins.data();
    std::fill(counts, counts + kShellBins + 1, 0u);
    const auto count = [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            const float dx = xyz[3 * i] - c[0], dy = xyz[3 * i + 1] - c[1], dz = xyz[3 * i + 2] - c[2];
            const float d2 = dx * dx + dy * dy + dz * dz;
            if (d2 > low)
                ++counts[std::min<std::size_t>(kShellBins, std::size_t((d2 - low) * perBin))];
        }
    };
    for (std::size_t b = 0; b * detail::kScanBlock < n; ++b) {
        if (!maxima.empty() && detail::blockBelow(maxima[b], low))
            continue;
        const std::size_t begin = b * detail::kScanBlock, end = std::min(n, begin + detail::kScanBlock);
        if (!sampled) {
            count(begin, end);
            continue;
        }
        for (std::size_t first = (begin + groupStep - 1) / groupStep * groupStep; first < end; first += groupStep)
            count(first, std::min(end, first + groupSize));
    }
    // From the outermost bin inwards, as far as the (sampled) budget allows.
    const std::size_t budget = sampled ? store.perFrame / (2 * kSampleStride) : store.perFrame;
    std::size_t kept = 0, bin = kShellBins + 1;
    while (bin > 0 && kept + counts[bin - 1] <= budget)
        kept += counts[--bin];
    // Never above r^2: with the outer bins over budget, the shell is the points outside the sphere itself.
    const float threshold = std::min(low + float(bin) * binWidth, r2);
    const std::size_t stored = detail::collectBeyond(xyz, c, threshold, out, store.perFrame, maxima);
    const bool overflow = stored > store.perFrame;
    store.count[f] = std::uint32_t(std::min(stored, store.perFrame));
    store.rho[f] =
        overflow ? std::numeric_limits<double>::infinity() : std::sqrt(double(threshold)) * (1.0 + kDistanceSlack);
    store.center[f] = sphere.center;
    return 3 * std::size_t(store.count[f]);
}

bool certified(const ShellStore& store, std::size_t f, const Sphere& clip)
{
    if (store.rho[f] == -std::numeric_limits<double>::infinity())
        return true;
    const double d = glm::length(glm::dvec3(store.center[f]) - glm::dvec3(clip.center));
    return d + store.rho[f] <= double(clip.radius);
}

// Appends to `points` every point of xyz outside `sphere` (in double, from its float centre). True if any.
bool appendOutside(std::span<const float> xyz, const Sphere& sphere, PointBuffer& points)
{
    const glm::dvec3 c(sphere.center);
    const double r2 = double(sphere.radius) * double(sphere.radius);
    bool any = false;
    for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) {
        const glm::dvec3 d = glm::dvec3(xyz[i], xyz[i + 1], xyz[i + 2]) - c;
        if (glm::dot(d, d) > r2) {
            points.insert(points.end(), xyz.begin() + std::ptrdiff_t(i), xyz.begin() + std::ptrdiff_t(i) + 3);
            any = true;
        }
    }
    return any;
}

// The support points of every frame's own sphere: points of the union, and the ones most likely to
// define the clip sphere, so its first working set.
PointBuffer gatherSupports(const ShellStore& store)
{
    PointBuffer points;
    for (std::size_t f = 0; f < store.supportCount.size(); ++f)
        points.insert(points.end(), store.support.begin() + std::ptrdiff_t(12 * f),
                      store.support.begin() + std::ptrdiff_t(12 * f + 3 * store.supportCount[f]));
    return points;
}

// True when every point of a frame whose own sphere is `own` is inside `clip` (the own sphere holds them
// all, measured from its float centre in double).
bool insideByOwnSphere(const Sphere& own, const Sphere& clip)
{
    if (own.isEmpty())
        return true;
    const double d = glm::length(glm::dvec3(own.center) - glm::dvec3(clip.center));
    return d + double(own.radius) * (1.0 + kDistanceSlack) <= double(clip.radius);
}

} // namespace

ClipBounds computeClipBounds(const CharacterEvaluation& evaluation, const FrameEvaluatorOptions& frameOptions,
                             const Clip* clip, std::span<const float> times, const ClipBoundsOptions& options)
{
    ClipBounds result;
    const std::size_t frames = times.size();
    result.frames.resize(frames);
    if (frames == 0)
        return result;

    FrameEvaluator probe(evaluation, frameOptions);
    const std::size_t selectedCount = probe.selectedVertexCount(), characterCount = probe.characterVertexCount();
    const bool separateCharacter = characterCount != selectedCount;
    const bool sampledFrames = selectedCount > kExactHistogramPoints && characterCount > kExactHistogramPoints;
    const std::size_t shell = options.shellPointsPerFrame > 0
                                  ? std::size_t(options.shellPointsPerFrame)
                                  : std::clamp(kShellPointBudget / frames, kMinShellPerFrame,
                                               sampledFrames ? kMaxShellPerSampledFrame : kMaxShellPerFrame);
    // A shell never holds more points than its set has (slots any larger would be address space that huge
    // pages clear all the same: 30 MB on 600 frames of RobotExpressive's 1,108 vertices).
    const auto shellOf = [&](std::size_t points) { return std::clamp<std::size_t>(points, 1, shell); };
    const std::size_t blocks = (frames + kBlockFrames - 1) / kBlockFrames;
    ShellStore selected, character;
    selected.resize(frames, blocks, shellOf(selectedCount));
    if (separateCharacter)
        character.resize(frames, blocks, shellOf(characterCount));

    const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t threads =
        std::clamp<std::size_t>(options.threads > 0 ? std::size_t(options.threads) : hardware, 1, blocks);
    result.threads = int(threads);
    std::atomic<std::size_t> nextBlock{0};
    const auto work = [&] {
        FrameEvaluator evaluator(evaluation, frameOptions);
        PosedFrame frame = evaluator.makeFrame();
        Scratch scratch(kShellBins + 1);
        ShellCursor selectedCursor, characterCursor;
        for (std::size_t b; (b = nextBlock.fetch_add(1)) < blocks;) {
            evaluator.resetWarmStart();
            selected.beginBlock(selectedCursor);
            if (separateCharacter)
                character.beginBlock(characterCursor);
            for (std::size_t f = b * kBlockFrames; f < std::min(frames, (b + 1) * kBlockFrames); ++f) {
                if (options.stop.stop_requested())
                    return;
                const FrameBounds& bounds = evaluator.evaluate(clip, times[f], frame);
                result.frames[f] = bounds;
                if (!bounds.finite)
                    continue;
                selectedCursor.at += collectShell(frame.selectedPositions(), bounds.sphere,
                                                  evaluator.selectedBlockMaxima(), f, selected, selectedCursor.at,
                                                  scratch);
                recordSupport(frame.selectedPositions(), evaluator.selectedSupport(), f, selected);
                if (separateCharacter) {
                    characterCursor.at += collectShell(frame.characterPositions(), bounds.character.sphere,
                                                       evaluator.characterBlockMaxima(), f, character,
                                                       characterCursor.at, scratch);
                    recordSupport(frame.characterPositions(), evaluator.characterSupport(), f, character);
                }
            }
        }
    };
    if (threads == 1) {
        work();
    } else {
        std::vector<std::jthread> pool;
        for (std::size_t t = 0; t < threads; ++t)
            pool.emplace_back(work);
    }

    if (options.stop.stop_requested()) {
        result.cancelled = true;
        return result;
    }
    for (const FrameBounds& frame : result.frames) {
        result.box.extend(frame.box);
        result.character.box.extend(frame.character.box);
        result.finite = result.finite && frame.finite;
    }
    if (!result.finite) {
        result.sphere = result.character.sphere = unboundedSphere();
        return result;
    }

    // The clip spheres, lazily: first the exact sphere of the frames' support points only. Then, in
    // rounds, every frame whose own sphere sticks out of the clip sphere has its shell scanned (one
    // vectorised pass, no skinning: the shell was kept) and the shell points really outside join the
    // working set, which is solved again. Once no shell point is outside, a frame is certified by its own
    // sphere or by its shell's rho; only a frame certified by neither is skinned again: its points outside
    // are absorbed, and its shell is taken anew around the clip sphere's centre (so the next rounds
    // certify it without skinning it again). A grown sphere may have moved off frames inside before, so
    // the rounds repeat until nothing changes. The working set stays the points that matter: on 600
    // frames of Xbot a few thousand, where all the shells hold 600,000.
    PointBuffer selectedPoints = gatherSupports(selected);
    PointBuffer characterPoints = separateCharacter ? gatherSupports(character) : PointBuffer{};
    result.sphere = computeMinimalSphere(selectedPoints);
    if (separateCharacter)
        result.character.sphere = computeMinimalSphere(characterPoints);

    std::optional<PosedFrame> frame; // made at the first frame skinned again (most clips need none)
    Scratch scratch(kShellBins + 1);
    PointBuffer candidates;
    const auto ownSphere = [&](bool ofCharacter, std::size_t f) -> const Sphere& {
        return ofCharacter ? result.frames[f].character.sphere : result.frames[f].sphere;
    };
    // Adds the shell points outside `sphere` of the frames sticking out of it; true if any (then `sphere`
    // is solved again).
    const auto absorbShells = [&](const ShellStore& store, bool ofCharacter, Sphere& sphere, PointBuffer& points) {
        const std::size_t before = points.size();
        const detail::ScanCenter center = detail::makeScanCenter(sphere.center.x, sphere.center.y, sphere.center.z);
        // Float distances at or below it are inside for sure; the few beyond are measured in double.
        const float threshold = detail::insideThreshold(double(sphere.radius) * double(sphere.radius), center);
        for (std::size_t f = 0; f < frames; ++f) {
            if (insideByOwnSphere(ownSphere(ofCharacter, f), sphere))
                continue;
            const std::span<const float> kept = store.shell(f);
            candidates.resize(kept.size());
            const std::size_t n = detail::collectBeyond(kept, center.cf, threshold, candidates.data(), kept.size() / 3);
            appendOutside(std::span<const float>(candidates.data(), 3 * n), sphere, points);
        }
        if (points.size() == before)
            return false;
        sphere = computeMinimalSphere(points);
        return true;
    };
    const auto recertify = [&](std::span<const float> xyz, std::size_t f, ShellStore& store, Sphere& sphere,
                               PointBuffer& points) {
        const bool grew = appendOutside(xyz, sphere, points);
        store.redone.emplace_back(new float[3 * store.perFrame]);
        collectShell(xyz, sphere, {}, f, store, store.redone.back().get(), scratch);
        if (grew)
            sphere = computeMinimalSphere(points);
        return grew;
    };
    for (bool changed = true; changed;) {
        changed = absorbShells(selected, false, result.sphere, selectedPoints);
        if (separateCharacter)
            changed = absorbShells(character, true, result.character.sphere, characterPoints) || changed;
        if (changed)
            continue; // every shell is checked against the grown spheres before anything is skinned
        for (std::size_t f = 0; f < frames; ++f) {
            const bool selectedBad =
                !insideByOwnSphere(ownSphere(false, f), result.sphere) && !certified(selected, f, result.sphere);
            const bool characterBad = separateCharacter &&
                                      !insideByOwnSphere(ownSphere(true, f), result.character.sphere) &&
                                      !certified(character, f, result.character.sphere);
            if (!selectedBad && !characterBad)
                continue;
            if (options.stop.stop_requested()) {
                result.cancelled = true;
                return result;
            }
            if (!frame)
                frame = probe.makeFrame();
            probe.evaluate(clip, times[f], *frame);
            ++result.reskinnedFrames;
            if (selectedBad)
                changed = recertify(frame->selectedPositions(), f, selected, result.sphere, selectedPoints) || changed;
            if (characterBad)
                changed =
                    recertify(frame->characterPositions(), f, character, result.character.sphere, characterPoints) ||
                    changed;
        }
    }
    if (!separateCharacter)
        result.character.sphere = result.sphere;
    return result;
}

} // namespace rigscope
