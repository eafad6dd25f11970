// rigscope-mapping-timing: Google Benchmark timing of the mappers on a 1,000-bone skeleton: the Mixamo
// benchmark rig grown to 1,000 joints with anonymous chains of 8 (hair, cloth, props) hung from its bones.

#include "benchmark_rig.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>

using namespace rigscope;
using namespace rigscope::bench;

namespace {

const Character& thousandBoneCharacter()
{
    static const Character character = [] {
        Result<BenchmarkRig> rig = loadBenchmarkRig(rigFolder() + "/mixamo.rig");
        if (!rig) {
            std::fprintf(stderr, "rigscope-mapping-timing: %s\n", rig.error().toString().c_str());
            std::exit(3);
        }
        Character c = std::move(rig.value().character);
        Skin& skin = c.skins[0];
        Primitive& weights = c.meshes[0].primitives[0];
        // Grow chains of 8 from existing joints (round robin), as hair, cloth and accessory rigs do.
        std::size_t grow = 0;
        const std::size_t original = skin.joints.size();
        while (skin.joints.size() < 1000) {
            int parent = skin.joints[grow++ % original];
            for (int k = 0; k < 8 && skin.joints.size() < 1000; ++k) {
                Node node;
                node.name = "Bone." + std::to_string(skin.joints.size()); // anonymous: the structure path does the work
                node.parent = parent;
                node.rest.translation = glm::vec3(0.01f * float(k % 3), -0.02f, 0.01f);
                const int index = static_cast<int>(c.nodes.size());
                c.nodes.push_back(node);
                c.nodes[static_cast<std::size_t>(parent)].children.push_back(index);
                skin.joints.push_back(index);
                skin.inverseBindMatrices.emplace_back(1.0f);
                weights.joints.emplace_back(static_cast<std::uint16_t>(skin.joints.size() - 1), 0, 0, 0);
                weights.weights.emplace_back(1.0f, 0.0f, 0.0f, 0.0f);
                weights.positions.emplace_back(0.0f);
                weights.indices.push_back(static_cast<std::uint32_t>(weights.indices.size()));
                parent = index;
            }
        }
        return c;
    }();
    return character;
}

void smartMapper1000Bones(benchmark::State& state)
{
    const Character& c = thousandBoneCharacter();
    for (auto _ : state) {
        BoneMapping mapping = mapBones(c, MappingAlgorithm::Smart);
        benchmark::DoNotOptimize(mapping);
    }
    state.counters["joints"] = static_cast<double>(c.skins[0].joints.size());
}
BENCHMARK(smartMapper1000Bones)->Unit(benchmark::kMillisecond);

void meepMapper1000Bones(benchmark::State& state)
{
    const Character& c = thousandBoneCharacter();
    for (auto _ : state) {
        BoneMapping mapping = mapBones(c, MappingAlgorithm::Meep);
        benchmark::DoNotOptimize(mapping);
    }
}
BENCHMARK(meepMapper1000Bones)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
