#include "core/mapping/hand_edit_transfer.h"

#include <unordered_map>

namespace rigscope {

namespace {

const Skin* skinOf(const Character& character, const BoneMapping& mapping)
{
    if (mapping.skin < 0 || std::size_t(mapping.skin) >= character.skins.size())
        return nullptr;
    return &character.skins[std::size_t(mapping.skin)];
}

std::string jointName(const Character& character, int node)
{
    return node >= 0 && std::size_t(node) < character.nodes.size() ? character.nodes[std::size_t(node)].name
                                                                   : std::string();
}

} // namespace

std::vector<HandEdit> collectHandEdits(const Character& character, const BoneMapping& mapping,
                                       const BoneMapping* automatic)
{
    std::vector<HandEdit> edits;
    const Skin* skin = skinOf(character, mapping);
    if (!skin)
        return edits;
    const bool compare = automatic && automatic->bones.size() == mapping.bones.size();
    for (std::size_t j = 0; j < mapping.bones.size() && j < skin->joints.size(); ++j)
        if (mapping.bones[j].setByHand || (compare && mapping.bones[j].human() != automatic->bones[j].human()))
            edits.push_back({jointName(character, skin->joints[j]), mapping.bones[j]});
    return edits;
}

HandEditTransfer applyHandEdits(const Character& character, BoneMapping& mapping, const std::vector<HandEdit>& edits)
{
    HandEditTransfer transfer;
    const Skin* skin = skinOf(character, mapping);
    std::unordered_map<std::string, std::size_t> jointByName;
    if (skin)
        for (std::size_t j = 0; j < skin->joints.size() && j < mapping.bones.size(); ++j) {
            const std::string name = jointName(character, skin->joints[j]);
            if (!name.empty())
                jointByName.emplace(name, j); // the first joint of a name wins
        }
    for (const HandEdit& edit : edits) {
        const auto found = edit.joint.empty() ? jointByName.end() : jointByName.find(edit.joint);
        if (found == jointByName.end()) {
            transfer.dropped.push_back(edit.joint);
            continue;
        }
        const std::size_t joint = found->second;
        if (const std::optional<HumanBone> bone = edit.assignment.human())
            for (std::size_t k = 0; k < mapping.bones.size(); ++k)
                if (k != joint && mapping.bones[k].human() == bone && !mapping.bones[k].setByHand)
                    mapping.bones[k] = BoneAssignment{};
        mapping.bones[joint] = edit.assignment;
        transfer.kept.push_back(edit.joint);
    }
    return transfer;
}

} // namespace rigscope
