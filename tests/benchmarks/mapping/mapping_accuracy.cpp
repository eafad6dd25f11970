// rigscope-mapping-benchmark: precision and recall of the smart and the seed-compatible mappers on the
// committed benchmark rigs (tests/core/mapping/rigs), each named and in two anonymised variants (names
// replaced by Bone.NNN / jointNN, joint and children orders shuffled).
//   rigscope-mapping-benchmark [--errors]   (--errors lists every wrong bone of the smart mapper)

#include "benchmark_rig.h"

#include <cstdio>
#include <cstring>

using namespace rigscope;
using namespace rigscope::bench;

int main(int argc, char** argv)
{
    const bool showErrors = argc > 1 && std::strcmp(argv[1], "--errors") == 0;
    MappingScore smartNamed, smartAnon, meepNamed, meepAnon;
    std::printf("%-34s %6s %9s %9s %9s %9s\n", "rig", "bones", "smart P", "smart R", "meep P", "meep R");
    int failures = 0;
    for (const std::string& path : rigPaths()) {
        Result<BenchmarkRig> loaded = loadBenchmarkRig(path);
        if (!loaded) {
            std::fprintf(stderr, "rigscope-mapping-benchmark: %s\n", loaded.error().toString().c_str());
            ++failures;
            continue;
        }
        const std::vector<BenchmarkRig> variants = {loaded.value(), anonymised(loaded.value(), 1),
                                                    anonymised(loaded.value(), 2)};
        for (const BenchmarkRig& rig : variants) {
            const BoneMapping smart = mapBones(rig.character, MappingAlgorithm::Smart);
            const BoneMapping meep = mapBones(rig.character, MappingAlgorithm::Meep);
            const MappingScore s = scoreMapping(smart, rig);
            const MappingScore m = scoreMapping(meep, rig);
            (rig.anonymous ? smartAnon : smartNamed) += s;
            (rig.anonymous ? meepAnon : meepNamed) += m;
            std::printf("%-34s %6zu %9.3f %9.3f %9.3f %9.3f\n", rig.key.c_str(), rig.truth.size(), s.precision(),
                        s.recall(), m.precision(), m.recall());
            if (showErrors) {
                for (const std::string& error : mappingErrors(smart, rig))
                    std::printf("    %s\n", error.c_str());
            }
        }
    }
    std::printf("\n%-34s %9s %9s %9s %9s\n", "overall", "smart P", "smart R", "meep P", "meep R");
    std::printf("%-34s %9.3f %9.3f %9.3f %9.3f\n", "named rigs", smartNamed.precision(), smartNamed.recall(),
                meepNamed.precision(), meepNamed.recall());
    std::printf("%-34s %9.3f %9.3f %9.3f %9.3f\n", "anonymous rigs", smartAnon.precision(), smartAnon.recall(),
                meepAnon.precision(), meepAnon.recall());
    return failures == 0 ? 0 : 3;
}
