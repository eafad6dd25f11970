#pragma once
// Live bounds of a character's skinned meshes: per frame (box, exact minimal sphere, fraction of the
// vertices outside the bind-pose box), the bind-pose bounds engines cull with by default, and clip bounds
// (one static box and sphere that hold every vertex at every sampled time of a clip).
//
// All bounds are in world space. "Bind pose" is the mesh as stored in the file (the POSITION bind shape)
// placed by the rest-pose world matrix of the node that instances it: the volume an engine that never
// skins its bounds culls with (three.js before r151 culled a SkinnedMesh with its geometry's bounds under
// the mesh's matrixWorld). For files whose mesh node carries a scale the joints do not (Mixamo exports
// under an Armature scaled 0.01), that volume is far from the skinned mesh: the fraction outside is 1.

#include "core/animation/pose.h"
#include "core/bounds/aabb.h"
#include "core/bounds/bounding_sphere.h"
#include "core/rig/character.h"
#include "core/skinning/skinning.h"

#include <span>
#include <vector>

namespace rigscope {

struct FrameBounds {
    float time = 0.0f;            // seconds into the clip (0 for the rest pose)
    Aabb box;                     // world units
    Sphere sphere;                // exact minimal sphere, world units
    float outsideBindPose = 0.0f; // fraction [0, 1] of the vertices outside the bind-pose box
};

struct BoundsPair {
    Aabb box;
    Sphere sphere;
};

// Evaluates one selection of skinned meshes frame after frame; all buffers are allocated once here, so
// evaluate() does not allocate. Keeps a pointer to `character`, which must outlive it and not change.
class SkinnedBoundsEvaluator {
public:
    // `selection`: indices into buildSkinnedMeshData(character) (empty: every skinned mesh, combined).
    // Out-of-range indices are a caller mistake (asserted).
    explicit SkinnedBoundsEvaluator(const Character& character, std::vector<int> selection = {});

    const std::vector<SkinnedMeshData>& meshes() const { return m_meshes; } // every skinned mesh
    const std::vector<int>& selection() const { return m_selection; }
    std::size_t vertexCount() const { return m_positions.size() / 3; } // of the selection

    const BoundsPair& bindPose() const { return m_bindPose; }

    // Poses the character (clip null: the rest pose, time ignored; else the clip sampled at `time`), skins
    // the selected meshes and returns their combined bounds. Playing a clip forwards is cheapest (the
    // key search resumes where the previous frame left it); any order gives the same result.
    FrameBounds evaluate(const Clip* clip, float time);

    // The skinned positions of the last evaluate(), selected meshes concatenated in selection order.
    std::span<const float> positions() const { return m_positions; }
    // Box of each selected mesh at the last evaluate(), in selection order.
    std::span<const Aabb> meshBoxes() const { return m_meshBoxes; }
    MinimalSphereContext& sphereContext() { return m_sphereContext; }

private:
    const Character* m_character;
    PoseEvaluator m_pose;
    std::vector<SkinnedMeshData> m_meshes;
    std::vector<int> m_selection;
    std::vector<std::size_t> m_offsets; // first float of each selected mesh in m_positions
    std::vector<Transform> m_local;
    const Clip* m_cursorClip = nullptr;   // the clip m_cursors belong to
    std::vector<std::uint32_t> m_cursors; // playback cursors, one per channel of m_cursorClip
    std::vector<glm::mat4> m_world;
    std::vector<JointMatrix4x3> m_joints;
    std::vector<float> m_positions;
    std::vector<Aabb> m_meshBoxes;
    BoundsPair m_bindPose;
    MinimalSphereContext m_sphereContext;
};

// Fraction [0, 1] of the points outside `box` (0 for no points).
float fractionOutside(std::span<const float> xyz, const Aabb& box);

struct ClipBounds {
    std::vector<FrameBounds> frames; // one per sample time, in the order given
    Aabb box;                        // union of the frame boxes
    Sphere sphere;                   // minimal sphere of every vertex at every sampled time
    int reskinnedFrames = 0;         // frames evaluated a second time to settle the sphere (statistics)
};

// Evaluates `times` of `clip` (null: the rest pose, one frame per time) and the clip bounds. The sphere is
// exact over the union of the sampled frames' vertices: it is grown frame by frame from the points that
// fall outside it, then every frame whose own sphere sticks out of the result is skinned again and checked
// point by point, until no point is outside.
ClipBounds computeClipBounds(SkinnedBoundsEvaluator& evaluator, const Clip* clip, std::span<const float> times);

// Every key time of every channel of the clip, sorted, duplicates removed.
std::vector<float> clipKeyTimes(const Clip& clip);
// `count` times evenly spaced from 0 to `duration` inclusive (one sample: time 0). count >= 1.
std::vector<float> evenSampleTimes(float duration, int count);
// 0, 1/fps, 2/fps, ... up to `duration`, and `duration` itself when the rate does not land on it. fps > 0.
std::vector<float> rateSampleTimes(float duration, double fps);

} // namespace rigscope
