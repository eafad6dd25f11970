// Per-frame cost of the exact minimal sphere (warm-started frame after frame, cold, and seeded from the
// bind pose's support points) against skinning the same frame and against the engine approximations, and
// how much tighter the exact sphere is (counters: mean and worst approximation radius / exact radius over
// the frames). Also one whole frame of the frame evaluator on one core (pose, skin, box, sphere, fraction
// outside) and the clip bounds of 600 frames on 1 and 2 threads.
//   rigscope_bench_bounds --benchmark_min_time=1
// Extra characters (e.g. the 446k-vertex one of tests/benchmarks/tools/make_big_character):
//   RIGSCOPE_BENCH_FILES=big.glb:other.glb rigscope_bench_bounds

#include "core/animation/pose.h"
#include "core/animation/sample_times.h"
#include "core/evaluation/clip_bounds.h"
#include "core/io/character_import.h"
#include "tests/core/skinning/random_rig.h"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

using namespace rigscope;

namespace {

constexpr int kFrames = 48;

// Skinned positions of kFrames frames evenly spread over the first clip, all skinned meshes combined.
struct Frames {
    Character character;
    std::unique_ptr<CharacterEvaluation> evaluation;
    std::unique_ptr<FrameEvaluator> evaluator;
    std::vector<std::vector<float>> positions;
    std::vector<Aabb> boxes;
    std::vector<float> exactRadius;
};

std::unique_ptr<Frames> prepare(Character character)
{
    auto f = std::make_unique<Frames>();
    f->character = std::move(character);
    f->evaluation = std::make_unique<CharacterEvaluation>(f->character);
    f->evaluator = std::make_unique<FrameEvaluator>(*f->evaluation);
    PosedFrame frame = f->evaluator->makeFrame();
    const Clip* clip = f->character.clips.empty() ? nullptr : &f->character.clips[0];
    const float duration = clip ? clip->duration() : 0.0f;
    for (int i = 0; i < kFrames; ++i) {
        const FrameBounds b = f->evaluator->evaluate(clip, duration * float(i) / kFrames, frame);
        f->positions.emplace_back(frame.selectedPositions().begin(), frame.selectedPositions().end());
        f->boxes.push_back(b.box);
        f->exactRadius.push_back(b.sphere.radius);
    }
    return f;
}

void reportVertices(benchmark::State& state, const Frames& f)
{
    state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(f.evaluator->selectedVertexCount()));
    state.counters["vertices"] = double(f.evaluator->selectedVertexCount());
}

// The exact sphere of frame after frame, each started as `start` prepares the context: warm (from the
// last frame's support points), cold (from the points touching the box) or seeded (from the bind-pose
// sphere's support points, as a frame evaluator's first frame and each block of the clip bounds are).
template <typename Start> void exactSphere(benchmark::State& state, Frames& f, Start start)
{
    MinimalSphereContext context;
    std::size_t i = 0;
    double scans = 0.0;
    for (auto _ : state) {
        start(context, f.positions[i].size() / 3);
        const Sphere s = computeMinimalSphere(f.positions[i], f.boxes[i], context);
        benchmark::DoNotOptimize(s);
        scans += context.lastScans();
        i = (i + 1) % f.positions.size();
    }
    reportVertices(state, f);
    state.counters["scans/frame"] = scans / double(state.iterations());
}

void sphereWarm(benchmark::State& state, Frames& f)
{
    exactSphere(state, f, [](MinimalSphereContext&, std::size_t) {});
}

void sphereCold(benchmark::State& state, Frames& f)
{
    exactSphere(state, f, [](MinimalSphereContext& context, std::size_t) { context.reset(); });
}

void sphereSeeded(benchmark::State& state, Frames& f)
{
    exactSphere(state, f, [&](MinimalSphereContext& context, std::size_t points) {
        context.seed(f.evaluation->bindPoseSupport(), points);
    });
}

template <int Kind> void approximation(benchmark::State& state, Frames& f)
{
    std::size_t i = 0;
    for (auto _ : state) {
        Sphere s;
        if constexpr (Kind == 0)
            s = boxCenterSphere(f.positions[i], f.boxes[i]);
        else if constexpr (Kind == 1)
            s = boxHalfDiagonalSphere(f.boxes[i]);
        else
            s = incrementalGrowSphere(f.positions[i]);
        benchmark::DoNotOptimize(s);
        i = (i + 1) % f.positions.size();
    }
    reportVertices(state, f);
    // Tightness over all frames: approximation radius / exact radius.
    double sum = 0.0, worst = 0.0;
    for (std::size_t k = 0; k < f.positions.size(); ++k) {
        const Sphere s = Kind == 0   ? boxCenterSphere(f.positions[k], f.boxes[k])
                         : Kind == 1 ? boxHalfDiagonalSphere(f.boxes[k])
                                     : incrementalGrowSphere(f.positions[k]);
        const double ratio = double(s.radius) / double(f.exactRadius[k]);
        sum += ratio;
        worst = std::max(worst, ratio);
    }
    state.counters["radius/exact mean"] = sum / double(f.positions.size());
    state.counters["radius/exact max"] = worst;
}

