#include "core/mapping/bone_lookup.h"

#include "core/mapping/levenshtein.h"

#include <QString>

#include <algorithm>
#include <limits>

namespace rigscope {

namespace {

bool validNode(const Character& character, int node)
{
    return node >= 0 && node < static_cast<int>(character.nodes.size());
}

std::u16string utf16(std::string_view text, bool fold)
{
    if (!fold)
        return toUtf16(text);
    const QString folded = QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size())).toCaseFolded();
    return std::u16string(reinterpret_cast<const char16_t*>(folded.utf16()), std::size_t(folded.size()));
}

Error notFound(std::string_view name, const std::vector<std::string>& candidates)
{
    std::string message = "bone '" + std::string(name) + "' not found";
    if (const std::optional<std::string> suggestion = closestName(name, candidates))
        message += ", did you mean '" + *suggestion + "'?";
    return makeError({}, std::move(message));
}

// The deepest node that is an ancestor of (or equal to) every joint, or -1. Walks up from the first joint
// to record its chain of ancestors, then up from every other joint until the walk meets that chain; the
// meeting point highest on the chain is the answer. `stamp` guards each walk against parent cycles.
int deepestCommonAncestor(const Character& character, const std::vector<int>& joints)
{
    if (joints.empty() || !validNode(character, joints.front()))
        return -1;
    std::vector<int> chainIndex(character.nodes.size(), -1); // position on the chain, 0 = the first joint
    std::vector<int> chain;
    for (int p = joints.front(); validNode(character, p) && chainIndex[std::size_t(p)] < 0;
         p = character.nodes[std::size_t(p)].parent) {
        chainIndex[std::size_t(p)] = static_cast<int>(chain.size());
        chain.push_back(p);
    }
    std::vector<int> stamp(character.nodes.size(), -1);
    int highest = 0;
    for (std::size_t j = 0; j < joints.size(); ++j) {
        int p = joints[j];
        while (validNode(character, p) && chainIndex[std::size_t(p)] < 0 && stamp[std::size_t(p)] != int(j)) {
            stamp[std::size_t(p)] = int(j);
            p = character.nodes[std::size_t(p)].parent;
        }
        if (!validNode(character, p) || chainIndex[std::size_t(p)] < 0)
            return -1; // this joint lies in another tree
        highest = std::max(highest, chainIndex[std::size_t(p)]);
    }
    return chain[std::size_t(highest)];
}

std::optional<SkinnedSkeleton> firstSkinnedIn(const Character& character, const std::vector<int>& roots)
{
    for (int node : nodesInTreeOrder(character, roots)) {
        const Node& n = character.nodes[static_cast<std::size_t>(node)];
        if (n.mesh < 0 || n.skin < 0)
            continue;
        if (n.skin >= static_cast<int>(character.skins.size()))
            return std::nullopt; // a skinned mesh with a broken skin index has no skeleton to give
        const Skin& skin = character.skins[static_cast<std::size_t>(n.skin)];
        SkinnedSkeleton result{node, n.skin, skin.skeleton};
        if (validNode(character, result.root))
            return result;
        result.root = deepestCommonAncestor(character, skin.joints);
        return result;
    }
    return std::nullopt;
}

} // namespace

std::vector<int> nodesInTreeOrder(const Character& character, const std::vector<int>& roots)
{
    std::vector<int> order;
    std::vector<char> visited(character.nodes.size(), 0);
    std::vector<int> stack;
    // Pushed in reverse so that the first root (and first child) is popped first.
    for (auto it = roots.rbegin(); it != roots.rend(); ++it)
        stack.push_back(*it);
    while (!stack.empty()) {
        const int node = stack.back();
        stack.pop_back();
        if (!validNode(character, node) || visited[std::size_t(node)])
            continue;
        visited[std::size_t(node)] = 1;
        order.push_back(node);
        const std::vector<int>& children = character.nodes[std::size_t(node)].children;
        for (auto it = children.rbegin(); it != children.rend(); ++it)
            stack.push_back(*it);
    }
    return order;
}

