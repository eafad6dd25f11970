#include "core/bounds/skinned_bounds.h"

#include "core/bounds/point_scan.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace rigscope {

SkinnedBoundsEvaluator::SkinnedBoundsEvaluator(const Character& character, std::vector<int> selection)
    : m_character(&character), m_pose(character), m_meshes(buildSkinnedMeshData(character)),
      m_selection(std::move(selection))
{
    if (m_selection.empty())
        for (int i = 0; i < static_cast<int>(m_meshes.size()); ++i)
            m_selection.push_back(i);
    std::size_t floats = 0;
    std::size_t joints = 0;
    for (int index : m_selection) {
        assert(index >= 0 && static_cast<std::size_t>(index) < m_meshes.size());
        m_offsets.push_back(floats);
        floats += m_meshes[index].positions.size();
        joints = std::max<std::size_t>(joints, m_meshes[index].jointCount);
    }
    m_local.resize(m_pose.nodeCount());
    m_world.resize(m_pose.nodeCount());
    m_joints.resize(joints);
    m_positions.resize(floats);
    m_meshBoxes.resize(m_selection.size());

    // Bind pose: the stored positions placed by the instancing node's rest world matrix.
    m_pose.restPose(m_local);
    m_pose.computeWorldMatrices(m_local, m_world);
    for (std::size_t s = 0; s < m_selection.size(); ++s) {
        const SkinnedMeshData& mesh = m_meshes[m_selection[s]];
        const glm::mat4& world = m_world[mesh.node];
        float* out = m_positions.data() + m_offsets[s];
        for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
            const glm::vec4 p =
                world * glm::vec4(mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2], 1.0f);
            out[3 * v] = p.x;
            out[3 * v + 1] = p.y;
            out[3 * v + 2] = p.z;
        }
    }
    m_bindPose.box = computeAabb(m_positions);
    MinimalSphereContext cold;
    m_bindPose.sphere = computeMinimalSphere(m_positions, m_bindPose.box, cold);
}

FrameBounds SkinnedBoundsEvaluator::evaluate(const Clip* clip, float time)
{
    if (clip) {
        if (clip != m_cursorClip) {
            m_cursorClip = clip;
            m_cursors.assign(clip->channels.size(), 0);
        }
        m_pose.samplePose(*clip, time, m_local, m_cursors);
    } else
        m_pose.restPose(m_local);
    m_pose.computeWorldMatrices(m_local, m_world);

    FrameBounds frame;
    frame.time = clip ? time : 0.0f;
    for (std::size_t s = 0; s < m_selection.size(); ++s) {
        const SkinnedMeshData& mesh = m_meshes[m_selection[s]];
        const Skin& skin = m_character->skins[mesh.skin];
        const std::span<JointMatrix4x3> joints(m_joints.data(), skin.joints.size());
        buildJointMatrices(skin, m_world, joints);
        const std::span<float> out(m_positions.data() + m_offsets[s], mesh.positions.size());
        m_meshBoxes[s] = computeSkinnedVertices(mesh, joints, out);
        frame.box.extend(m_meshBoxes[s]);
    }
    frame.sphere = computeMinimalSphere(m_positions, frame.box, m_sphereContext);
    frame.outsideBindPose = fractionOutside(m_positions, m_bindPose.box);
    return frame;
}

float fractionOutside(std::span<const float> xyz, const Aabb& box)
{
    const std::size_t n = xyz.size() / 3;
    if (n == 0)
        return 0.0f;
    const float lo[3] = {box.min.x, box.min.y, box.min.z}, hi[3] = {box.max.x, box.max.y, box.max.z};
    return float(double(detail::countOutside(xyz, lo, hi)) / double(n));
}

namespace {

bool sphereInside(const Sphere& inner, const Sphere& outer)
{
    const double d = glm::length(glm::dvec3(inner.center) - glm::dvec3(outer.center));
    return d + double(inner.radius) <= double(outer.radius);
}

// Adds to `points` the points of `xyz` outside `sphere` (farthest first, one at a time) and recomputes
// the sphere, until every point of xyz is inside. Returns true when the sphere changed.
bool absorbFrame(std::span<const float> xyz, std::vector<float>& points, Sphere& sphere)
{
    bool changed = false;
    const std::size_t n = xyz.size() / 3;
    for (;;) {
        const detail::ScanCenter center = detail::makeScanCenter(sphere.center.x, sphere.center.y, sphere.center.z);
        const double r2 = sphere.isEmpty() ? -1.0 : double(sphere.radius) * double(sphere.radius);
        std::uint32_t bestIndex = 0;
        const double best = detail::farthestAbove(xyz, center, detail::insideThreshold(r2, center), bestIndex);
        if (n == 0 || (!sphere.isEmpty() && best <= r2))
            return changed;
        points.insert(points.end(), xyz.begin() + 3 * std::ptrdiff_t(bestIndex),
                      xyz.begin() + 3 * std::ptrdiff_t(bestIndex) + 3);
        sphere = computeMinimalSphere(points);
        changed = true;
    }
}

} // namespace

ClipBounds computeClipBounds(SkinnedBoundsEvaluator& evaluator, const Clip* clip, std::span<const float> times)
{
    ClipBounds result;
    result.frames.reserve(times.size());
    std::vector<float> points; // the clip sphere's working set: vertices that were once outside it
    for (float t : times) {
        const FrameBounds frame = evaluator.evaluate(clip, t);
        result.frames.push_back(frame);
        result.box.extend(frame.box);
        if (result.sphere.isEmpty() || !sphereInside(frame.sphere, result.sphere))
            absorbFrame(evaluator.positions(), points, result.sphere);
    }
    // The sphere grew after some frames were absorbed and may have moved off their far points: check every
    // frame that is not inside by its own sphere again, point by point, until one round changes nothing.
    for (bool changed = true; changed;) {
        changed = false;
        for (const FrameBounds& frame : result.frames) {
            if (sphereInside(frame.sphere, result.sphere))
                continue;
            evaluator.evaluate(clip, frame.time);
            ++result.reskinnedFrames;
            changed = absorbFrame(evaluator.positions(), points, result.sphere) || changed;
        }
    }
    return result;
}

std::vector<float> clipKeyTimes(const Clip& clip)
{
    std::vector<float> times;
    for (const Channel& channel : clip.channels)
        times.insert(times.end(), channel.times.begin(), channel.times.end());
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    return times;
}

std::vector<float> evenSampleTimes(float duration, int count)
{
    assert(count >= 1);
    std::vector<float> times;
    times.reserve(static_cast<std::size_t>(count));
    if (count == 1) {
        times.push_back(0.0f);
        return times;
    }
    for (int i = 0; i < count; ++i)
        times.push_back(i + 1 == count ? duration : float(double(duration) * i / (count - 1)));
    return times;
}

std::vector<float> rateSampleTimes(float duration, double fps)
{
    assert(fps > 0.0);
    std::vector<float> times;
    // Frame i at i / fps, counted in integers so that rounding does not accumulate; a frame within a
    // millionth of a frame of the end is the end.
    const double frames = double(duration) * fps;
    const auto whole = static_cast<long long>(std::floor(frames + 1e-6));
    for (long long i = 0; i <= whole; ++i)
        times.push_back(float(double(i) / fps));
    if (times.back() < duration && double(duration) - double(times.back()) > 1e-6 / fps)
        times.push_back(duration);
    else
        times.back() = std::min(times.back(), duration);
    return times;
}

} // namespace rigscope
