// Keyframe reduction benchmarks. Keys per second are reported as items_per_second.
//   bench_optimize --benchmark_filter=Meep|Lossless   (target: >= 200 M keys/s)
//   bench_optimize --benchmark_filter=Lossy           (scaling: expect O(n log n))
#include "core/optimize/keyframe_optimizer.h"
#include "core/optimize/keyframe_reduction.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

using namespace rigscope;

namespace {

// A baked-looking track: runs of 1..8 equal keys (as exporters write held poses), otherwise changing values.
struct Track {
    std::vector<float> times;
    std::vector<float> values;
};

Track makeTrack(std::size_t keys, std::size_t stride)
{
    std::mt19937 random(5);
    std::uniform_int_distribution<int> run(1, 8);
    std::uniform_real_distribution<float> value(-1.0f, 1.0f);
    Track t;
    t.times.resize(keys);
    t.values.resize(keys * stride);
    std::vector<float> current(stride);
    int left = 0;
    for (std::size_t k = 0; k < keys; ++k) {
        t.times[k] = float(k) / 30.0f;
        if (left-- <= 0) {
            left = run(random);
            for (float& c : current)
                c = value(random);
        }
        std::memcpy(&t.values[k * stride], current.data(), stride * sizeof(float));
    }
    return t;
}

template <bool Lossless> void reduceExact(benchmark::State& state)
{
    const std::size_t keys = std::size_t(state.range(0));
    const std::size_t stride = std::size_t(state.range(1));
    const Track source = makeTrack(keys, stride);
    Track work = source;
    std::size_t kept = 0;
    for (auto _ : state) {
        state.PauseTiming();
        std::memcpy(work.times.data(), source.times.data(), keys * sizeof(float));
        std::memcpy(work.values.data(), source.values.data(), keys * stride * sizeof(float));
        state.ResumeTiming();
        ReductionCounts removed;
        if (Lossless)
            kept = reduceLossless(work.times.data(), work.values.data(), keys, stride, Interpolation::Linear, removed);
        else
            kept = reduceMeep(work.times.data(), work.values.data(), keys, stride, false, removed);
        benchmark::DoNotOptimize(kept);
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(keys));
    state.counters["kept%"] = 100.0 * double(kept) / double(keys);
}

void BM_Meep(benchmark::State& state)
{
    reduceExact<false>(state);
}
void BM_Lossless(benchmark::State& state)
{
    reduceExact<true>(state);
}
BENCHMARK(BM_Meep)->Args({1 << 20, 3})->Args({1 << 20, 4})->Args({1 << 20, 1})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Lossless)->Args({1 << 20, 3})->Args({1 << 20, 4})->Args({1 << 20, 1})->Unit(benchmark::kMillisecond);

// Lossy on a smooth rotation and a smooth translation: time per key should grow like log n at most.
void lossy(benchmark::State& state, bool rotation)
{
    const std::size_t keys = std::size_t(state.range(0));
    Channel source;
    source.path = rotation ? AnimationPath::Rotation : AnimationPath::Translation;
    source.components = rotation ? 4 : 3;
    source.interpolation = Interpolation::Linear;
    for (std::size_t k = 0; k < keys; ++k) {
        const float t = float(k) / 60.0f;
        source.times.push_back(t);
        if (rotation) {
            const float a = 0.5f * std::sin(0.3f * t);
            source.values.insert(source.values.end(), {std::sin(a), 0.0f, 0.0f, std::cos(a)});
        } else {
            source.values.insert(source.values.end(), {std::sin(0.3f * t), 0.1f * std::cos(0.7f * t), 0.0f});
        }
    }
    KeyframeOptimizer optimizer({OptimizeMode::Lossy, OptimizeTolerances::fromLinear(1e-4)});
    std::size_t kept = 0;
    for (auto _ : state) {
        state.PauseTiming();
        Channel work = source;
        state.ResumeTiming();
        kept = optimizer.optimizeChannel(work).keysAfter;
        benchmark::DoNotOptimize(kept);
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(keys));
    state.SetComplexityN(std::int64_t(keys));
    state.counters["kept%"] = 100.0 * double(kept) / double(keys);
}
void BM_LossyTranslation(benchmark::State& state)
{
    lossy(state, false);
}
void BM_LossyRotation(benchmark::State& state)
{
    lossy(state, true);
}
BENCHMARK(BM_LossyTranslation)
    ->RangeMultiplier(4)
    ->Range(1 << 10, 1 << 20)
    ->Unit(benchmark::kMillisecond)
    ->Complexity();
BENCHMARK(BM_LossyRotation)->RangeMultiplier(4)->Range(1 << 10, 1 << 20)->Unit(benchmark::kMillisecond)->Complexity();

} // namespace

BENCHMARK_MAIN();
