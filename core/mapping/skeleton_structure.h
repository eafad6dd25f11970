#pragma once
// The reduced skeleton the smart mapper reasons on: eligible bones only (see smart_mapper.h), with subtree
// measures, main paths and mirrored limb pairs. Internal to core/mapping.

#include "core/mapping/bone_vocabulary.h"
#include "core/mapping/skeleton_analysis.h"

#include <vector>

namespace rigscope::mapping_detail {

struct LimbPair {
    int branch = -1; // the bone both limbs hang from
    int a = -1;      // the two limb roots (children of branch in the reduced tree)
    int b = -1;
    float reach = 0.0f; // the shorter of the two limbs' reaches from the branch
};

struct SkeletonStructure {
    const SkeletonView* view = nullptr;
    std::vector<NormalizedName> names;
    std::vector<NameEvidence> evidence;
    std::vector<std::uint8_t> eligible;
    std::vector<std::vector<int>> children; // full joint tree
    std::vector<int> order;                 // parents before children (joints reachable from a root)
    std::vector<int> parent;                // reduced tree: nearest eligible ancestor
    std::vector<std::vector<int>> reduced;  // reduced tree children
    std::vector<int> size;                  // eligible bones in the reduced subtree, itself included
    std::vector<float> reach;               // farthest eligible descendant's distance from the bone
    std::vector<int> extreme;               // that descendant (the bone itself for a leaf)
    std::vector<float> fullReach;           // farthest deforming descendant (helpers included, nubs not)
    std::vector<int> depth;                 // depth in the reduced tree
    float scale = 1.0f;                     // diagonal of the eligible bones' bounding box

    glm::vec3 pos(int joint) const { return view->restWorld[static_cast<std::size_t>(joint)]; }
    bool isAncestor(int ancestor, int joint) const; // in the reduced tree; a bone is not its own ancestor
    int lowestCommonAncestor(int a, int b) const;   // reduced tree, -1 when none
    std::vector<int> mainPath(int from) const;      // from, then the largest child at every step
    // Reduced-tree path from `ancestor` (excluded) down to `joint` (included); empty if not an ancestor.
    std::vector<int> pathDown(int ancestor, int joint) const;
};

SkeletonStructure analyseStructure(const SkeletonView& view);

// Candidate limb pairs, best (longest) first, at most `limit`.
std::vector<LimbPair> findLimbPairs(const SkeletonStructure& s, std::size_t limit);

} // namespace rigscope::mapping_detail
