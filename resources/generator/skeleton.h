#pragma once
// The sample character's skeleton: 50 joints named in RigScope-sample's own convention
// (<Part>[_<Segment>][_<Index>]_<Side>, sides Lf/Rt, e.g. Arm_Up_Lf, Fng_Idx_02_Rt), deliberately
// unlike both the taxonomy strings and Mixamo so that bone mapping has real work to do.
// Rest pose: T-pose, Y up, facing +Z (the character's left is +X), metres, about 1.8 m tall.
// Every rest rotation is the identity, so a joint's local rest translation is simply the offset from
// its parent and its inverse bind matrix a pure translation.

#include <glm/glm.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace sample {

struct Joint {
    std::string name;
    int parent = -1;          // index into Skeleton::joints, -1 for the root
    glm::vec3 position{0.0f}; // rest position in model space
    // Skin weighting: helpers (root, IK targets, poles, end sites) carry no weight. A weighted joint
    // pulls vertices near the segment position..tail, within about `reach` metres (its envelope).
    bool weighted = false;
    glm::vec3 tail{0.0f};
    float reach = 0.0f;
};

struct Skeleton {
    std::vector<Joint> joints; // parents always come before their children

    int find(std::string_view name) const;       // -1 when absent
    int require(std::string_view name) const;    // aborts the generator on a typo
    glm::vec3 localTranslation(int joint) const; // offset from the parent (rest rotations are identity)
};

Skeleton buildSkeleton();

} // namespace sample
