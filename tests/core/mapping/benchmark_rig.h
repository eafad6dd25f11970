#pragma once
// The mapping benchmark rigs (rigs/*.rig, written by rigs/generate_rigs.py; the format is documented
// there), loaded as Characters with ground truth, and scored. Shared by test_mapping_smart and
// rigscope-mapping-benchmark so both measure the same thing.

#include "core/common/result.h"
#include "core/mapping/bone_mapping.h"
#include "core/rig/character.h"

#include <optional>
#include <string>
#include <vector>

namespace rigscope::bench {

struct BenchmarkRig {
    std::string key;        // file name without .rig
    std::string convention; // what the rig reproduces
    bool anonymous = false;
    bool heldOut = false; // `heldout yes`: written after the mapper was tuned, reported apart by the benchmark
    Character character;  // one skin (skins[0]); one skinned mesh with a vertex per weighted joint
    std::vector<std::optional<HumanoidBoneType>> truth;    // per skin joint
    std::vector<std::optional<HumanBone>> secondTierTruth; // per skin joint: fingers, eyes, jaw (tier 2 only)
    std::vector<std::string> originalNames;                // per skin joint: the name before anonymising
};

// The folder of the committed rigs (from RIGSCOPE_SOURCE_DIR).
std::string rigFolder();
// *.rig files of that folder, sorted by name.
std::vector<std::string> rigPaths();

// Errors name the file and line ("rigs/x.rig: line 12: unknown parent 'Hips'").
Result<BenchmarkRig> loadBenchmarkRig(const std::string& path);
// rigs/<key>.rig; a committed rig that does not load is a broken test tree (qFatal).
BenchmarkRig loadCommittedRig(const std::string& key);
// The joint whose original (pre-anonymising) name is `name`, or -1.
int jointNamed(const BenchmarkRig& rig, const std::string& name);

// The same rig with every name replaced (`Bone.001`... or `joint12`... depending on the seed), the joints,
// nodes and children orders shuffled, and the whole rig turned about a random axis and scaled by 0.01..100
// through its armature node; all deterministic in the seed.
BenchmarkRig anonymised(const BenchmarkRig& rig, unsigned seed);

struct MappingScore {
    int correct = 0;  // assigned the ground-truth type
    int assigned = 0; // bones given a type
    int expected = 0; // bones with a ground-truth type
    double precision() const { return assigned == 0 ? 1.0 : double(correct) / assigned; }
    double recall() const { return expected == 0 ? 1.0 : double(correct) / expected; }
    MappingScore& operator+=(const MappingScore& other);
};

MappingScore scoreMapping(const BoneMapping& mapping, const BenchmarkRig& rig);
// The same over the second tier only (BoneAssignment::secondTier against secondTierTruth).
MappingScore scoreSecondTier(const BoneMapping& mapping, const BenchmarkRig& rig);

// "name: got X, expected Y" for every wrong or missing bone (for test failure messages).
std::vector<std::string> mappingErrors(const BoneMapping& mapping, const BenchmarkRig& rig);
std::vector<std::string> secondTierErrors(const BoneMapping& mapping, const BenchmarkRig& rig);

} // namespace rigscope::bench