// Pose + skin of one frame (the cost the sphere is compared with), through the evaluator without its
// sphere: posing and skinning only.
void skinFrame(benchmark::State& state, Frames& f)
{
    const Character& c = f.character;
    PoseEvaluator pose(c);
    std::vector<Transform> local(pose.nodeCount());
    std::vector<glm::mat4> world(pose.nodeCount());
    const std::vector<SkinnedMeshData>& meshes = f.evaluation->skinnedMeshes();
    std::vector<JointMatrix4x3> joints(f.evaluation->maxJointCount());
    std::vector<float> out(f.positions[0].size());
    const Clip* clip = c.clips.empty() ? nullptr : &c.clips[0];
    std::size_t i = 0;
    for (auto _ : state) {
        if (clip)
            pose.samplePose(*clip, clip->duration() * float(i) / kFrames, local);
        else
            pose.restPose(local);
        pose.computeWorldMatrices(local, world);
        std::size_t offset = 0;
        for (const SkinnedMeshData& mesh : meshes) {
            const std::span<JointMatrix4x3> j(joints.data(), mesh.jointCount);
            buildJointMatrices(c.skins[mesh.skin], world, j);
            benchmark::DoNotOptimize(
                computeSkinnedVertices(mesh, j, std::span<float>(out.data() + offset, mesh.positions.size())));
            offset += mesh.positions.size();
        }
        i = (i + 1) % kFrames;
    }
    reportVertices(state, f);
}

// One whole frame on one core, as the GUI's worker and the CLI run it: pose, joint matrices, skinning with
// the box, the exact sphere (warm) and the fraction outside the bind box.
void evaluateFrame(benchmark::State& state, Frames& f)
{
    FrameEvaluator evaluator(*f.evaluation);
    PosedFrame frame = evaluator.makeFrame();
    const Clip* clip = f.character.clips.empty() ? nullptr : &f.character.clips[0];
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(evaluator.evaluate(clip, clip ? clip->duration() * float(i) / kFrames : 0.0f, frame));
        i = (i + 1) % kFrames;
    }
    reportVertices(state, f);
}

template <int Threads> void clip600(benchmark::State& state, Frames& f)
{
    const Clip* clip = f.character.clips.empty() ? nullptr : &f.character.clips[0];
    const std::vector<float> times = evenSampleTimes(clip ? clip->duration() : 0.0f, 600);
    ClipBoundsOptions options;
    options.threads = Threads;
    int reskinned = 0;
    for (auto _ : state) {
        const ClipBounds b = computeClipBounds(*f.evaluation, {}, clip, times, options);
        benchmark::DoNotOptimize(b.sphere);
        reskinned = b.reskinnedFrames;
    }
    state.SetItemsProcessed(int64_t(state.iterations()) * 600);
    state.counters["reskinned frames"] = reskinned;
    state.counters["vertices"] = double(f.evaluator->selectedVertexCount());
}

void registerAll(const std::string& label, std::unique_ptr<Frames> owned)
{
    Frames* f = owned.release(); // registered benchmarks keep it for the whole program
    auto add = [&](const char* name, void (*fn)(benchmark::State&, Frames&)) {
        benchmark::RegisterBenchmark((std::string(name) + "/" + label).c_str(),
                                     [f, fn](benchmark::State& s) { fn(s, *f); });
    };
    add("BM_PoseAndSkinFrame", skinFrame);
    add("BM_ExactSphereWarm", sphereWarm);
    add("BM_ExactSphereCold", sphereCold);
    add("BM_ExactSphereSeeded", sphereSeeded);
    add("BM_BoxCenterSphere", approximation<0>);
    add("BM_BoxHalfDiagonalSphere", approximation<1>);
    add("BM_IncrementalGrowSphere", approximation<2>);
    add("BM_EvaluateFrame", evaluateFrame);
    add("BM_Clip600Frames_1thread", clip600<1>);
    add("BM_Clip600Frames_2threads", clip600<2>);
}

std::string assetsDir()
{
    if (const char* env = std::getenv("RIGSCOPE_TEST_ASSETS"))
        return env;
    return std::string(RIGSCOPE_SOURCE_DIR) + "/../shared/assets";
}

void registerFile(const std::string& label, const std::string& path)
{
    if (!std::filesystem::exists(path))
        return;
    Result<Character> loaded = loadCharacter(path);
    if (!loaded || loaded->skinnedMeshNodes().empty())
        return;
    registerAll(label, prepare(std::move(loaded.value())));
}

} // namespace

int main(int argc, char** argv)
{
    test::RandomRigOptions options;
    options.seed = 42;
    options.vertexCount = 50000;
    options.jointCount = 65;
    registerAll("random50k", prepare(test::makeRandomCharacter(options)));
    registerFile("sample", RIGSCOPE_SAMPLE);
    for (const char* file : {"Soldier.glb", "Xbot.glb", "RobotExpressive.glb", "Fox.glb"})
        registerFile(file, assetsDir() + "/" + file);
    if (const char* extra = std::getenv("RIGSCOPE_BENCH_FILES")) {
        std::string list = extra;
        for (std::size_t begin = 0; begin <= list.size();) {
            const std::size_t end = std::min(list.find(':', begin), list.size());
            const std::string path = list.substr(begin, end - begin);
            if (!path.empty())
                registerFile(std::filesystem::path(path).filename().string(), path);
            begin = end + 1;
        }
    }
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
