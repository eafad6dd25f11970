#pragma once
// The rig model: what a glTF file said about a character, kept close to the file (one entry per glTF
// node/skin/mesh/animation, in file order) so that counts and indices reported to the user match the
// file. Plain data, freely copyable and editable; hot loops build their own compact arrays from it.
// Units are the file's (glTF: metres, radians, seconds). Indices are into the vectors of Character;
// -1 means "none".

#include "core/rig/shared_array.h"
#include "core/rig/shared_floats.h"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace rigscope {

// A local TRS transform. glm::quat is constructed as (w, x, y, z); glTF stores rotations as x, y, z, w.
struct Transform {
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};

    glm::mat4 toMatrix() const;
};

struct Node {
    std::string name;
    int parent = -1;
    std::vector<int> children; // in file order
    // The rest (file) transform. When the file gave a matrix, `rest` is its TRS decomposition and
    // `restMatrix` the matrix itself (a matrix node cannot be animated by the spec).
    Transform rest;
    bool hasMatrix = false;
    glm::mat4 restMatrix{1.0f};
    int mesh = -1; // glTF mesh instanced by this node
    int skin = -1; // glTF skin applied to that mesh
};

struct Skin {
    std::string name;
    std::vector<int> joints;                    // node indices, in the file's order
    std::vector<glm::mat4> inverseBindMatrices; // one per joint (identity when the file gives none)
    int skeleton = -1;                          // the file's `skeleton` node, or -1
};

// One mesh primitive with everything skinning and drawing need. Vertex arrays are parallel.
// The arrays are SharedArrays: primitives that read one accessor (POSITION, NORMAL, indices, or the same
// JOINTS_n/WEIGHTS_n sets under the same skin joint count) hold one array after import, and primitives
// without indices of one vertex count share one generated 0..n-1 list; copying a primitive or a character
// copies no vertex data. Change them through their mutating members (set, mutableData, push_back, ...),
// which unshare first.
struct Primitive {
    SharedArray<glm::vec3> positions;
    SharedArray<glm::vec3> normals;     // empty when the file has none
    SharedArray<glm::u16vec4> joints;   // JOINTS_0 (skin joint indices); empty for a rigid primitive
    SharedArray<glm::vec4> weights;     // WEIGHTS_0, renormalised to sum 1; empty for a rigid primitive
    SharedArray<std::uint32_t> indices; // triangle list (3 per triangle); generated 0..n-1 when absent
    int mode = 4;                       // glTF primitive mode; only triangles (4) are drawn
    int material = -1;
    int influences = 0;                  // influences per vertex in the file (0, 4, 8, ...)
    std::uint32_t truncatedVertices = 0; // vertices that had more than 4 non-zero influences (4 largest kept)

    bool isSkinned() const { return !joints.empty(); }
    std::size_t vertexCount() const { return positions.size(); }
    std::size_t triangleCount() const { return mode == 4 ? indices.size() / 3 : 0; }
};

struct Mesh {
    std::string name;
    std::vector<Primitive> primitives;
};

enum class AnimationPath : std::uint8_t { Translation, Rotation, Scale, Weights };
enum class Interpolation : std::uint8_t { Step, Linear, CubicSpline };

const char* toString(AnimationPath path);          // "translation", "rotation", "scale", "weights"
const char* toString(Interpolation interpolation); // "STEP", "LINEAR", "CUBICSPLINE"

// One glTF channel with its sampler resolved. `values` is flat: for LINEAR/STEP, keyCount() * components
// floats; for CUBICSPLINE, keyCount() * 3 * components (in-tangent, value, out-tangent per key, as in the file).
// Rotations are x, y, z, w. `components` is 3 (translation, scale), 4 (rotation) or the morph target count.
// `times` and `values` are SharedFloats: channels imported from one sampler input (or output) accessor share
// one array (copy-on-write), so copying a channel or a character copies no key data; after import,
// times.sharesStorageWith(other.times) tells that two channels read the same input accessor.
struct Channel {
    int targetNode = -1;
    AnimationPath path = AnimationPath::Translation;
    Interpolation interpolation = Interpolation::Linear;
    int components = 3;
    SharedFloats times; // seconds, strictly increasing after validation
    SharedFloats values;
    int sourceSampler = -1; // index of the sampler in the file's animation (for export)

    std::size_t keyCount() const { return times.size(); }
};

struct Clip {
    std::string name;
    std::vector<Channel> channels;               // in the file's channel order
    float startTime() const;                     // min first key time over channels (0 when empty)
    float endTime() const;                       // max last key time over channels (0 when empty)
    float duration() const { return endTime(); } // glTF clips play from 0, so duration is the last key time
};

struct Character {
    std::string sourcePath; // the file it was imported from (as given by the user)
    std::vector<Node> nodes;
    std::vector<int> sceneRoots; // root nodes of the default scene (or of all parentless nodes)
    std::vector<Skin> skins;
    std::vector<Mesh> meshes;
    std::vector<Clip> clips;
    std::vector<std::string> warnings; // things imported but worth telling the user (e.g. >4 influences)

    // Nodes that instance a mesh with a skin, in node order.
    std::vector<int> skinnedMeshNodes() const;
};

} // namespace rigscope
