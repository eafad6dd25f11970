#include "core/rig/character.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>

namespace rigscope {

glm::mat4 Transform::toMatrix() const
{
    // T * R * S, as the glTF spec composes node transforms.
    glm::mat4 m = glm::mat4_cast(rotation);
    m[0] *= scale.x;
    m[1] *= scale.y;
    m[2] *= scale.z;
    m[3] = glm::vec4(translation, 1.0f);
    return m;
}

const char* toString(AnimationPath path)
{
    switch (path) {
    case AnimationPath::Translation: return "translation";
    case AnimationPath::Rotation: return "rotation";
    case AnimationPath::Scale: return "scale";
    case AnimationPath::Weights: return "weights";
    }
    return "?";
}

const char* toString(Interpolation interpolation)
{
    switch (interpolation) {
    case Interpolation::Step: return "STEP";
    case Interpolation::Linear: return "LINEAR";
    case Interpolation::CubicSpline: return "CUBICSPLINE";
    }
    return "?";
}

float Clip::startTime() const
{
    float t = 0.0f;
    bool any = false;
    for (const Channel& c : channels) {
        if (c.times.empty())
            continue;
        t = any ? std::min(t, c.times.front()) : c.times.front();
        any = true;
    }
    return t;
}

float Clip::endTime() const
{
    float t = 0.0f;
    for (const Channel& c : channels)
        if (!c.times.empty())
            t = std::max(t, c.times.back());
    return t;
}

std::vector<int> Character::skinnedMeshNodes() const
{
    std::vector<int> out;
    for (int i = 0; i < static_cast<int>(nodes.size()); ++i)
        if (nodes[i].mesh >= 0 && nodes[i].skin >= 0)
            out.push_back(i);
    return out;
}

} // namespace rigscope
