#include "core/mapping/meep_mapper.h"

#include "core/mapping/levenshtein.h"

#include <algorithm>
#include <cstdint>

namespace rigscope {

std::u16string longestCommonPrefix(const std::vector<std::u16string>& names)
{
    if (names.empty())
        return {};
    std::size_t length = names.front().size();
    for (const std::u16string& name : names) {
        std::size_t common = 0;
        while (common < length && common < name.size() && name[common] == names.front()[common])
            ++common;
        length = common;
    }
    return names.front().substr(0, length);
}

std::vector<BoneAssignment> mapNamesMeep(const std::vector<std::string>& names)
{
    std::vector<BoneAssignment> result(names.size());
    if (names.empty())
        return result;

    std::vector<std::u16string> stripped;
    stripped.reserve(names.size());
    for (const std::string& name : names)
        stripped.push_back(toUtf16(name));
    const std::size_t prefix = longestCommonPrefix(stripped).size();
    for (std::u16string& name : stripped)
        name.erase(0, prefix);

    struct Pair {
        int distance;
        int type;
        int name;
    };
    std::vector<Pair> pairs;
    pairs.reserve(names.size() * kHumanoidBoneTypeCount);
    for (HumanoidBoneType type : allHumanoidBoneTypes()) {
        const std::u16string typeText = toUtf16(toString(type));
        for (std::size_t n = 0; n < stripped.size(); ++n)
            pairs.push_back({levenshteinDistance(typeText, stripped[n]), toIndex(type), static_cast<int>(n)});
    }
    // The seed pops the smallest distance from the end of a stable descending sort of type-major pairs:
    // among equal distances that is the larger type index, then the larger name index.
    std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
        if (a.distance != b.distance)
            return a.distance < b.distance;
        if (a.type != b.type)
            return a.type > b.type;
        return a.name > b.name;
    });

    std::vector<std::uint8_t> typeTaken(kHumanoidBoneTypeCount, 0);
    std::vector<std::uint8_t> nameTaken(names.size(), 0);
    int assigned = 0;
    const int limit = std::min<int>(kHumanoidBoneTypeCount, static_cast<int>(names.size()));
    for (const Pair& pair : pairs) {
        if (assigned == limit)
            break;
        if (typeTaken[static_cast<std::size_t>(pair.type)] || nameTaken[static_cast<std::size_t>(pair.name)])
            continue;
        typeTaken[static_cast<std::size_t>(pair.type)] = 1;
        nameTaken[static_cast<std::size_t>(pair.name)] = 1;
        ++assigned;
        const auto type = static_cast<HumanoidBoneType>(pair.type);
        const std::size_t longest =
            std::max(toString(type).size(), stripped[static_cast<std::size_t>(pair.name)].size());
        BoneAssignment& out = result[static_cast<std::size_t>(pair.name)];
        out.type = type;
        out.confidence = 1.0f - static_cast<float>(pair.distance) / static_cast<float>(longest);
        out.confidence = std::clamp(out.confidence, 0.0f, 1.0f);
    }
    return result;
}

} // namespace rigscope
