#include "core/mapping/bone_mapping.h"

#include "core/mapping/meep_mapper.h"
#include "core/mapping/skeleton_analysis.h"
#include "core/mapping/smart_mapper.h"

#include <cassert>

namespace rigscope {

const char* toString(MappingAlgorithm algorithm)
{
    switch (algorithm) {
    case MappingAlgorithm::Smart: return "smart";
    case MappingAlgorithm::Meep: return "meep";
    }
    return "?";
}

std::optional<MappingAlgorithm> parseMappingAlgorithm(std::string_view text)
{
    if (text == "smart")
        return MappingAlgorithm::Smart;
    if (text == "meep")
        return MappingAlgorithm::Meep;
    return std::nullopt;
}

int BoneMapping::jointOf(HumanoidBoneType type) const
{
    for (std::size_t i = 0; i < bones.size(); ++i) {
        if (bones[i].type == type)
            return static_cast<int>(i);
    }
    return -1;
}

std::vector<HumanoidBoneType> BoneMapping::missingTypes() const
{
    std::vector<bool> present(kHumanoidBoneTypeCount, false);
    for (const BoneAssignment& bone : bones) {
        if (bone.type)
            present[static_cast<std::size_t>(toIndex(*bone.type))] = true;
    }
    std::vector<HumanoidBoneType> missing;
    for (HumanoidBoneType type : allHumanoidBoneTypes()) {
        if (!present[static_cast<std::size_t>(toIndex(type))])
            missing.push_back(type);
    }
    return missing;
}

int BoneMapping::jointOf(HumanBone bone) const
{
    for (std::size_t i = 0; i < bones.size(); ++i) {
        if (bones[i].human() == bone)
            return static_cast<int>(i);
    }
    return -1;
}

std::vector<HumanBone> BoneMapping::missingSecondTier() const
{
    std::vector<bool> present(kHumanBoneCount, false);
    for (const BoneAssignment& bone : bones) {
        if (bone.secondTier)
            present[static_cast<std::size_t>(toIndex(*bone.secondTier))] = true;
    }
    std::vector<HumanBone> missing;
    for (int i = kHumanoidBoneTypeCount; i < kHumanBoneCount; ++i) {
        if (!present[static_cast<std::size_t>(i)])
            missing.push_back(static_cast<HumanBone>(i));
    }
    return missing;
}

BoneMapping mapBones(const Character& character, MappingAlgorithm algorithm, int skin)
{
    BoneMapping mapping;
    mapping.skin = skin;
    mapping.algorithm = algorithm;
    if (character.skins.empty())
        return mapping;
    assert(skin >= 0 && static_cast<std::size_t>(skin) < character.skins.size());
    if (algorithm == MappingAlgorithm::Meep) {
        const Skin& s = character.skins[static_cast<std::size_t>(skin)];
        std::vector<std::string> names;
        names.reserve(s.joints.size());
        for (int node : s.joints) {
            const bool valid = node >= 0 && static_cast<std::size_t>(node) < character.nodes.size();
            names.push_back(valid ? character.nodes[static_cast<std::size_t>(node)].name : std::string());
        }
        mapping.bones = mapNamesMeep(names);
        return mapping;
    }
    SmartMappingResult smart = mapSkeletonSmart(buildSkeletonView(character, skin));
    mapping.bones = std::move(smart.bones);
    mapping.findings = std::move(smart.findings);
    return mapping;
}

} // namespace rigscope
