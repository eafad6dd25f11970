#pragma once
// 4-influence linear blend skinning over flat arrays, written for the machine: one pre-built 4x3 matrix
// per joint, no allocation, call or type branch per vertex. Output is in world space by the glTF rule
// (the transform of the node instancing the mesh does not apply to a skinned mesh).

#include "core/bounds/aabb.h"
#include "core/rig/character.h"

#include <cstdint>
#include <span>
#include <vector>

namespace rigscope {

// A joint's skinning matrix (jointWorld * inverseBind), its top three rows stored row-major:
// row r = (m[0][r], m[1][r], m[2][r], m[3][r]) so the inner loop reads 12 contiguous floats.
struct JointMatrix4x3 {
    float rows[3][4];
};

// The compact evaluation data of one skinned mesh (all skinned primitives of one node concatenated),
// built once from the rig model.
//
// Influences are stored sorted by decreasing weight; a zero weight's joint index repeats the vertex's
// first joint, so every index is valid. Each block of kSkinBlock consecutive vertices records how many
// influences its vertices use at most, so the kernel skips the zero weights after that count without a
// branch per vertex. A block whose every vertex has weight 1 on one and the same joint (a rigid segment:
// robots, armour, props; 87 % of Xbot's vertices) is marked rigid, and the AVX-512 kernel transforms it
// sixteen vertices at a time by that joint's matrix alone. Code that edits the arrays must call
// updateBlockInfluences() afterwards.
constexpr std::size_t kSkinBlock = 32;

struct SkinnedMeshData {
    int node = -1; // the node instancing the mesh
    int mesh = -1;
    int skin = -1;
    std::vector<float> positions;       // 3 per vertex, bind shape as in the file
    std::vector<float> normals;         // 3 per vertex, or empty (when any skinned primitive lacks normals)
    std::vector<std::uint16_t> joints;  // 4 per vertex (indices into the skin's joints)
    std::vector<float> weights;         // 4 per vertex, decreasing, summing to 1 as imported
    std::vector<std::uint32_t> indices; // triangle list into the concatenated vertices (triangle primitives only)
    std::vector<std::uint8_t> blockInfluences; // per block of kSkinBlock vertices: its largest influence count (1-4)
    std::vector<std::uint8_t> blockRigid;      // per block: 1 when it is kSkinBlock vertices of weight 1 on one joint
    // skin.joints.size(): the size of the joint matrix span to pass. Not 16-bit: a skin may list more joints
    // than JOINTS_0 can address (65,536 and more), and the span must still hold them all.
    std::size_t jointCount = 0;

    std::size_t vertexCount() const { return positions.size() / 3; }
};

// Recomputes mesh.blockInfluences and mesh.blockRigid from mesh.weights and mesh.joints.
void updateBlockInfluences(SkinnedMeshData& mesh);

// One SkinnedMeshData per node that instances a skinned mesh, in node order. Primitives of such a mesh
// that carry no JOINTS_0/WEIGHTS_0 are left out (the glTF rule requires them on every primitive).
std::vector<SkinnedMeshData> buildSkinnedMeshData(const Character& character);

// out[j] = world[skin.joints[j]] * skin.inverseBindMatrices[j], as JointMatrix4x3. out.size() == joints;
// world holds one matrix per node of the character (as PoseEvaluator::computeWorldMatrices writes them).
void buildJointMatrices(const Skin& skin, std::span<const glm::mat4> worldMatrices, std::span<JointMatrix4x3> out);

// Skins every vertex of `mesh` into outPositions (3 floats per vertex). When outNormals is non-empty the
// normals are skinned too, by the inverse transpose of the blended upper 3x3 as the glTF spec asks (so a
// non-uniformly scaled joint keeps normals perpendicular to the surface), renormalised; a normal whose
// blended matrix is singular, or whose result is zero, is written as zero.
// Returns the box of the skinned positions, computed in the same pass (empty for an empty mesh).
// Preconditions (asserted): jointMatrices.size() >= mesh.jointCount, outPositions.size() == 3 * vertices,
// outNormals empty or 3 * vertices with mesh.normals present. Runs the best kernel of this CPU (chosen
// once at run time). The AVX2 and AVX-512 kernels give the same bits; the portable one agrees with them up
// to float rounding.
Aabb computeSkinnedVertices(const SkinnedMeshData& mesh, std::span<const JointMatrix4x3> jointMatrices,
                            std::span<float> outPositions, std::span<float> outNormals = {});

// The kernels, each able to run where the CPU has what the ones before it need. Avx512 skins positions
// four vertices per step (with normals it runs the AVX2 kernel, whose normal transform is per vertex).
enum class SkinningKernel { Portable, Avx2, Avx512 };
SkinningKernel bestSkinningKernel(); // what computeSkinnedVertices runs
bool skinningKernelAvailable(SkinningKernel kernel);
const char* skinningKernelName(SkinningKernel kernel);
// computeSkinnedVertices with a given kernel, for tests and benchmarks; `kernel` must be available.
Aabb computeSkinnedVerticesWith(SkinningKernel kernel, const SkinnedMeshData& mesh,
                                std::span<const JointMatrix4x3> jointMatrices, std::span<float> outPositions,
                                std::span<float> outNormals = {});

} // namespace rigscope
