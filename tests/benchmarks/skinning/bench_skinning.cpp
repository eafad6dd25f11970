// Linear blend skinning throughput (vertices per second, one thread): the AVX2/FMA kernel, the portable
// kernel, with and without normals, on a 50k-vertex random rig and on the sample and real characters.
//   rigscope_bench_skinning --benchmark_min_time=1

#include "core/animation/pose.h"
#include "core/io/character_import.h"
#include "core/skinning/skinning.h"
#include "tests/core/skinning/random_rig.h"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>

using namespace rigscope;

namespace {

struct Prepared {
    Character character;
    std::vector<SkinnedMeshData> meshes;
    std::vector<JointMatrix4x3> joints;
};

void pose(Prepared& p, float time)
{
    PoseEvaluator evaluator(p.character);
    std::vector<Transform> local(evaluator.nodeCount());
    std::vector<glm::mat4> world(evaluator.nodeCount());
    if (!p.character.clips.empty())
        evaluator.samplePose(p.character.clips[0], time, local);
    else
        evaluator.restPose(local);
    evaluator.computeWorldMatrices(local, world);
    const SkinnedMeshData& mesh = p.meshes[0];
    p.joints.resize(mesh.jointCount);
    buildJointMatrices(p.character.skins[mesh.skin], world, p.joints);
}

// A random rig of `vertices` vertices (65 joints, 1-4 influences): from cache-resident to memory-bound sizes.
Prepared* randomRig(int vertices)
{
    auto* r = new Prepared; // lives for the whole program, as benchmarks registered at run time do
    test::RandomRigOptions options;
    options.seed = 42;
    options.vertexCount = vertices;
    options.jointCount = 65;
    r->character = test::makeRandomCharacter(options);
    r->meshes = buildSkinnedMeshData(r->character);
    pose(*r, 0.4f);
    return r;
}

void skin(benchmark::State& state, Prepared& p, SkinningKernel kernel, bool normals)
{
    const SkinnedMeshData& mesh = p.meshes[0];
    std::vector<float> out(mesh.positions.size());
    std::vector<float> outNormals(normals ? mesh.normals.size() : 0);
    for (auto _ : state) {
        const Aabb box = computeSkinnedVerticesWith(kernel, mesh, p.joints, out, outNormals);
        benchmark::DoNotOptimize(box);
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(mesh.vertexCount()));
    state.counters["vertices"] = double(mesh.vertexCount());
    state.SetLabel(skinningKernelName(kernel));
}

// BM_Skin/<kernel>/<label> for every kernel this CPU runs; BM_SkinNormals/<label> with the best one.
void registerKernels(const std::string& label, Prepared* p, bool withNormals)
{
    for (SkinningKernel kernel : {SkinningKernel::Portable, SkinningKernel::Avx2, SkinningKernel::Avx512})
        if (skinningKernelAvailable(kernel))
            benchmark::RegisterBenchmark(("BM_Skin/" + std::string(skinningKernelName(kernel)) + "/" + label).c_str(),
                                         [p, kernel](benchmark::State& s) { skin(s, *p, kernel, false); });
    if (withNormals)
        benchmark::RegisterBenchmark(("BM_SkinNormals/" + label).c_str(),
                                     [p](benchmark::State& s) { skin(s, *p, bestSkinningKernel(), true); });
}

void registerRandom(const std::string& label, int vertices)
{
    registerKernels("random" + label, randomRig(vertices), true);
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
    if (!loaded)
        return;
    auto* p = new Prepared; // lives for the whole program, as benchmarks registered at run time do
    p->character = std::move(loaded.value());
    p->meshes = buildSkinnedMeshData(p->character);
    if (p->meshes.empty())
        return;
    // The largest skinned mesh.
    std::sort(p->meshes.begin(), p->meshes.end(),
              [](const SkinnedMeshData& a, const SkinnedMeshData& b) { return a.vertexCount() > b.vertexCount(); });
    pose(*p, 0.3f);
    registerKernels(label, p, false);
}

} // namespace

int main(int argc, char** argv)
{
    registerRandom("7k", 7000);
    registerRandom("50k", 50000);
    registerRandom("446k", 446040);
    registerRandom("1M", 1000000);
    registerFile("sample", RIGSCOPE_SAMPLE);
    for (const char* file : {"Soldier.glb", "Xbot.glb", "RobotExpressive.glb", "Fox.glb"})
        registerFile(file, assetsDir() + "/" + file);
    if (const char* extra = std::getenv("RIGSCOPE_BENCH_FILES")) // e.g. the 446k character of make_big_character
        for (std::string list = extra; !list.empty();) {
            const std::size_t end = std::min(list.find(':'), list.size());
            const std::string path = list.substr(0, end);
            registerFile(std::filesystem::path(path).filename().string(), path);
            list = end < list.size() ? list.substr(end + 1) : std::string();
        }
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
