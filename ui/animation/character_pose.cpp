#include "ui/animation/character_pose.h"

#include "core/bounds/skinned_bounds.h"

namespace rigscope::ui {

void CharacterPose::rebuild(const Character& character)
{
    m_character = &character;
    m_evaluator.emplace(character);
    m_local.assign(character.nodes.size(), Transform{});
    m_world.assign(character.nodes.size(), glm::mat4(1.0f));
    m_meshes = buildSkinnedMeshData(character);
    m_jointMatrices.assign(m_meshes.size(), {});
    m_offsets.assign(m_meshes.size(), 0);
    m_normalOffsets.assign(m_meshes.size(), 0);
    std::size_t floats = 0;
    std::size_t normalFloats = 0;
    for (std::size_t i = 0; i < m_meshes.size(); ++i) {
        const SkinnedMeshData& mesh = m_meshes[i];
        if (mesh.skin >= 0)
            m_jointMatrices[i].resize(character.skins[static_cast<std::size_t>(mesh.skin)].joints.size());
        m_offsets[i] = floats;
        m_normalOffsets[i] = normalFloats;
        floats += mesh.positions.size();
        normalFloats += mesh.normals.size();
    }
    m_positions.assign(floats, 0.0f);
    m_normals.assign(normalFloats, 0.0f);
    m_cursorClip = nullptr;
    m_cursors.clear();
    m_sphereContext.reset();
    m_bounds = PoseBounds{};
    {
        // Only its bind-pose bounds are used: the per-frame work is done here, once, for drawing and bounds.
        const SkinnedBoundsEvaluator bindEvaluator(character);
        m_bounds.bindBox = bindEvaluator.bindPose().box;
        m_bounds.bindSphere = bindEvaluator.bindPose().sphere;
    }
    evaluate(nullptr, 0.0f);
}

void CharacterPose::clear()
{
    m_character = nullptr;
    m_evaluator.reset();
    m_local.clear();
    m_world.clear();
    m_meshes.clear();
    m_jointMatrices.clear();
    m_offsets.clear();
    m_normalOffsets.clear();
    m_positions.clear();
    m_normals.clear();
    m_cursors.clear();
    m_cursorClip = nullptr;
    m_bounds = PoseBounds{};
    ++m_serial;
}

std::span<const float> CharacterPose::positions(std::size_t mesh) const
{
    return std::span<const float>(m_positions).subspan(m_offsets[mesh], m_meshes[mesh].positions.size());
}

std::span<const float> CharacterPose::normals(std::size_t mesh) const
{
    return std::span<const float>(m_normals).subspan(m_normalOffsets[mesh], m_meshes[mesh].normals.size());
}

void CharacterPose::evaluate(const Clip* clip, float time)
{
    if (!m_evaluator)
        return;
    if (clip) {
        if (clip != m_cursorClip) {
            // Cursors only speed up sequential sampling; a fresh set for a new clip is always correct.
            m_cursorClip = clip;
            m_cursors.assign(clip->channels.size(), 0u);
        }
        m_evaluator->samplePose(*clip, time, m_local, m_cursors);
    } else {
        m_evaluator->restPose(m_local);
    }
    m_evaluator->computeWorldMatrices(m_local, m_world);

    Aabb box;
    for (std::size_t i = 0; i < m_meshes.size(); ++i) {
        const SkinnedMeshData& mesh = m_meshes[i];
        if (mesh.skin < 0)
            continue;
        buildJointMatrices(m_character->skins[static_cast<std::size_t>(mesh.skin)], m_world, m_jointMatrices[i]);
        const std::span<float> positions = std::span<float>(m_positions).subspan(m_offsets[i], mesh.positions.size());
        const std::span<float> normals = std::span<float>(m_normals).subspan(m_normalOffsets[i], mesh.normals.size());
        const Aabb meshBox = computeSkinnedVertices(mesh, m_jointMatrices[i], positions, normals);
        if (!meshBox.isEmpty())
            box.extend(meshBox);
    }
    m_bounds.box = box;
    m_bounds.sphere = m_positions.empty() ? Sphere{} : computeMinimalSphere(m_positions, box, m_sphereContext);
    m_bounds.outsideBindPose = fractionOutside(m_positions, m_bounds.bindBox);
    ++m_serial;
}

} // namespace rigscope::ui
