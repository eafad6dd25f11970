#pragma once
// The facts about one skin's skeleton the smart mapper decides from: names, the joint hierarchy (joints
// only: a joint's parent is its nearest ancestor node that is also a joint of the skin), rest-pose world
// positions and which joints carry skin weights.

#include "core/rig/character.h"

#include <cstdint>
#include <string>
#include <vector>

namespace rigscope {

struct SkeletonView {
    std::vector<std::string> names;     // per joint, in the skin's joints order
    std::vector<int> parent;            // joint index of the nearest joint ancestor, -1 for a root
    std::vector<glm::vec3> restWorld;   // rest-pose world position (file units)
    std::vector<std::uint8_t> weighted; // 1 when the joint deforms something: a skinned mesh (any skin) weights
                                        // its node, or a rigid mesh node hangs below it
    std::vector<float> weight;          // how much the joint deforms: the sum of its skin weights over every vertex,
                                        // plus the vertex count of each rigid mesh hanging below it (1 each when
                                        // !hasWeights): tells a weighted fingertip from a phalanx
    bool hasWeights = false;            // false when no mesh depends on these joints: `weighted` is all 1 then

    std::size_t size() const { return names.size(); }
};

// The view of character.skins[skin]. `skin` must be a valid index and the node parents must form a forest
// (both asserted; the importer guarantees the latter). Rest positions come from PoseEvaluator.
SkeletonView buildSkeletonView(const Character& character, int skin);

} // namespace rigscope
