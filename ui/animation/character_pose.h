#pragma once
// The character in one pose, ready to draw and measure: node world matrices; per skinned mesh the joint
// matrices and skinned world-space positions and normals; and the live bounds of all skinned vertices
// (box, exact minimal sphere, fraction outside the bind-pose box) beside the bind-pose bounds engines use.
// All math is core's (PoseEvaluator, buildJointMatrices, computeSkinnedVertices, computeMinimalSphere,
// SkinnedBoundsEvaluator::bindPose, fractionOutside); this class owns the buffers, sized once per
// character, so playing a clip allocates nothing per frame.
//
// Positions of all skinned meshes are one contiguous array (mesh i at positionOffset(i)), so the bounds
// of the whole character are computed over it directly.
//
// Lifetime: rebuild() keeps a pointer to the character; call it again whenever the document's character is
// replaced, before the next evaluate().

#include "core/animation/pose.h"
#include "core/bounds/aabb.h"
#include "core/bounds/bounding_sphere.h"
#include "core/skinning/skinning.h"

#include <optional>
#include <span>
#include <vector>

namespace rigscope::ui {

struct PoseBounds {
    Aabb box;                     // live: of the skinned vertices, world units
    Sphere sphere;                // live: exact minimal sphere
    float outsideBindPose = 0.0f; // fraction [0, 1] of the vertices outside the bind-pose box
    Aabb bindBox;                 // the bind-pose bounds (core/bounds/skinned_bounds.h), fixed per character
    Sphere bindSphere;
};

class CharacterPose {
public:
    void rebuild(const Character& character);
    void clear();

    bool isValid() const { return m_evaluator.has_value(); }

    // The rest pose (clip == nullptr) or `clip` sampled at `time` seconds.
    void evaluate(const Clip* clip, float time);

    const Character* character() const { return m_character; }
    const std::vector<glm::mat4>& worldMatrices() const { return m_world; }
    const std::vector<SkinnedMeshData>& meshes() const { return m_meshes; }
    // Skinned positions (3 floats per vertex) of mesh i, or of all meshes concatenated.
    std::span<const float> positions(std::size_t mesh) const;
    std::span<const float> positions() const { return m_positions; }
    // Skinned normals of mesh i (empty when the mesh has none).
    std::span<const float> normals(std::size_t mesh) const;
    const PoseBounds& bounds() const { return m_bounds; }
    // The live box (empty when there is no skinned mesh).
    const Aabb& box() const { return m_bounds.box; }
    // Incremented by every evaluate(), so a viewer can tell whether it has uploaded the latest frame.
    std::uint64_t serial() const { return m_serial; }

private:
    const Character* m_character = nullptr;
    std::optional<PoseEvaluator> m_evaluator;
    std::vector<Transform> m_local;
    std::vector<glm::mat4> m_world;
    std::vector<SkinnedMeshData> m_meshes;
    std::vector<std::vector<JointMatrix4x3>> m_jointMatrices; // per mesh
    std::vector<std::size_t> m_offsets;                       // per mesh, first float in m_positions
    std::vector<float> m_positions;
    std::vector<float> m_normals; // same layout as m_positions (meshes without normals take no room)
    std::vector<std::size_t> m_normalOffsets;
    std::vector<std::uint32_t> m_cursors; // playback cursors of the last clip
    const Clip* m_cursorClip = nullptr;
    MinimalSphereContext m_sphereContext;
    PoseBounds m_bounds;
    std::uint64_t m_serial = 0;
};

} // namespace rigscope::ui
