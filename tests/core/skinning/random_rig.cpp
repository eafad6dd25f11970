#include "tests/core/skinning/random_rig.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <random>
#include <string>

namespace rigscope::test {

namespace {

struct Random {
    std::mt19937 engine;
    float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(engine); }
    int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(engine); }
    glm::quat rotation()
    {
        glm::quat q(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
        return glm::length(q) < 1e-3f ? glm::quat(1, 0, 0, 0) : glm::normalize(q);
    }
};

glm::mat4 worldOf(const Character& c, int node)
{
    glm::mat4 m = c.nodes[node].rest.toMatrix();
    for (int p = c.nodes[node].parent; p >= 0; p = c.nodes[p].parent)
        m = c.nodes[p].rest.toMatrix() * m;
    return m;
}

int addNode(Character& c, const std::string& name, int parent, const Transform& rest)
{
    Node node;
    node.name = name;
    node.parent = parent;
    node.rest = rest;
    c.nodes.push_back(node);
    const int index = static_cast<int>(c.nodes.size()) - 1;
    if (parent >= 0)
        c.nodes[parent].children.push_back(index);
    else
        c.sceneRoots.push_back(index);
    return index;
}

} // namespace

Character makeRandomCharacter(const RandomRigOptions& options)
{
    Random random{std::mt19937(options.seed)};
    Character c;
    Transform rootRest;
    rootRest.translation = glm::vec3(random.uniform(-2, 2), random.uniform(-2, 2), random.uniform(-2, 2));
    const int root = addNode(c, "root", -1, rootRest);
    Skin skin;
    skin.name = "skin";
    for (int j = 0; j < options.jointCount; ++j) {
        Transform t;
        t.translation = glm::vec3(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
        t.rotation = random.rotation();
        t.scale = glm::vec3(random.uniform(0.6f, 1.4f), random.uniform(0.6f, 1.4f), random.uniform(0.6f, 1.4f));
        const int parent = j == 0 ? root : skin.joints[random.integer(0, j - 1)];
        skin.joints.push_back(addNode(c, "joint" + std::to_string(j), parent, t));
    }
    for (int joint : skin.joints)
        skin.inverseBindMatrices.push_back(glm::inverse(worldOf(c, joint)));
    c.skins.push_back(skin);

    for (int m = 0; m < options.meshCount; ++m) {
        Mesh mesh;
        mesh.name = "mesh" + std::to_string(m);
        for (int p = 0; p < options.primitiveCount; ++p) {
            Primitive primitive;
            primitive.influences = 4;
            for (int v = 0; v < options.vertexCount; ++v) {
                primitive.positions.emplace_back(random.uniform(-1, 1), random.uniform(-1, 1) + m,
                                                 random.uniform(-1, 1));
                if (options.withNormals)
                    primitive.normals.push_back(
                        glm::normalize(glm::vec3(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)) +
                                       glm::vec3(0.0f, 0.0f, 0.01f)));
                glm::u16vec4 joints;
                glm::vec4 weights(0.0f);
                const int used = random.integer(1, 4);
                float sum = 0.0f;
                for (int k = 0; k < 4; ++k) {
                    joints[k] = static_cast<std::uint16_t>(random.integer(0, options.jointCount - 1));
                    if (k < used) {
                        weights[k] = random.uniform(0.05f, 1.0f);
                        sum += weights[k];
                    }
                }
                weights /= sum;
                // Zero weights in random slots, as files have them (not always at the end).
                std::shuffle(&weights[0], &weights[0] + 4, random.engine);
                primitive.joints.push_back(joints);
                primitive.weights.push_back(weights);
            }
            for (int v = 0; v + 2 < options.vertexCount; v += 3)
                primitive.indices.insert(primitive.indices.end(),
                                         {std::uint32_t(v), std::uint32_t(v + 1), std::uint32_t(v + 2)});
            mesh.primitives.push_back(std::move(primitive));
        }
        c.meshes.push_back(std::move(mesh));
        // The mesh node gets a transform of its own: the glTF rule says it must not affect skinning.
        Transform meshRest;
        meshRest.translation = glm::vec3(5.0f, -3.0f, 2.0f);
        meshRest.scale = glm::vec3(2.0f);
        const int node = addNode(c, "meshNode" + std::to_string(m), root, meshRest);
        c.nodes[node].mesh = m;
        c.nodes[node].skin = 0;
    }

    if (options.withClip) {
        Clip clip;
        clip.name = "random";
        for (int j = 0; j < options.jointCount; ++j) {
            Channel rotation;
            rotation.targetNode = skin.joints[j];
            rotation.path = AnimationPath::Rotation;
            rotation.components = 4;
            Channel translation;
            translation.targetNode = skin.joints[j];
            translation.path = AnimationPath::Translation;
            translation.components = 3;
            for (int k = 0; k < options.keyCount; ++k) {
                const float t = options.keyCount == 1 ? 0.0f : float(k) / float(options.keyCount - 1);
                rotation.times.push_back(t);
                translation.times.push_back(t);
                const glm::quat q = random.rotation();
                rotation.values.insert(rotation.values.end(), {q.x, q.y, q.z, q.w});
                const glm::vec3 base = c.nodes[skin.joints[j]].rest.translation;
                translation.values.insert(translation.values.end(),
                                          {base.x + random.uniform(-0.3f, 0.3f), base.y + random.uniform(-0.3f, 0.3f),
                                           base.z + random.uniform(-0.3f, 0.3f)});
            }
            clip.channels.push_back(std::move(rotation));
            clip.channels.push_back(std::move(translation));
        }
        c.clips.push_back(std::move(clip));
    }
    return c;
}

} // namespace rigscope::test
