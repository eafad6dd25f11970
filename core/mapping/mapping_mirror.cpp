#include "core/mapping/mapping_mirror.h"

namespace rigscope {

std::vector<MirroredBone> mirrorSides(const BoneMapping& mapping)
{
    std::vector<MirroredBone> changed;
    for (std::size_t j = 0; j < mapping.bones.size(); ++j) {
        const BoneAssignment& bone = mapping.bones[j];
        const std::optional<HumanBone> human = bone.human();
        if (!human || sideOf(*human) == BodySide::Center)
            continue;
        MirroredBone swapped{int(j), {}};
        swapped.after.setHuman(mirrored(*human));
        swapped.after.confidence = bone.confidence;
        swapped.after.setByHand = true;
        changed.push_back(swapped);
    }
    return changed;
}

} // namespace rigscope
