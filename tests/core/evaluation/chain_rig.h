#pragma once
// A small rig for the viewing tests: a weighted chain of four joints going up +Y (0.25 apart), an
// unweighted end bone 0.1 above the chain's tip, an unweighted IK target 1 away from the chain's root with
// a pole under it, and a skinned mesh of two vertices per chain joint (weight 1 on that joint), plus one
// vertex following joint 1 with weight 0.05 only (the rest on joint 0).

#include "core/rig/character.h"

#include <glm/gtc/matrix_transform.hpp>

namespace rigscope::test {

struct ChainRig {
    Character character;
    // Node indices.
    static constexpr int kRoot = 0, kChain1 = 1, kChain2 = 2, kChain3 = 3, kEnd = 4, kIkTarget = 5, kPole = 6,
                         kMeshNode = 7;
    static constexpr float kBone = 0.25f;
};

inline ChainRig makeChainRig(bool weighted = true)
{
    ChainRig rig;
    Character& c = rig.character;
    c.sourcePath = "chain_rig.glb";
    struct Spec {
        const char* name;
        int parent;
        glm::vec3 t;
    };
    const Spec specs[] = {{"root", -1, {0, 0, 0}},
                          {"chain1", 0, {0, ChainRig::kBone, 0}},
                          {"chain2", 1, {0, ChainRig::kBone, 0}},
                          {"chain3", 2, {0, ChainRig::kBone, 0}},
                          {"chain3_end", 3, {0, 0.1f, 0}},
                          {"ik_target", 0, {0, 0, 1.0f}},
                          {"ik_pole", 5, {0, 0.05f, 0}},
                          {"mesh", -1, {0, 0, 0}}};
    for (const Spec& spec : specs) {
        Node node;
        node.name = spec.name;
        node.parent = spec.parent;
        node.rest.translation = spec.t;
        c.nodes.push_back(node);
    }
    for (int i = 0; i < int(c.nodes.size()); ++i)
        if (c.nodes[std::size_t(i)].parent >= 0)
            c.nodes[std::size_t(c.nodes[std::size_t(i)].parent)].children.push_back(i);
    c.sceneRoots = {0, ChainRig::kMeshNode};

    Skin skin;
    skin.name = "skin";
    skin.joints = {0, 1, 2, 3, 4, 5, 6};
    for (int node : skin.joints) {
        glm::vec3 world(0.0f);
        for (int n = node; n >= 0; n = c.nodes[std::size_t(n)].parent)
            world += c.nodes[std::size_t(n)].rest.translation;
        skin.inverseBindMatrices.push_back(glm::translate(glm::mat4(1.0f), -world));
    }
    c.skins.push_back(skin);

    Mesh mesh;
    mesh.name = "chain";
    Primitive primitive;
    for (int joint = 0; joint < 4; ++joint)
        for (float side : {-0.05f, 0.05f}) {
            primitive.positions.push_back(glm::vec3(side, ChainRig::kBone * float(joint) + 0.1f, 0.0f));
            primitive.normals.push_back(glm::vec3(0, 0, 1));
            primitive.joints.push_back(glm::u16vec4(std::uint16_t(joint), 0, 0, 0));
            primitive.weights.push_back(weighted ? glm::vec4(1, 0, 0, 0) : glm::vec4(0));
        }
    // Mostly the root's, a little chain1's: beside the chain, far out on -X.
    primitive.positions.push_back(glm::vec3(-0.6f, 0.2f, 0.0f));
    primitive.normals.push_back(glm::vec3(0, 0, 1));
    primitive.joints.push_back(glm::u16vec4(0, 1, 0, 0));
    primitive.weights.push_back(weighted ? glm::vec4(0.95f, 0.05f, 0, 0) : glm::vec4(0));
    primitive.indices = {0, 1, 2, 2, 3, 4, 4, 5, 6, 6, 7, 8};
    primitive.influences = 4;
    mesh.primitives.push_back(primitive);
    c.meshes.push_back(mesh);
    c.nodes[ChainRig::kMeshNode].mesh = 0;
    c.nodes[ChainRig::kMeshNode].skin = 0;
    return rig;
}

} // namespace rigscope::test
