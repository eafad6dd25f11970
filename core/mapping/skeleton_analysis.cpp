#include "core/mapping/skeleton_analysis.h"

#include <cassert>
#include <unordered_map>

namespace rigscope {

std::vector<glm::mat4> restWorldMatrices(const Character& character)
{
    const std::size_t count = character.nodes.size();
    std::vector<glm::mat4> world(count, glm::mat4(1.0f));
    // 0 unvisited, 1 on the current walk, 2 done.
    std::vector<std::uint8_t> state(count, 0);
    std::vector<int> walk;
    auto local = [&](int node) {
        const Node& n = character.nodes[static_cast<std::size_t>(node)];
        return n.hasMatrix ? n.restMatrix : n.rest.toMatrix();
    };
    for (std::size_t start = 0; start < count; ++start) {
        if (state[start] == 2)
            continue;
        // Climb to the first finished ancestor (or a root), then fill in downwards.
        walk.clear();
        int node = static_cast<int>(start);
        bool cycle = false;
        while (node >= 0 && static_cast<std::size_t>(node) < count && state[static_cast<std::size_t>(node)] != 2) {
            if (state[static_cast<std::size_t>(node)] == 1) {
                cycle = true;
                break;
            }
            state[static_cast<std::size_t>(node)] = 1;
            walk.push_back(node);
            node = character.nodes[static_cast<std::size_t>(node)].parent;
        }
        const bool finishedParent = !cycle && node >= 0 && static_cast<std::size_t>(node) < count;
        glm::mat4 above = finishedParent ? world[static_cast<std::size_t>(node)] : glm::mat4(1.0f);
        for (auto it = walk.rbegin(); it != walk.rend(); ++it) {
            above = cycle && it == walk.rbegin() ? local(*it) : above * local(*it);
            world[static_cast<std::size_t>(*it)] = above;
            state[static_cast<std::size_t>(*it)] = 2;
        }
    }
    return world;
}

SkeletonView buildSkeletonView(const Character& character, int skin)
{
    assert(skin >= 0 && static_cast<std::size_t>(skin) < character.skins.size());
    const Skin& s = character.skins[static_cast<std::size_t>(skin)];
    const std::vector<glm::mat4> world = restWorldMatrices(character);

    SkeletonView view;
    const std::size_t count = s.joints.size();
    view.names.resize(count);
    view.parent.assign(count, -1);
    view.restWorld.assign(count, glm::vec3(0.0f));
    view.weighted.assign(count, 0);

    std::unordered_map<int, int> jointOfNode;
    for (std::size_t j = 0; j < count; ++j)
        jointOfNode.emplace(s.joints[j], static_cast<int>(j));
    for (std::size_t j = 0; j < count; ++j) {
        const int node = s.joints[j];
        if (node < 0 || static_cast<std::size_t>(node) >= character.nodes.size())
            continue;
        view.names[j] = character.nodes[static_cast<std::size_t>(node)].name;
        view.restWorld[j] = glm::vec3(world[static_cast<std::size_t>(node)][3]);
        // Nearest joint ancestor; the step bound guards against parent cycles in hand-made models.
        int up = character.nodes[static_cast<std::size_t>(node)].parent;
        for (std::size_t steps = 0; up >= 0 && steps < character.nodes.size(); ++steps) {
            const auto found = jointOfNode.find(up);
            if (found != jointOfNode.end()) {
                if (found->second != static_cast<int>(j))
                    view.parent[j] = found->second;
                break;
            }
            up = character.nodes[static_cast<std::size_t>(up)].parent;
        }
    }

    for (std::size_t n = 0; n < character.nodes.size(); ++n) {
        const Node& node = character.nodes[n];
        if (node.skin != skin || node.mesh < 0 || static_cast<std::size_t>(node.mesh) >= character.meshes.size())
            continue;
        for (const Primitive& primitive : character.meshes[static_cast<std::size_t>(node.mesh)].primitives) {
            if (!primitive.isSkinned() || primitive.weights.size() != primitive.joints.size())
                continue;
            view.hasWeights = true;
            for (std::size_t v = 0; v < primitive.joints.size(); ++v) {
                for (int k = 0; k < 4; ++k) {
                    const unsigned joint = primitive.joints[v][k];
                    if (primitive.weights[v][k] > 0.0f && joint < count)
                        view.weighted[joint] = 1;
                }
            }
        }
    }
    if (!view.hasWeights)
        view.weighted.assign(count, 1);
    return view;
}

} // namespace rigscope
