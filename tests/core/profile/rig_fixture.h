#pragma once
// Characters and mappings built by hand, so that profile tests do not depend on any mapper's choices.

#include "core/mapping/bone_mapping.h"
#include "core/rig/character.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rigscope::test {

// One skin whose joints are new nodes with these names, chained (each the child of the previous one) and a
// skinned mesh node at the end, as a scene root beside the chain.
inline Character characterWithJoints(const std::vector<std::string>& names)
{
    Character character;
    character.sourcePath = "fixture.glb";
    Skin skin;
    for (std::size_t i = 0; i < names.size(); ++i) {
        Node node;
        node.name = names[i];
        node.parent = i == 0 ? -1 : int(i) - 1;
        if (i > 0)
            character.nodes[i - 1].children.push_back(int(i));
        character.nodes.push_back(node);
        skin.joints.push_back(int(i));
    }
    skin.inverseBindMatrices.assign(names.size(), glm::mat4(1.0f));
    character.skins.push_back(skin);
    character.meshes.push_back(Mesh{"body", {}});
    Node body;
    body.name = "body";
    body.mesh = 0;
    body.skin = 0;
    character.nodes.push_back(body);
    if (!names.empty())
        character.sceneRoots.push_back(0);
    character.sceneRoots.push_back(int(character.nodes.size()) - 1);
    return character;
}

using TypedName = std::pair<std::string, std::optional<HumanoidBoneType>>;

// A mapping of skin 0 with the given type per joint (nullopt = none); confidences 0.5 for typed bones.
inline BoneMapping mappingWithTypes(const std::vector<std::optional<HumanoidBoneType>>& types,
                                    MappingAlgorithm algorithm = MappingAlgorithm::Smart)
{
    BoneMapping mapping;
    mapping.algorithm = algorithm;
    for (const std::optional<HumanoidBoneType>& type : types)
        mapping.bones.push_back(BoneAssignment{type, type ? 0.5f : 0.0f, false});
    return mapping;
}

} // namespace rigscope::test
