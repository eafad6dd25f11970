#pragma once
// The one frame evaluator of RigScope, used by the GUI and the CLI alike: pose -> world matrices -> joint
// matrices -> skinned positions (and normals, on request) -> per-mesh boxes, the box and exact minimal
// sphere of the selected skinned meshes, the fraction of their vertices outside the bind-pose box, and the
// bounds of the whole character (every skinned mesh plus the rigid meshes joints carry).
//
// A FrameEvaluator holds the scratch of one thread (local transforms, joint matrices, sphere warm starts,
// playback cursors); it writes each frame into a caller-owned PosedFrame, so a GUI can keep several frames
// (double or triple buffering) and hand them between threads. After construction nothing allocates:
// evaluate() is allocation-free for any clip and time.
//
// Non-finite results (a vertex or joint of 1e37 that overflows to infinity) are reported, never looped on:
// FrameBounds::finite is false and the spheres are unboundedSphere().
//
// Lifetime: keeps a pointer to the CharacterEvaluation, which must outlive it.

#include "core/evaluation/character_evaluation.h"

#include <span>
#include <vector>

namespace rigscope {

struct FrameBounds {
    float time = 0.0f;            // seconds into the clip (0 for the rest pose)
    Aabb box;                     // the selected skinned meshes, world units
    Sphere sphere;                // their exact minimal sphere, world units
    float outsideBindPose = 0.0f; // fraction [0, 1] of their vertices outside the bind-pose box
    BoundsPair character;         // every skinned mesh and every attached rigid mesh, world units
    bool finite = true;           // false when some coordinate was infinite or NaN (spheres unbounded)
};

// One evaluated frame. Positions are world space, 3 floats per vertex, laid out as
// [selected skinned meshes][the other skinned meshes][attached rigid meshes]; use the accessors.
struct PosedFrame {
    FrameBounds bounds;
    std::vector<glm::mat4> world; // per node
    std::vector<float> positions;
    std::vector<float> normals;  // the skinned meshes' normals when requested (and present), else empty
    std::vector<Aabb> meshBoxes; // per skinned mesh, in CharacterEvaluation order
    std::uint64_t serial = 0;    // incremented by every evaluate() into this frame

    // Skinned mesh `mesh` (index into CharacterEvaluation::skinnedMeshes()).
    std::span<const float> skinnedPositions(std::size_t mesh) const;
    std::span<const float> skinnedNormals(std::size_t mesh) const; // empty without normals
    std::span<const float> selectedPositions() const { return {positions.data(), m_selectedFloats}; }
    std::span<const float> characterPositions() const { return positions; }

private:
    friend class FrameEvaluator;
    std::vector<std::size_t> m_meshOffset;   // per skinned mesh: first float in positions
    std::vector<std::size_t> m_normalOffset; // per skinned mesh: first float in normals (or npos)
    std::vector<std::size_t> m_meshFloats;   // per skinned mesh
    std::size_t m_selectedFloats = 0;
};

struct FrameEvaluatorOptions {
    std::vector<int> selection; // skinned meshes (indices into skinnedMeshes()) the box/sphere are of; empty: all
    bool normals = false;       // skin the normals too (for drawing)
};

class FrameEvaluator {
public:
    // Out-of-range selection indices are a caller mistake (asserted).
    explicit FrameEvaluator(const CharacterEvaluation& evaluation, FrameEvaluatorOptions options = {});

    const CharacterEvaluation& evaluation() const { return *m_evaluation; }
    const std::vector<int>& selection() const { return m_selection; }
    std::size_t selectedVertexCount() const;
    std::size_t characterVertexCount() const { return m_totalFloats / 3; } // skinned and attached rigid
    // The bind-pose bounds of the selection (the evaluation's own when everything is selected).
    const BoundsPair& bindPose() const { return m_bindPose; }

    // A frame with every buffer sized for this evaluator (the only allocation; reuse it).
    PosedFrame makeFrame() const;

    // Poses the character (clip null: the rest pose, time ignored; else the clip sampled at `time`
    // seconds) into `frame`, which must come from makeFrame() of this evaluator. Returns frame.bounds.
    // Playing forwards is cheapest (key searches resume where the last call left them, spheres are warm
    // started from the last frame's support points); any order gives the same result up to the last bit
    // of the sphere's rounding, and exactly the same after resetWarmStart().
    const FrameBounds& evaluate(const Clip* clip, float time, PosedFrame& frame);

    // The support points of the last evaluate()'s spheres: indices into frame.selectedPositions() and
    // frame.characterPositions() (0 to 4 points on each sphere's boundary that define it).
    std::span<const std::uint32_t> selectedSupport() const { return m_selectedSphere.supportIndices(); }
    std::span<const std::uint32_t> characterSupport() const
    {
        return m_totalFloats == m_selectedFloats ? m_selectedSphere.supportIndices()
                                                 : m_characterSphere.supportIndices();
    }

    // The block maxima of the last evaluate()'s spheres' final scans (MinimalSphereContext::lastBlockMaxima),
    // measured from those spheres' centres; empty for a frame that was not finite.
    std::span<const float> selectedBlockMaxima() const { return m_selectedSphere.lastBlockMaxima(); }
    std::span<const float> characterBlockMaxima() const
    {
        return m_totalFloats == m_selectedFloats ? m_selectedSphere.lastBlockMaxima()
                                                 : m_characterSphere.lastBlockMaxima();
    }

    // Forgets the spheres' warm start, so the next frame's result depends on that frame alone (clip bounds
    // reset it at fixed frame blocks to give identical results for any thread count). The spheres then start
    // from the bind-pose sphere's support points, as a new evaluator does: on Xbot that is one scan of the
    // vertices (8 us) where a cold start (from the points touching the box) took 170 us.
    void resetWarmStart();

private:
    const CharacterEvaluation* m_evaluation;
    FrameEvaluatorOptions m_options;
    std::vector<int> m_selection;
    std::vector<int> m_order; // skinned meshes in buffer order: the selection first
    BoundsPair m_bindPose;
    std::vector<std::uint32_t> m_seed; // the bind-pose sphere's support points (indices into the selection)
    std::vector<Transform> m_local;
    std::vector<JointMatrix4x3> m_joints;
    const Clip* m_cursorClip = nullptr;
    std::vector<std::uint32_t> m_cursors;
    MinimalSphereContext m_selectedSphere;
    MinimalSphereContext m_characterSphere;
    // Layout, copied into every frame by makeFrame().
    std::vector<std::size_t> m_meshOffset, m_normalOffset, m_meshFloats;
    std::vector<std::size_t> m_rigidOffset; // per attached rigid mesh (index into m_attached)
    std::vector<int> m_attached;            // rigid meshes counted in the character's bounds
    std::size_t m_selectedFloats = 0, m_skinnedFloats = 0, m_totalFloats = 0, m_normalFloats = 0;
};

} // namespace rigscope