std::optional<SkinnedSkeleton> findFirstSkinnedSkeleton(const Character& character)
{
    return firstSkinnedIn(character, character.sceneRoots);
}

std::optional<SkinnedSkeleton> findFirstSkinnedSkeleton(const Character& character, int subtreeRoot)
{
    assert(validNode(character, subtreeRoot));
    return firstSkinnedIn(character, {subtreeRoot});
}

int findNodeByName(const Character& character, std::string_view name, int root)
{
    for (int node : nodesInTreeOrder(character, root < 0 ? character.sceneRoots : std::vector<int>{root})) {
        if (character.nodes[std::size_t(node)].name == name)
            return node;
    }
    return -1;
}

std::optional<std::string> closestName(std::string_view name, const std::vector<std::string>& candidates)
{
    const std::u16string wanted = utf16(name, false);
    const std::u16string wantedFolded = utf16(name, true);
    const int limit = std::max(2, static_cast<int>(wanted.size()) / 3);
    const std::string* best = nullptr;
    int bestFolded = std::numeric_limits<int>::max();
    int bestExact = std::numeric_limits<int>::max();
    for (const std::string& candidate : candidates) {
        const int folded = levenshteinDistance(wantedFolded, utf16(candidate, true));
        if (folded > limit || folded > bestFolded)
            continue;
        const int exact = levenshteinDistance(wanted, utf16(candidate, false));
        if (folded < bestFolded || exact < bestExact) {
            best = &candidate;
            bestFolded = folded;
            bestExact = exact;
        }
    }
    if (!best)
        return std::nullopt;
    return *best;
}

Result<int> findBoneByName(const Character& character, std::string_view name, int root)
{
    const std::vector<int> order =
        nodesInTreeOrder(character, root < 0 ? character.sceneRoots : std::vector<int>{root});
    std::vector<std::string> names;
    names.reserve(order.size());
    for (int node : order) {
        const std::string& nodeName = character.nodes[std::size_t(node)].name;
        if (nodeName == name)
            return node;
        names.push_back(nodeName);
    }
    return notFound(name, names);
}

SkeletonLookup::SkeletonLookup(const Character& character, MappingAlgorithm algorithm)
    : m_character(character), m_algorithm(algorithm)
{
    if (const std::optional<SkinnedSkeleton> skeleton = findFirstSkinnedSkeleton(character))
        m_skin = skeleton->skin;
    else if (!character.skins.empty())
        m_skin = 0;
}

SkeletonLookup::SkeletonLookup(const Character& character, int skin, MappingAlgorithm algorithm)
    : m_character(character), m_skin(skin), m_algorithm(algorithm)
{
    assert(skin >= 0 && skin < static_cast<int>(character.skins.size()));
}

const BoneMapping& SkeletonLookup::mapping()
{
    if (!m_mapping) {
        if (m_skin >= 0) {
            m_mapping = mapBones(m_character, m_algorithm, m_skin);
        } else {
            BoneMapping empty;
            empty.algorithm = m_algorithm;
            m_mapping = std::move(empty);
        }
    }
    return *m_mapping;
}

void SkeletonLookup::setMapping(BoneMapping mapping)
{
    assert(m_skin >= 0 && mapping.skin == m_skin);
    assert(mapping.bones.size() == m_character.skins[std::size_t(m_skin)].joints.size());
    m_mapping = std::move(mapping);
}

int SkeletonLookup::boneOfType(HumanoidBoneType type)
{
    if (m_skin < 0)
        return -1;
    const int joint = mapping().jointOf(type);
    if (joint < 0)
        return -1;
    return m_character.skins[std::size_t(m_skin)].joints[std::size_t(joint)];
}

Result<int> SkeletonLookup::findJoint(std::string_view name) const
{
    std::vector<std::string> names;
    if (m_skin >= 0) {
        for (int joint : m_character.skins[std::size_t(m_skin)].joints) {
            if (!validNode(m_character, joint))
                continue;
            const std::string& jointName = m_character.nodes[std::size_t(joint)].name;
            if (jointName == name)
                return joint;
            names.push_back(jointName);
        }
    }
    return notFound(name, names);
}

} // namespace rigscope
