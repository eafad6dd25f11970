#include "core/mapping/skeleton_analysis.h"

#include "core/animation/pose.h"

#include <cassert>
#include <unordered_map>

namespace rigscope {

SkeletonView buildSkeletonView(const Character& character, int skin)
{
    assert(skin >= 0 && static_cast<std::size_t>(skin) < character.skins.size());
    const Skin& s = character.skins[static_cast<std::size_t>(skin)];
    // World rest positions through the whole node tree (non-joint ancestors such as an armature's
    // axis-conversion rotation included).
    const PoseEvaluator evaluator(character);
    std::vector<Transform> local(character.nodes.size());
    std::vector<glm::mat4> world(character.nodes.size());
    evaluator.restPose(local);
    evaluator.computeWorldMatrices(local, world);

    SkeletonView view;
    const std::size_t count = s.joints.size();
    view.names.resize(count);
    view.parent.assign(count, -1);
    view.restWorld.assign(count, glm::vec3(0.0f));
    view.weighted.assign(count, 0);
    view.weight.assign(count, 0.0f);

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

    // A joint deforms something when a skinned mesh (of any skin: characters split into several skinned
    // meshes, one skin each, over the same joints) weights its node, or when a rigid mesh hangs below it
    // (robots and props made of parts parented to bones).
    std::vector<std::uint8_t> deforms(character.nodes.size(), 0);
    std::vector<double> weightOfNode(character.nodes.size(), 0.0);
    for (const Node& node : character.nodes) {
        if (node.mesh < 0 || static_cast<std::size_t>(node.mesh) >= character.meshes.size())
            continue;
        const Mesh& mesh = character.meshes[static_cast<std::size_t>(node.mesh)];
        const bool skinned = node.skin >= 0 && static_cast<std::size_t>(node.skin) < character.skins.size();
        if (!skinned) {
            int up = node.parent;
            for (std::size_t steps = 0; up >= 0 && steps < character.nodes.size(); ++steps) {
                if (jointOfNode.count(up)) {
                    deforms[static_cast<std::size_t>(up)] = 1;
                    for (const Primitive& primitive : mesh.primitives)
                        weightOfNode[static_cast<std::size_t>(up)] += double(primitive.positions.size());
                    view.hasWeights = true;
                    break;
                }
                up = character.nodes[static_cast<std::size_t>(up)].parent;
            }
            continue;
        }
        const std::vector<int>& joints = character.skins[static_cast<std::size_t>(node.skin)].joints;
        for (const Primitive& primitive : mesh.primitives) {
            if (!primitive.isSkinned() || primitive.weights.size() != primitive.joints.size())
                continue;
            view.hasWeights = true;
            for (std::size_t v = 0; v < primitive.joints.size(); ++v) {
                for (int k = 0; k < 4; ++k) {
                    const unsigned joint = primitive.joints[v][k];
                    if (primitive.weights[v][k] > 0.0f && joint < joints.size()) {
                        const int target = joints[joint];
                        if (target >= 0 && static_cast<std::size_t>(target) < deforms.size()) {
                            deforms[static_cast<std::size_t>(target)] = 1;
                            weightOfNode[static_cast<std::size_t>(target)] += double(primitive.weights[v][k]);
                        }
                    }
                }
            }
        }
    }
    for (std::size_t j = 0; j < count; ++j) {
        const int node = s.joints[j];
        const bool known = node >= 0 && static_cast<std::size_t>(node) < deforms.size();
        view.weighted[j] = known && deforms[static_cast<std::size_t>(node)];
        view.weight[j] = known ? float(weightOfNode[static_cast<std::size_t>(node)]) : 0.0f;
    }
    if (!view.hasWeights) {
        view.weighted.assign(count, 1);
        view.weight.assign(count, 1.0f);
    }
    return view;
}

} // namespace rigscope
