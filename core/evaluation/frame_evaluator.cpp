#include "core/evaluation/frame_evaluator.h"

#include "core/bounds/point_scan.h"
#include "core/evaluation/rigid_transform.h"

#include <algorithm>
#include <cassert>
#include <limits>

namespace rigscope {

namespace {

constexpr std::size_t kNoNormals = std::numeric_limits<std::size_t>::max();

} // namespace

std::span<const float> PosedFrame::skinnedPositions(std::size_t mesh) const
{
    return {positions.data() + m_meshOffset[mesh], m_meshFloats[mesh]};
}

std::span<const float> PosedFrame::skinnedNormals(std::size_t mesh) const
{
    if (m_normalOffset[mesh] == kNoNormals)
        return {};
    return {normals.data() + m_normalOffset[mesh], m_meshFloats[mesh]};
}

FrameEvaluator::FrameEvaluator(const CharacterEvaluation& evaluation, FrameEvaluatorOptions options)
    : m_evaluation(&evaluation), m_options(std::move(options)), m_selection(m_options.selection)
{
    const std::vector<SkinnedMeshData>& meshes = evaluation.skinnedMeshes();
    const bool all = m_selection.empty();
    if (all)
        for (int i = 0; i < int(meshes.size()); ++i)
            m_selection.push_back(i);
    std::vector<std::uint8_t> selected(meshes.size(), 0);
    for (int index : m_selection) {
        assert(index >= 0 && std::size_t(index) < meshes.size());
        selected[std::size_t(index)] = 1;
    }
    m_order = m_selection;
    for (int i = 0; i < int(meshes.size()); ++i)
        if (!selected[std::size_t(i)])
            m_order.push_back(i);

    m_meshOffset.assign(meshes.size(), 0);
    m_normalOffset.assign(meshes.size(), kNoNormals);
    m_meshFloats.assign(meshes.size(), 0);
    std::size_t floats = 0;
    for (std::size_t k = 0; k < m_order.size(); ++k) {
        const std::size_t mesh = std::size_t(m_order[k]);
        m_meshOffset[mesh] = floats;
        m_meshFloats[mesh] = meshes[mesh].positions.size();
        floats += meshes[mesh].positions.size();
        if (k + 1 == m_selection.size())
            m_selectedFloats = floats;
        if (m_options.normals && !meshes[mesh].normals.empty()) {
            m_normalOffset[mesh] = m_normalFloats;
            m_normalFloats += meshes[mesh].normals.size();
        }
    }
    m_skinnedFloats = floats;
    for (int r = 0; r < int(evaluation.rigidMeshes().size()); ++r)
        if (evaluation.rigidMeshes()[std::size_t(r)].isAttached()) {
            m_attached.push_back(r);
            m_rigidOffset.push_back(floats);
            floats += evaluation.rigidMeshes()[std::size_t(r)].positions.size();
        }
    m_totalFloats = floats;

    m_local.resize(evaluation.pose().nodeCount());
    m_joints.resize(evaluation.maxJointCount());

    if (all) {
        m_bindPose = evaluation.bindPose();
        m_seed = evaluation.bindPoseSupport();
    } else {
        // The selection's own bind pose: the stored shapes placed by their nodes' rest matrices.
        std::vector<glm::mat4> world(m_local.size());
        evaluation.pose().restPose(m_local);
        evaluation.pose().computeWorldMatrices(m_local, world);
        std::vector<float> placed(m_selectedFloats);
        for (int index : m_selection) {
            const SkinnedMeshData& mesh = meshes[std::size_t(index)];
            const std::span<float> out(placed.data() + m_meshOffset[std::size_t(index)], mesh.positions.size());
            m_bindPose.box.extend(transformPoints(world[std::size_t(mesh.node)], mesh.positions, out));
        }
        MinimalSphereContext cold;
        m_bindPose.sphere = computeMinimalSphere(placed, m_bindPose.box, cold);
        m_seed.assign(cold.supportIndices().begin(), cold.supportIndices().end());
    }
    resetWarmStart();
}

std::size_t FrameEvaluator::selectedVertexCount() const
{
    return m_selectedFloats / 3;
}

PosedFrame FrameEvaluator::makeFrame() const
{
    PosedFrame frame;
    frame.world.assign(m_local.size(), glm::mat4(1.0f));
    frame.positions.assign(m_totalFloats, 0.0f);
    frame.normals.assign(m_normalFloats, 0.0f);
    frame.meshBoxes.assign(m_evaluation->skinnedMeshes().size(), Aabb{});
    frame.m_meshOffset = m_meshOffset;
    frame.m_normalOffset = m_normalOffset;
    frame.m_meshFloats = m_meshFloats;
    frame.m_selectedFloats = m_selectedFloats;
    return frame;
}

void FrameEvaluator::resetWarmStart()
{
    // Selected vertices come first in the character's positions, so the seed's indices hold for both.
    m_selectedSphere.seed(m_seed, m_selectedFloats / 3);
    m_characterSphere.seed(m_seed, m_totalFloats / 3);
}

const FrameBounds& FrameEvaluator::evaluate(const Clip* clip, float time, PosedFrame& frame)
{
    assert(frame.positions.size() == m_totalFloats && frame.world.size() == m_local.size());
    const CharacterEvaluation& evaluation = *m_evaluation;
    const Character& character = evaluation.character();
    if (clip) {
        if (clip != m_cursorClip) {
            // Cursors only speed up sequential sampling; a fresh set for another clip is always right.
            m_cursorClip = clip;
            m_cursors.assign(clip->channels.size(), 0u);
        }
        evaluation.pose().samplePose(*clip, time, m_local, m_cursors);
    } else {
        evaluation.pose().restPose(m_local);
    }
    evaluation.pose().computeWorldMatrices(m_local, frame.world);

    FrameBounds& bounds = frame.bounds;
    bounds = FrameBounds{};
    bounds.time = clip ? time : 0.0f;
    const std::vector<SkinnedMeshData>& meshes = evaluation.skinnedMeshes();
    // Aabb::extend drops NaN corners, so finiteness is decided per mesh box, before they are merged.
    bool finite = true;
    for (std::size_t k = 0; k < m_order.size(); ++k) {
        const std::size_t index = std::size_t(m_order[k]);
        const SkinnedMeshData& mesh = meshes[index];
        const Skin& skin = character.skins[std::size_t(mesh.skin)];
        const std::span<JointMatrix4x3> joints(m_joints.data(), skin.joints.size());
        buildJointMatrices(skin, frame.world, joints);
        const std::span<float> out(frame.positions.data() + m_meshOffset[index], mesh.positions.size());
        const std::span<float> normals =
            m_normalOffset[index] == kNoNormals
                ? std::span<float>{}
                : std::span<float>(frame.normals.data() + m_normalOffset[index], mesh.normals.size());
        frame.meshBoxes[index] = computeSkinnedVertices(mesh, joints, out, normals);
        finite = finite && (frame.meshBoxes[index].isEmpty() || isFinite(frame.meshBoxes[index]));
        if (k < m_selection.size())
            bounds.box.extend(frame.meshBoxes[index]);
        bounds.character.box.extend(frame.meshBoxes[index]);
    }
    for (std::size_t a = 0; a < m_attached.size(); ++a) {
        const RigidMeshData& rigid = evaluation.rigidMeshes()[std::size_t(m_attached[a])];
        const std::span<float> out(frame.positions.data() + m_rigidOffset[a], rigid.positions.size());
        const Aabb box = transformPoints(frame.world[std::size_t(rigid.node)], rigid.positions, out);
        finite = finite && (box.isEmpty() || isFinite(box));
        bounds.character.box.extend(box);
    }
    bounds.finite = finite;
    if (!finite) {
        // No sphere scan on infinite or NaN coordinates: report the frame as unbounded at once.
        bounds.sphere = bounds.character.sphere = unboundedSphere();
        bounds.outsideBindPose = 1.0f;
        resetWarmStart();
        ++frame.serial;
        return bounds;
    }
    const std::span<const float> selected = frame.selectedPositions();
    bounds.sphere = computeMinimalSphere(selected, bounds.box, m_selectedSphere);
    if (m_totalFloats == m_selectedFloats)
        bounds.character.sphere = bounds.sphere;
    else
        bounds.character.sphere =
            computeMinimalSphere(frame.characterPositions(), bounds.character.box, m_characterSphere);
    bounds.outsideBindPose = fractionOutside(selected, m_bindPose.box);
    ++frame.serial;
    return bounds;
}

} // namespace rigscope
