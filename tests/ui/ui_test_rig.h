#pragma once
// A small humanoid built in memory for the UI tests: an unskinned "Armature" root above the joints (so
// the joint tree must skip it), a spine chain, one arm and one leg, a skinned box mesh and one clip.

#include "core/rig/character.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

namespace rigscope::test {

// One node of a hand-written rig: its name, its parent's node index (-1 for a root) and rest translation.
struct RigNodeSpec {
    const char* name;
    int parent;
    glm::vec3 t;
};

// Appends the nodes to `c` in order, with their children lists filled in.
template <std::size_t N> inline void addRigNodes(Character& c, const RigNodeSpec (&specs)[N])
{
    for (const RigNodeSpec& spec : specs) {
        Node node;
        node.name = spec.name;
        node.parent = spec.parent;
        node.rest.translation = spec.t;
        c.nodes.push_back(node);
    }
    for (int i = 0; i < static_cast<int>(c.nodes.size()); ++i) {
        if (c.nodes[std::size_t(i)].parent >= 0)
            c.nodes[std::size_t(c.nodes[std::size_t(i)].parent)].children.push_back(i);
    }
}

inline Character makeUiTestRig()
{
    Character c;
    c.sourcePath = "ui_test_rig.glb";
    const RigNodeSpec specs[] = {
        {"Armature", -1, {0, 0, 0}},         // 0, not a joint
        {"pelvis", 0, {0, 1.0f, 0}},         // 1 -> joint 0
        {"spine_01", 1, {0, 0.1f, 0}},       // 2 -> joint 1
        {"spine_02", 2, {0, 0.2f, 0}},       // 3 -> joint 2
        {"neck_01", 3, {0, 0.25f, 0}},       // 4 -> joint 3
        {"head", 4, {0, 0.1f, 0}},           // 5 -> joint 4
        {"clavicle_l", 3, {0.05f, 0.2f, 0}}, // 6 -> joint 5
        {"upperarm_l", 6, {0.15f, 0, 0}},    // 7 -> joint 6
        {"lowerarm_l", 7, {0.28f, 0, 0}},    // 8 -> joint 7
        {"hand_l", 8, {0.25f, 0, 0}},        // 9 -> joint 8
        {"thigh_l", 1, {0.1f, -0.05f, 0}},   // 10 -> joint 9
        {"calf_l", 10, {0, -0.45f, 0}},      // 11 -> joint 10
        {"foot_l", 11, {0, -0.45f, 0}},      // 12 -> joint 11
        {"Body", 0, {0, 0, 0}},              // 13, instances the mesh
    };
    addRigNodes(c, specs);
    c.sceneRoots = {0};

    Skin skin;
    skin.name = "skin";
    for (int node = 1; node <= 12; ++node)
        skin.joints.push_back(node);
    // Inverse bind matrices: the inverse of each joint's rest world matrix.
    std::vector<glm::mat4> world(c.nodes.size());
    for (std::size_t i = 0; i < c.nodes.size(); ++i) {
        const glm::mat4 local = glm::translate(glm::mat4(1.0f), c.nodes[i].rest.translation);
        world[i] = c.nodes[i].parent < 0 ? local : world[std::size_t(c.nodes[i].parent)] * local;
    }
    for (int node : skin.joints)
        skin.inverseBindMatrices.push_back(glm::inverse(world[std::size_t(node)]));
    skin.skeleton = 1;
    c.skins.push_back(skin);

    // A box around the torso, bound to the pelvis (joint 0) and spine_02 (joint 2).
    Mesh mesh;
    mesh.name = "body";
    Primitive primitive;
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 p((i & 1) ? 0.2f : -0.2f, (i & 2) ? 1.6f : 0.9f, (i & 4) ? 0.12f : -0.12f);
        primitive.positions.push_back(p);
        primitive.normals.push_back(glm::normalize(p - glm::vec3(0, 1.25f, 0)));
        primitive.joints.push_back((i & 2) ? glm::u16vec4(2, 0, 0, 0) : glm::u16vec4(0, 2, 0, 0));
        primitive.weights.push_back(glm::vec4(0.75f, 0.25f, 0, 0));
    }
    primitive.indices = {0, 1, 3, 0, 3, 2, 4, 6, 7, 4, 7, 5, 0, 4, 5, 0, 5, 1,
                         2, 3, 7, 2, 7, 6, 0, 2, 6, 0, 6, 4, 1, 5, 7, 1, 7, 3};
    primitive.influences = 4;
    mesh.primitives.push_back(primitive);
    c.meshes.push_back(mesh);
    c.nodes[13].mesh = 0;
    c.nodes[13].skin = 0;

    // A clip bending the spine: two rotation keys on spine_01.
    Clip clip;
    clip.name = "bend";
    Channel channel;
    channel.targetNode = 2;
    channel.path = AnimationPath::Rotation;
    channel.interpolation = Interpolation::Linear;
    channel.components = 4;
    channel.times = {0.0f, 1.0f};
    const glm::quat bent = glm::angleAxis(0.8f, glm::vec3(1, 0, 0));
    channel.values = {0, 0, 0, 1, bent.x, bent.y, bent.z, bent.w};
    clip.channels.push_back(channel);
    c.clips.push_back(clip);
    return c;
}

} // namespace rigscope::test
