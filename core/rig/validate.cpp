#include "core/rig/validate.h"

#include "core/rig/hierarchy.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace rigscope {

namespace {

std::string at(const char* array, std::size_t index)
{
    return std::string(array) + "[" + std::to_string(index) + "]";
}

bool inRange(int index, std::size_t size)
{
    return index >= 0 && std::size_t(index) < size;
}

Result<void> validateNodes(const Character& c)
{
    const std::size_t count = c.nodes.size();
    for (std::size_t i = 0; i < count; ++i) {
        const Node& node = c.nodes[i];
        if (node.parent != -1 && !inRange(node.parent, count))
            return makeError(at("nodes", i), "parent " + std::to_string(node.parent) + " does not exist");
        if (node.parent != -1) {
            const auto& siblings = c.nodes[std::size_t(node.parent)].children;
            if (std::find(siblings.begin(), siblings.end(), int(i)) == siblings.end())
                return makeError(at("nodes", i), "is not among the children of its parent");
        }
        for (int child : node.children)
            if (!inRange(child, count) || c.nodes[std::size_t(child)].parent != int(i))
                return makeError(at("nodes", i), "child " + std::to_string(child) + " does not name it as parent");
        if (node.mesh != -1 && !inRange(node.mesh, c.meshes.size()))
            return makeError(at("nodes", i), "mesh " + std::to_string(node.mesh) + " does not exist");
        if (node.skin != -1 && !inRange(node.skin, c.skins.size()))
            return makeError(at("nodes", i), "skin " + std::to_string(node.skin) + " does not exist");
    }
    // Parent chains must end at a root.
    if (const int n = findNodeOnParentCycle(count, [&](std::size_t node) { return c.nodes[node].parent; }); n != -1)
        return makeError(at("nodes", std::size_t(n)), "is part of a node cycle");
    for (int root : c.sceneRoots)
        if (!inRange(root, count) || c.nodes[std::size_t(root)].parent != -1)
            return makeError("scene", "root " + std::to_string(root) + " is not a root node");
    return {};
}

Result<void> validateSkins(const Character& c)
{
    for (std::size_t i = 0; i < c.skins.size(); ++i) {
        const Skin& skin = c.skins[i];
        for (std::size_t j = 0; j < skin.joints.size(); ++j)
            if (!inRange(skin.joints[j], c.nodes.size()))
                return makeError(at("skins", i) + "." + at("joints", j),
                                 "node " + std::to_string(skin.joints[j]) + " does not exist");
        if (skin.inverseBindMatrices.size() != skin.joints.size())
            return makeError(at("skins", i), std::to_string(skin.inverseBindMatrices.size()) +
                                                 " inverse bind matrices for " + std::to_string(skin.joints.size()) +
                                                 " joints");
        if (skin.skeleton != -1 && !inRange(skin.skeleton, c.nodes.size()))
            return makeError(at("skins", i), "skeleton " + std::to_string(skin.skeleton) + " does not exist");
    }
    return {};
}

Result<void> validateMeshes(const Character& c)
{
    // The fewest joints among skins applied to each mesh (SIZE_MAX: not skinned by any node).
    std::vector<std::size_t> jointLimit(c.meshes.size(), SIZE_MAX);
    for (const Node& node : c.nodes)
        if (node.mesh >= 0 && node.skin >= 0)
            jointLimit[std::size_t(node.mesh)] =
                std::min(jointLimit[std::size_t(node.mesh)], c.skins[std::size_t(node.skin)].joints.size());
    for (std::size_t m = 0; m < c.meshes.size(); ++m) {
        for (std::size_t p = 0; p < c.meshes[m].primitives.size(); ++p) {
            const Primitive& prim = c.meshes[m].primitives[p];
            const std::string place = at("meshes", m) + "." + at("primitives", p);
            const std::size_t n = prim.positions.size();
            if (!prim.normals.empty() && prim.normals.size() != n)
                return makeError(place, "normal count differs from the vertex count");
            if (prim.joints.size() != prim.weights.size() || (!prim.joints.empty() && prim.joints.size() != n))
                return makeError(place, "joint/weight counts differ from the vertex count");
            for (std::size_t v = 0; v < prim.joints.size(); ++v)
                for (int k = 0; k < 4; ++k)
                    if (prim.joints[v][k] >= jointLimit[m])
                        return makeError(place, "joint index " + std::to_string(prim.joints[v][k]) + " at vertex " +
                                                    std::to_string(v) + " is not below the skin's joint count " +
                                                    std::to_string(jointLimit[m]));
            for (std::size_t k = 0; k < prim.indices.size(); ++k)
                if (prim.indices[k] >= n)
                    return makeError(place, "index " + std::to_string(prim.indices[k]) + " at position " +
                                                std::to_string(k) + " is not below the vertex count " +
                                                std::to_string(n));
        }
    }
    return {};
}

Result<void> validateClips(const Character& c)
{
    for (std::size_t a = 0; a < c.clips.size(); ++a) {
        for (std::size_t i = 0; i < c.clips[a].channels.size(); ++i) {
            const Channel& ch = c.clips[a].channels[i];
            const std::string place = at("animations", a) + "." + at("channels", i);
            if (!inRange(ch.targetNode, c.nodes.size()))
                return makeError(place, "target node " + std::to_string(ch.targetNode) + " does not exist");
            if (ch.components <= 0)
                return makeError(place, "has no components");
            for (std::size_t k = 0; k < ch.times.size(); ++k) {
                if (!std::isfinite(ch.times[k]))
                    return makeError(place, "key time " + std::to_string(k) + " is not finite");
                if (k > 0 && !(ch.times[k] > ch.times[k - 1]))
                    return makeError(place, "key times are not strictly increasing at key " + std::to_string(k));
            }
            const std::size_t perKey =
                std::size_t(ch.components) * (ch.interpolation == Interpolation::CubicSpline ? 3 : 1);
            if (ch.values.size() != ch.times.size() * perKey)
                return makeError(place, std::to_string(ch.values.size()) + " values for " +
                                            std::to_string(ch.times.size()) + " keys, expected " +
                                            std::to_string(ch.times.size() * perKey));
        }
    }
    return {};
}

} // namespace

Result<void> validate(const Character& character)
{
    if (Result<void> r = validateNodes(character); !r)
        return r;
    if (Result<void> r = validateSkins(character); !r)
        return r;
    if (Result<void> r = validateMeshes(character); !r)
        return r;
    return validateClips(character);
}

} // namespace rigscope
