#pragma once
// The seed engine's skeleton utilities: find the skeleton of the first skinned mesh, find a bone by its
// exact name (with a "did you mean" suggestion when it is missing), and find the bone of a humanoid type
// through a mapping made lazily on first use. Every walk over the node tree is iterative (an explicit
// stack), so a deep chain of nodes cannot overflow the call stack, and tolerates a malformed tree (a node
// reached twice is visited once). Node indices are into Character::nodes; -1 means "none".

#include "core/common/result.h"
#include "core/mapping/bone_mapping.h"
#include "core/rig/character.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rigscope {

// The skeleton a skinned mesh is drawn with.
struct SkinnedSkeleton {
    int meshNode = -1; // the node that instances the skinned mesh
    int skin = -1;     // index into Character::skins
    // The skin's `skeleton` node when the file gives one, else the deepest node that is an ancestor of (or
    // equal to) every joint; -1 when the joints share no ancestor (they lie in different trees).
    int root = -1;
};

// Nodes of the trees under `roots`, depth first, parent before children, children in file order.
// Out-of-range roots or children are skipped. This is the "scene order" used by the functions below.
std::vector<int> nodesInTreeOrder(const Character& character, const std::vector<int>& roots);

// The first node in scene order (from Character::sceneRoots) that has both a mesh and a skin, and that
// skin's skeleton; nullopt when no node of the scene is a skinned mesh (or its skin index is invalid).
std::optional<SkinnedSkeleton> findFirstSkinnedSkeleton(const Character& character);
// The same, searching only the tree under `subtreeRoot` (which must be a valid node index).
std::optional<SkinnedSkeleton> findFirstSkinnedSkeleton(const Character& character, int subtreeRoot);

// The first node in tree order under `root` (all scene roots when root is -1) named exactly `name`
// (byte-wise, case-sensitive), or -1.
int findNodeByName(const Character& character, std::string_view name, int root = -1);

// The existing name closest to `name` among `candidates`: smallest Levenshtein distance (over UTF-16 code
// units, see core/mapping/levenshtein.h) after case folding, then smallest case-sensitive distance, then
// earliest candidate. nullopt when even the closest one is too far to be a plausible typo (more than
// max(2, length/3) edits, length being that of `name` in UTF-16 code units) or there are no candidates.
std::optional<std::string> closestName(std::string_view name, const std::vector<std::string>& candidates);

// findNodeByName as a Result. The error (empty file and place) reads
// "bone 'LeftArmm' not found, did you mean 'LeftArm'?", or "bone 'X' not found" when no name in the
// tree under `root` is close (see closestName).
Result<int> findBoneByName(const Character& character, std::string_view name, int root = -1);

// Lookups on one skin of a character. Holds a reference: the character must outlive the lookup and must
// not change while the lookup is used (the cached mapping would go stale; call setMapping or reset).
class SkeletonLookup {
public:
    // The skin of the first skinned mesh in scene order, or skin 0 when no scene node is a skinned mesh.
    explicit SkeletonLookup(const Character& character, MappingAlgorithm algorithm = MappingAlgorithm::Smart);
    // A given skin (which must be a valid index into character.skins).
    SkeletonLookup(const Character& character, int skin, MappingAlgorithm algorithm = MappingAlgorithm::Smart);

    const Character& character() const { return m_character; }
    int skin() const { return m_skin; } // -1 when the character has no skins

    // The mapping of the skin, computed with mapBones on the first call and cached.
    const BoneMapping& mapping();
    bool hasMapping() const { return m_mapping.has_value(); }
    // Replaces the cached mapping (e.g. one edited by hand or with a profile applied). Its skin must be skin()
    // and it must have one assignment per joint.
    void setMapping(BoneMapping mapping);
    // Drops the cached mapping; the next lookup maps again.
    void reset() { m_mapping.reset(); }

    // The node of the bone mapped to `type`, or -1 when no joint has that type (or there is no skin).
    int boneOfType(HumanoidBoneType type);

    // A joint of the skin named exactly `name`; the error suggests the closest joint name.
    Result<int> findJoint(std::string_view name) const;

private:
    const Character& m_character;
    int m_skin = -1;
    MappingAlgorithm m_algorithm;
    std::optional<BoneMapping> m_mapping;
};

} // namespace rigscope
