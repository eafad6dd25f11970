#pragma once
// Small skinned rigs for the profile, extras and `map` CLI tests: a joint hierarchy with rest translations,
// one skinned mesh (a triangle per joint, fully weighted to it), inverse bind matrices, and optionally a
// clip. Built with tests/support's FixtureBuilder, so tests can still edit the model (extras) before
// writing it. Include <tiny_gltf.h> before this header.

#include "tests/support/test_support.h"

#include <array>
#include <string>
#include <vector>

namespace rigscope::test {

struct FixtureJoint {
    std::string name;
    int parent = -1; // index into the joint list; must come before the child
    std::array<float, 3> translation{0.0f, 0.0f, 0.0f};
};

struct SkinnedFixture {
    std::vector<int> jointNodes; // node index of each joint, in joint (skin) order
    int meshNode = -1;
    int skin = -1;
};

inline SkinnedFixture buildSkinnedFixture(FixtureBuilder& builder, const std::vector<FixtureJoint>& joints,
                                          bool withClip = true)
{
    SkinnedFixture fixture;
    tinygltf::Model& model = builder.model();
    std::vector<std::array<float, 3>> world;
    for (const FixtureJoint& joint : joints) {
        const int parentNode = joint.parent < 0 ? -1 : fixture.jointNodes[std::size_t(joint.parent)];
        fixture.jointNodes.push_back(builder.addNode(
            joint.name, parentNode, {joint.translation[0], joint.translation[1], joint.translation[2]}));
        std::array<float, 3> w = joint.translation;
        if (joint.parent >= 0) {
            for (int k = 0; k < 3; ++k)
                w[std::size_t(k)] += world[std::size_t(joint.parent)][std::size_t(k)];
        }
        world.push_back(w);
    }

    std::vector<float> positions;
    std::vector<std::uint16_t> jointIndices;
    std::vector<float> weights;
    std::vector<float> inverseBinds;
    for (std::size_t j = 0; j < joints.size(); ++j) {
        const std::array<float, 3>& w = world[j];
        const float corners[3][3] = {{0.0f, 0.0f, 0.0f}, {0.05f, 0.0f, 0.0f}, {0.0f, 0.05f, 0.0f}};
        for (const auto& c : corners) {
            positions.insert(positions.end(), {w[0] + c[0], w[1] + c[1], w[2] + c[2]});
            jointIndices.insert(jointIndices.end(), {std::uint16_t(j), 0, 0, 0});
            weights.insert(weights.end(), {1.0f, 0.0f, 0.0f, 0.0f});
        }
        // Translation-only rest pose: the inverse bind matrix undoes the joint's world translation.
        inverseBinds.insert(inverseBinds.end(), {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -w[0], -w[1], -w[2], 1});
    }
    const int positionAccessor = builder.addFloats(positions, TINYGLTF_TYPE_VEC3);
    std::vector<double> lo(3, 1e30), hi(3, -1e30);
    for (std::size_t i = 0; i < positions.size(); ++i) {
        lo[i % 3] = std::min(lo[i % 3], double(positions[i]));
        hi[i % 3] = std::max(hi[i % 3], double(positions[i]));
    }
    model.accessors[std::size_t(positionAccessor)].minValues = lo;
    model.accessors[std::size_t(positionAccessor)].maxValues = hi;
    const int jointAccessor = builder.addAccessor(jointIndices.data(), jointIndices.size() / 4,
                                                  TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4);
    const int weightAccessor = builder.addFloats(weights, TINYGLTF_TYPE_VEC4);
    const int inverseBindAccessor = builder.addFloats(inverseBinds, TINYGLTF_TYPE_MAT4);

    tinygltf::Primitive primitive;
    primitive.attributes["POSITION"] = positionAccessor;
    primitive.attributes["JOINTS_0"] = jointAccessor;
    primitive.attributes["WEIGHTS_0"] = weightAccessor;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Mesh mesh;
    mesh.name = "body";
    mesh.primitives.push_back(primitive);
    model.meshes.push_back(mesh);

    tinygltf::Skin skin;
    skin.name = "skin";
    skin.joints = fixture.jointNodes;
    skin.inverseBindMatrices = inverseBindAccessor;
    model.skins.push_back(skin);
    fixture.skin = int(model.skins.size() - 1);

    fixture.meshNode = builder.addNode("body");
    model.nodes[std::size_t(fixture.meshNode)].mesh = int(model.meshes.size() - 1);
    model.nodes[std::size_t(fixture.meshNode)].skin = fixture.skin;

    if (withClip && joints.size() > 1) {
        tinygltf::AnimationSampler sampler;
        sampler.input = builder.addFloats({0.0f, 1.0f}, TINYGLTF_TYPE_SCALAR);
        sampler.output =
            builder.addFloats({0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.3826834f, 0.0f, 0.9238795f}, TINYGLTF_TYPE_VEC4);
        sampler.interpolation = "LINEAR";
        tinygltf::AnimationChannel channel;
        channel.sampler = 0;
        channel.target_node = fixture.jointNodes[1];
        channel.target_path = "rotation";
        tinygltf::Animation animation;
        animation.name = "wave";
        animation.samplers.push_back(sampler);
        animation.channels.push_back(channel);
        model.animations.push_back(animation);
    }
    return fixture;
}

// A humanoid with Mixamo-style names under `prefix` ("mixamorig:"), standing along +Y, facing +Z, left
// side at +X: hips, three spine bones, neck, head, arms with clavicles, legs with toes, and two fingers.
inline std::vector<FixtureJoint> humanoidJoints(const std::string& prefix)
{
    const auto p = [&prefix](const char* name) { return prefix + name; };
    return {
        {p("Hips"), -1, {0.0f, 1.0f, 0.0f}},               // 0
        {p("Spine"), 0, {0.0f, 0.1f, 0.0f}},               // 1
        {p("Spine1"), 1, {0.0f, 0.12f, 0.0f}},             // 2
        {p("Spine2"), 2, {0.0f, 0.12f, 0.0f}},             // 3
        {p("Neck"), 3, {0.0f, 0.15f, 0.0f}},               // 4
        {p("Head"), 4, {0.0f, 0.1f, 0.0f}},                // 5
        {p("LeftShoulder"), 3, {0.06f, 0.1f, 0.0f}},       // 6
        {p("LeftArm"), 6, {0.12f, 0.0f, 0.0f}},            // 7
        {p("LeftForeArm"), 7, {0.26f, 0.0f, 0.0f}},        // 8
        {p("LeftHand"), 8, {0.25f, 0.0f, 0.0f}},           // 9
        {p("LeftHandIndex1"), 9, {0.08f, 0.0f, 0.01f}},    // 10
        {p("RightShoulder"), 3, {-0.06f, 0.1f, 0.0f}},     // 11
        {p("RightArm"), 11, {-0.12f, 0.0f, 0.0f}},         // 12
        {p("RightForeArm"), 12, {-0.26f, 0.0f, 0.0f}},     // 13
        {p("RightHand"), 13, {-0.25f, 0.0f, 0.0f}},        // 14
        {p("RightHandIndex1"), 14, {-0.08f, 0.0f, 0.01f}}, // 15
        {p("LeftUpLeg"), 0, {0.09f, -0.05f, 0.0f}},        // 16
        {p("LeftLeg"), 16, {0.0f, -0.42f, 0.0f}},          // 17
        {p("LeftFoot"), 17, {0.0f, -0.42f, 0.0f}},         // 18
        {p("LeftToeBase"), 18, {0.0f, -0.08f, 0.12f}},     // 19
        {p("RightUpLeg"), 0, {-0.09f, -0.05f, 0.0f}},      // 20
        {p("RightLeg"), 20, {0.0f, -0.42f, 0.0f}},         // 21
        {p("RightFoot"), 21, {0.0f, -0.42f, 0.0f}},        // 22
        {p("RightToeBase"), 22, {0.0f, -0.08f, 0.12f}},    // 23
    };
}

} // namespace rigscope::test
