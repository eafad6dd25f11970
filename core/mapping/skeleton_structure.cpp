#include "core/mapping/skeleton_structure.h"

#include <algorithm>
#include <cmath>

namespace rigscope::mapping_detail {

bool SkeletonStructure::isAncestor(int ancestor, int joint) const
{
    if (ancestor < 0 || joint < 0)
        return false;
    for (int up = parent[static_cast<std::size_t>(joint)]; up >= 0; up = parent[static_cast<std::size_t>(up)]) {
        if (up == ancestor)
            return true;
    }
    return false;
}

int SkeletonStructure::lowestCommonAncestor(int a, int b) const
{
    if (a < 0 || b < 0)
        return -1;
    while (depth[static_cast<std::size_t>(a)] > depth[static_cast<std::size_t>(b)])
        a = parent[static_cast<std::size_t>(a)];
    while (depth[static_cast<std::size_t>(b)] > depth[static_cast<std::size_t>(a)])
        b = parent[static_cast<std::size_t>(b)];
    while (a != b && a >= 0 && b >= 0) {
        a = parent[static_cast<std::size_t>(a)];
        b = parent[static_cast<std::size_t>(b)];
    }
    return a == b ? a : -1;
}

std::vector<int> SkeletonStructure::mainPath(int from) const
{
    std::vector<int> path;
    for (int at = from; at >= 0;) {
        path.push_back(at);
        int next = -1;
        for (int child : reduced[static_cast<std::size_t>(at)]) {
            if (next < 0 || size[static_cast<std::size_t>(child)] > size[static_cast<std::size_t>(next)] ||
                (size[static_cast<std::size_t>(child)] == size[static_cast<std::size_t>(next)] &&
                 reach[static_cast<std::size_t>(child)] > reach[static_cast<std::size_t>(next)]))
                next = child;
        }
        at = next;
    }
    return path;
}

std::vector<int> SkeletonStructure::pathDown(int ancestor, int joint) const
{
    std::vector<int> path;
    for (int at = joint; at >= 0 && at != ancestor; at = parent[static_cast<std::size_t>(at)])
        path.push_back(at);
    if (joint == ancestor || path.empty() || parent[static_cast<std::size_t>(path.back())] != ancestor)
        return {};
    std::reverse(path.begin(), path.end());
    return path;
}

SkeletonStructure analyseStructure(const SkeletonView& view)
{
    SkeletonStructure s;
    s.view = &view;
    const std::size_t n = view.size();
    s.names.reserve(n);
    for (const std::string& name : view.names)
        s.names.push_back(normalizeBoneName(name));
    stripCommonLeadingTokens(s.names);
    s.evidence.reserve(n);
    for (const NormalizedName& name : s.names)
        s.evidence.push_back(nameEvidence(name));

    s.children.assign(n, {});
    std::vector<int> roots;
    for (std::size_t j = 0; j < n; ++j) {
        const int p = view.parent[j];
        if (p >= 0 && static_cast<std::size_t>(p) < n)
            s.children[static_cast<std::size_t>(p)].push_back(static_cast<int>(j));
        else
            roots.push_back(static_cast<int>(j));
    }
    // Breadth-first from the roots: joints on a parent cycle are never reached and stay out of the mapping.
    s.order = roots;
    for (std::size_t i = 0; i < s.order.size(); ++i) {
        for (int child : s.children[static_cast<std::size_t>(s.order[i])])
            s.order.push_back(child);
    }
    std::vector<std::uint8_t> reached(n, 0);
    for (int j : s.order)
        reached[static_cast<std::size_t>(j)] = 1;

    // Eligible: reached, not a helper by name, and weighted or above a weighted bone.
    std::vector<std::uint8_t> weightedBelow(n, 0);
    s.fullReach.assign(n, 0.0f);
    for (auto it = s.order.rbegin(); it != s.order.rend(); ++it) {
        const auto j = static_cast<std::size_t>(*it);
        weightedBelow[j] = weightedBelow[j] || view.weighted[j];
        for (int child : s.children[j]) {
            const auto c = static_cast<std::size_t>(child);
            if (!weightedBelow[c])
                continue; // nubs and prop tips that deform nothing do not lengthen a limb
            weightedBelow[j] = 1;
            s.fullReach[j] =
                std::max(s.fullReach[j], s.fullReach[c] + glm::length(view.restWorld[c] - view.restWorld[j]));
        }
    }
    // Helper layers that mirror the deform chain (Rigify's ORG-/MCH- bones, constraint and IK copies such as
    // knee.copy.L) stand on the same joints as the deform bones but carry no weights. A copy is not assigned when
    // a weighted bone stands at its place as its child (the deform bone hangs from its mirror) or as its sibling (the
    // copy chain runs beside the deform chain): without names the copy chain, which may hold more bones, would
    // otherwise be taken for the limb. Rigs without weights cannot tell them apart and keep every bone.
    glm::vec3 low(0.0f);
    glm::vec3 high(0.0f);
    for (std::size_t i = 0; i < s.order.size(); ++i) {
        const glm::vec3& p = view.restWorld[static_cast<std::size_t>(s.order[i])];
        low = i == 0 ? p : glm::min(low, p);
        high = i == 0 ? p : glm::max(high, p);
    }
    const float coincident = 0.005f * glm::length(high - low);
    std::vector<std::uint8_t> mirror(n, 0);
    if (view.hasWeights) {
        auto deformsHere = [&](int other, std::size_t j) {
            const auto o = static_cast<std::size_t>(other);
            return o != j && view.weighted[o] && !s.evidence[o].helper &&
                   glm::length(view.restWorld[o] - view.restWorld[j]) <= coincident;
        };
        for (int joint : s.order) {
            const auto j = static_cast<std::size_t>(joint);
            if (view.weighted[j])
                continue;
            const int p = view.parent[j];
            const auto here = [&](int c) { return deformsHere(c, j); };
            mirror[j] = std::any_of(s.children[j].begin(), s.children[j].end(), here) ||
                        (p >= 0 && std::any_of(s.children[static_cast<std::size_t>(p)].begin(),
                                               s.children[static_cast<std::size_t>(p)].end(), here));
        }
    }

    // Eligible: reached, not a helper by name, not a mirror, and weighted or above a weighted bone.
    s.eligible.assign(n, 0);
    for (std::size_t j = 0; j < n; ++j)
        s.eligible[j] = reached[j] && weightedBelow[j] && !s.evidence[j].helper && !mirror[j];

    s.parent.assign(n, -1);
    s.reduced.assign(n, {});
    s.depth.assign(n, 0);
    for (int j : s.order) {
        const auto u = static_cast<std::size_t>(j);
        if (!s.eligible[u])
            continue;
        int up = view.parent[u];
        while (up >= 0 && !s.eligible[static_cast<std::size_t>(up)])
            up = view.parent[static_cast<std::size_t>(up)];
        s.parent[u] = up;
        if (up >= 0)
            s.reduced[static_cast<std::size_t>(up)].push_back(j);
    }
    // Depths and subtree measures in the reduced tree's own breadth-first order.
    std::vector<int> reducedOrder;
    for (int j : s.order) {
        if (s.eligible[static_cast<std::size_t>(j)] && s.parent[static_cast<std::size_t>(j)] < 0)
            reducedOrder.push_back(j);
    }
    for (std::size_t i = 0; i < reducedOrder.size(); ++i) {
        const int j = reducedOrder[i];
        for (int child : s.reduced[static_cast<std::size_t>(j)]) {
            s.depth[static_cast<std::size_t>(child)] = s.depth[static_cast<std::size_t>(j)] + 1;
            reducedOrder.push_back(child);
        }
    }

    s.size.assign(n, 0);
    s.reach.assign(n, 0.0f);
    s.extreme.resize(n);
    for (std::size_t j = 0; j < n; ++j)
        s.extreme[j] = static_cast<int>(j);
    low = glm::vec3(0.0f);
    high = glm::vec3(0.0f);
    bool any = false;
    for (auto it = reducedOrder.rbegin(); it != reducedOrder.rend(); ++it) {
        const auto j = static_cast<std::size_t>(*it);
        s.size[j] += 1;
        for (int child : s.reduced[j]) {
            const auto c = static_cast<std::size_t>(child);
            s.size[j] += s.size[c];
            const float viaChild =
                glm::length(view.restWorld[static_cast<std::size_t>(s.extreme[c])] - view.restWorld[j]);
            if (viaChild > s.reach[j]) {
                s.reach[j] = viaChild;
                s.extreme[j] = s.extreme[c];
            }
        }
        low = any ? glm::min(low, view.restWorld[j]) : view.restWorld[j];
        high = any ? glm::max(high, view.restWorld[j]) : view.restWorld[j];
        any = true;
    }
    s.scale = std::max(glm::length(high - low), 1e-6f);
    return s;
}

std::vector<LimbPair> findLimbPairs(const SkeletonStructure& s, std::size_t limit)
{
    std::vector<LimbPair> pairs;
    for (int v : s.order) {
        const auto& kids = s.reduced[static_cast<std::size_t>(v)];
        if (!s.eligible[static_cast<std::size_t>(v)] || kids.size() < 2)
            continue;
        for (std::size_t i = 0; i < kids.size(); ++i) {
            for (std::size_t k = i + 1; k < kids.size(); ++k) {
                const auto a = static_cast<std::size_t>(kids[i]);
                const auto b = static_cast<std::size_t>(kids[k]);
                if (s.size[a] < 2 || s.size[b] < 2)
                    continue;
                // Sizes may differ (a prop chain on one hand); reaches may not.
                const float sizeRatio = static_cast<float>(std::min(s.size[a], s.size[b])) /
                                        static_cast<float>(std::max(s.size[a], s.size[b]));
                const float reachA = glm::length(s.pos(kids[i]) - s.pos(v)) + s.reach[a];
                const float reachB = glm::length(s.pos(kids[k]) - s.pos(v)) + s.reach[b];
                const float reachRatio = std::min(reachA, reachB) / std::max(std::max(reachA, reachB), 1e-9f);
                // Mirrored limbs end apart from each other; two chains along the same line do not.
                const float apart = glm::length(s.pos(s.extreme[a]) - s.pos(s.extreme[b]));
                if (sizeRatio < 0.34f || reachRatio < 0.7f || apart < 0.1f * std::max(reachA, reachB))
                    continue;
                pairs.push_back({v, kids[i], kids[k], std::min(reachA, reachB)});
            }
        }
    }
    std::stable_sort(pairs.begin(), pairs.end(),
                     [](const LimbPair& x, const LimbPair& y) { return x.reach > y.reach; });
    if (pairs.size() > limit)
        pairs.resize(limit);
    return pairs;
}

} // namespace rigscope::mapping_detail
