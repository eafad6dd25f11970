#include "core/animation/pose.h"

#include <algorithm>
#include <cassert>

namespace rigscope {

namespace {

bool isTrsPath(AnimationPath path)
{
    return path == AnimationPath::Translation || path == AnimationPath::Rotation || path == AnimationPath::Scale;
}

// Writes one sampled TRS value into the node's transform.
void applySample(AnimationPath path, const float* v, Transform& local)
{
    switch (path) {
    case AnimationPath::Translation: local.translation = glm::vec3(v[0], v[1], v[2]); break;
    case AnimationPath::Rotation: local.rotation = glm::quat(v[3], v[0], v[1], v[2]); break;
    case AnimationPath::Scale: local.scale = glm::vec3(v[0], v[1], v[2]); break;
    case AnimationPath::Weights: break;
    }
}

// A TRS channel the pose can use: it targets an existing node and has the component count of its path.
bool isPoseChannel(const Channel& channel, std::size_t nodeCount)
{
    if (!isTrsPath(channel.path) || channel.targetNode < 0 ||
        static_cast<std::size_t>(channel.targetNode) >= nodeCount || channel.times.empty())
        return false;
    return channel.components == (channel.path == AnimationPath::Rotation ? 4 : 3);
}

} // namespace

PoseEvaluator::PoseEvaluator(const Character& character) : m_character(&character)
{
    const std::size_t n = character.nodes.size();
    m_parents.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const int parent = character.nodes[i].parent;
        assert(parent >= -1 && parent < static_cast<int>(n));
        m_parents[i] = (parent >= 0 && parent < static_cast<int>(n)) ? parent : -1;
    }

    // Breadth-first from the roots over child lists rebuilt from `parent` (the one field every node has),
    // stored as a flat CSR table so that building the order is iterative.
    std::vector<int> childStart(n + 1, 0);
    for (int parent : m_parents)
        if (parent >= 0)
            ++childStart[static_cast<std::size_t>(parent) + 1];
    for (std::size_t i = 0; i < n; ++i)
        childStart[i + 1] += childStart[i];
    std::vector<int> children(static_cast<std::size_t>(childStart[n]));
    std::vector<int> fill(childStart.begin(), childStart.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
        if (m_parents[i] >= 0)
            children[static_cast<std::size_t>(fill[static_cast<std::size_t>(m_parents[i])]++)] = static_cast<int>(i);

    m_order.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
        if (m_parents[i] < 0)
            m_order.push_back(static_cast<int>(i));
    for (std::size_t head = 0; head < m_order.size(); ++head) {
        const auto node = static_cast<std::size_t>(m_order[head]);
        for (int c = childStart[node]; c < childStart[node + 1]; ++c)
            m_order.push_back(children[static_cast<std::size_t>(c)]);
    }
    // Nodes on a parent cycle are unreachable from any root. The importer refuses such files.
    assert(m_order.size() == n && "node parents form a cycle");

    m_useFileMatrix.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i)
        m_useFileMatrix[i] = character.nodes[i].hasMatrix ? 1 : 0;
    for (const Clip& clip : character.clips)
        for (const Channel& channel : clip.channels)
            if (isPoseChannel(channel, n))
                m_useFileMatrix[static_cast<std::size_t>(channel.targetNode)] = 0;
}

void PoseEvaluator::restPose(std::span<Transform> local) const
{
    assert(local.size() == nodeCount());
    const std::size_t n = std::min(local.size(), m_character->nodes.size());
    for (std::size_t i = 0; i < n; ++i)
        local[i] = m_character->nodes[i].rest;
}

void PoseEvaluator::samplePose(const Clip& clip, float time, std::span<Transform> local) const
{
    restPose(local);
    float value[4];
    for (const Channel& channel : clip.channels) {
        if (!isPoseChannel(channel, local.size()))
            continue;
        sampleChannel(channel, time, value);
        applySample(channel.path, value, local[static_cast<std::size_t>(channel.targetNode)]);
    }
}

void PoseEvaluator::samplePose(const Clip& clip, float time, std::span<Transform> local,
                               std::span<std::uint32_t> cursors) const
{
    assert(cursors.size() == clip.channels.size());
    restPose(local);
    float value[4];
    const std::size_t count = std::min(cursors.size(), clip.channels.size());
    for (std::size_t i = 0; i < count; ++i) {
        const Channel& channel = clip.channels[i];
        if (!isPoseChannel(channel, local.size()))
            continue;
        sampleChannel(channel, time, value, cursors[i]);
        applySample(channel.path, value, local[static_cast<std::size_t>(channel.targetNode)]);
    }
}

void PoseEvaluator::computeWorldMatrices(std::span<const Transform> local, std::span<glm::mat4> world) const
{
    assert(local.size() == nodeCount() && world.size() == nodeCount());
    if (local.size() != nodeCount() || world.size() != nodeCount())
        return;
    for (int node : m_order) {
        const auto i = static_cast<std::size_t>(node);
        const glm::mat4 m = m_useFileMatrix[i] ? m_character->nodes[i].restMatrix : local[i].toMatrix();
        const int parent = m_parents[i];
        world[i] = parent >= 0 ? world[static_cast<std::size_t>(parent)] * m : m;
    }
}

} // namespace rigscope
