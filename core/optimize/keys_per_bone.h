#pragma once
// Keys per bone, for the reduction preview's chart: a reduction's statistics summed per target node over
// every clip and every path (translation, rotation, scale, weights), the nodes with the most keys first.

#include "core/optimize/optimize_stats.h"

#include <cstdint>
#include <string>
#include <vector>

namespace rigscope {

struct BoneKeyCounts {
    int node = -1;                // target node index in the file
    std::string name;             // that node's name (may be empty)
    std::uint64_t keysBefore = 0; // keys, over every clip and path
    std::uint64_t keysAfter = 0;  // keys the reduction rule keeps (TrackStats::keysAfter)
    std::uint64_t fileKeysAfter = 0; // keys the written file stores (TrackStats::fileKeysAfter)
    std::uint64_t tracks = 0;        // tracks summed
};

// The `limit` nodes with the most keys before the reduction (ties: lower node index first), each with its
// totals. Tracks without a target node (node < 0) are not counted. limit 0: every node.
std::vector<BoneKeyCounts> largestBonesByKeys(const FileStats& stats, std::size_t limit);

} // namespace rigscope
