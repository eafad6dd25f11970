#include "tests/core/evaluation/evaluation_rigs.h"

#include "tests/core/skinning/random_rig.h"

namespace rigscope::test {

Character evaluationCharacter(int meshes, std::uint32_t seed, int vertices)
{
    RandomRigOptions options;
    options.seed = seed;
    options.meshCount = meshes;
    options.vertexCount = vertices;
    options.jointCount = 12;
    return makeRandomCharacter(options);
}

int addRigidBox(Character& character, int parent, const glm::vec3& offset, float half)
{
    Primitive box;
    for (int corner = 0; corner < 8; ++corner)
        box.positions.push_back(
            offset + glm::vec3(corner & 1 ? half : -half, corner & 2 ? half : -half, corner & 4 ? half : -half));
    box.indices = {0, 1, 2, 1, 3, 2, 4, 6, 5, 5, 6, 7};
    Mesh mesh;
    mesh.name = "rigid";
    mesh.primitives.push_back(box);
    character.meshes.push_back(mesh);
    Node node;
    node.name = "rigid" + std::to_string(character.nodes.size());
    node.parent = parent;
    node.mesh = int(character.meshes.size()) - 1;
    character.nodes.push_back(node);
    const int index = int(character.nodes.size()) - 1;
    if (parent >= 0)
        character.nodes[std::size_t(parent)].children.push_back(index);
    else
        character.sceneRoots.push_back(index);
    return index;
}

Character overflowingCharacter(std::uint32_t seed)
{
    Character character = evaluationCharacter(1, seed);
    character.meshes[0].primitives[0].positions.set(7, glm::vec3(3e38f));
    character.nodes[std::size_t(character.skins[0].joints[0])].rest.scale = glm::vec3(10.0f);
    return character;
}

} // namespace rigscope::test
