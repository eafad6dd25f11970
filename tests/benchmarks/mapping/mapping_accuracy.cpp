// rigscope-mapping-benchmark: precision and recall of the smart and the seed-compatible mappers on the
// committed benchmark rigs (tests/core/mapping/rigs), each named and in two anonymised variants (names
// replaced by Bone.NNN / jointNN, joint and children orders shuffled).
//   rigscope-mapping-benchmark [--errors] [--variants N]
//     --errors      list every wrong bone of the smart mapper
//     --variants N  anonymised variants per rig (default 2; each turned, scaled and shuffled differently)

#include "benchmark_rig.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

using namespace rigscope;
using namespace rigscope::bench;

int main(int argc, char** argv)
{
    bool showErrors = false;
    unsigned variantCount = 2;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--errors") == 0) {
            showErrors = true;
        } else if (std::strcmp(argv[i], "--variants") == 0 && i + 1 < argc) {
            variantCount = unsigned(std::strtoul(argv[++i], nullptr, 10));
        } else {
            std::fprintf(stderr,
                         "rigscope-mapping-benchmark: usage: rigscope-mapping-benchmark [--errors] [--variants N]\n");
            return 2;
        }
    }
    MappingScore smartNamed, smartAnon, meepNamed, meepAnon, tier2Named, tier2Anon;
    // The held-out rigs (`heldout yes`) again on their own: conventions written after the mapper was tuned.
    MappingScore heldSmartNamed, heldSmartAnon, heldMeepNamed, heldMeepAnon, heldTier2Named, heldTier2Anon;
    std::printf("%-34s %6s %9s %9s %9s %9s %9s %9s\n", "rig", "bones", "smart P", "smart R", "meep P", "meep R",
                "tier2 P", "tier2 R");
    int failures = 0;
    for (const std::string& path : rigPaths()) {
        Result<BenchmarkRig> loaded = loadBenchmarkRig(path);
        if (!loaded) {
            std::fprintf(stderr, "rigscope-mapping-benchmark: %s\n", loaded.error().toString().c_str());
            ++failures;
            continue;
        }
        std::vector<BenchmarkRig> variants = {loaded.value()};
        for (unsigned seed = 1; seed <= variantCount; ++seed)
            variants.push_back(anonymised(loaded.value(), seed));
        for (const BenchmarkRig& rig : variants) {
            const BoneMapping smart = mapBones(rig.character, MappingAlgorithm::Smart);
            const BoneMapping meep = mapBones(rig.character, MappingAlgorithm::Meep);
            const MappingScore s = scoreMapping(smart, rig);
            const MappingScore m = scoreMapping(meep, rig);
            const MappingScore t = scoreSecondTier(smart, rig);
            (rig.anonymous ? tier2Anon : tier2Named) += t;
            (rig.anonymous ? smartAnon : smartNamed) += s;
            (rig.anonymous ? meepAnon : meepNamed) += m;
            if (rig.heldOut) {
                (rig.anonymous ? heldTier2Anon : heldTier2Named) += t;
                (rig.anonymous ? heldSmartAnon : heldSmartNamed) += s;
                (rig.anonymous ? heldMeepAnon : heldMeepNamed) += m;
            }
            if (rig.anonymous && variantCount > 2 && !showErrors)
                continue; // many variants: totals only
            std::printf("%-34s %6zu %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f\n", rig.key.c_str(), rig.truth.size(),
                        s.precision(), s.recall(), m.precision(), m.recall(), t.precision(), t.recall());
            if (showErrors) {
                for (const std::string& error : mappingErrors(smart, rig))
                    std::printf("    %s\n", error.c_str());
                for (const std::string& error : secondTierErrors(smart, rig))
                    std::printf("    tier 2: %s\n", error.c_str());
                if (!rig.anonymous) {
                    for (const std::string& finding : smart.findings)
                        std::printf("    finding: %s\n", finding.c_str());
                }
            }
        }
    }
    std::printf("\n%-34s %9s %9s %9s %9s %9s %9s\n", "overall", "smart P", "smart R", "meep P", "meep R", "tier2 P",
                "tier2 R");
    std::printf("%-34s %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f\n", "named rigs", smartNamed.precision(),
                smartNamed.recall(), meepNamed.precision(), meepNamed.recall(), tier2Named.precision(),
                tier2Named.recall());
    std::printf("%-34s %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f\n", "anonymous rigs", smartAnon.precision(),
                smartAnon.recall(), meepAnon.precision(), meepAnon.recall(), tier2Anon.precision(), tier2Anon.recall());
    std::printf("%-34s %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f\n", "held-out rigs, named", heldSmartNamed.precision(),
                heldSmartNamed.recall(), heldMeepNamed.precision(), heldMeepNamed.recall(), heldTier2Named.precision(),
                heldTier2Named.recall());
    std::printf("%-34s %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f\n", "held-out rigs, anonymous", heldSmartAnon.precision(),
                heldSmartAnon.recall(), heldMeepAnon.precision(), heldMeepAnon.recall(), heldTier2Anon.precision(),
                heldTier2Anon.recall());
    return failures == 0 ? 0 : 3;
}
