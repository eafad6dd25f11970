#include "core/optimize/keys_per_bone.h"

#include <algorithm>
#include <unordered_map>

namespace rigscope {

std::vector<BoneKeyCounts> largestBonesByKeys(const FileStats& stats, std::size_t limit)
{
    std::vector<BoneKeyCounts> bones;
    std::unordered_map<int, std::size_t> slot; // node -> index in bones
    for (const ClipStats& clip : stats.clips)
        for (const TrackStats& track : clip.tracks) {
            if (track.node < 0)
                continue;
            const auto [it, added] = slot.try_emplace(track.node, bones.size());
            if (added)
                bones.push_back(BoneKeyCounts{track.node, track.nodeName, 0, 0, 0, 0});
            BoneKeyCounts& bone = bones[it->second];
            bone.keysBefore += track.keysBefore;
            bone.keysAfter += track.keysAfter;
            bone.fileKeysAfter += track.fileKeysAfter;
            ++bone.tracks;
        }
    const auto larger = [](const BoneKeyCounts& a, const BoneKeyCounts& b) {
        return a.keysBefore != b.keysBefore ? a.keysBefore > b.keysBefore : a.node < b.node;
    };
    if (limit > 0 && limit < bones.size()) {
        std::partial_sort(bones.begin(), bones.begin() + std::ptrdiff_t(limit), bones.end(), larger);
        bones.resize(limit);
    } else {
        std::sort(bones.begin(), bones.end(), larger);
    }
    return bones;
}

} // namespace rigscope
