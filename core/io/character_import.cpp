#include "core/io/character_import.h"

#include "core/io/accessor_reader.h"
#include "core/rig/validate.h"

#include <glm/gtc/type_ptr.hpp>
#include <glm/gtx/matrix_decompose.hpp>

#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <new>
#include <unordered_map>

namespace rigscope {

namespace {

// Extensions that change how geometry is stored; without them the accessors mean nothing.
bool isUnsupportedRequiredExtension(const std::string& name)
{
    return name == "KHR_draco_mesh_compression" || name == "EXT_meshopt_compression";
}

std::string primitivePlace(std::size_t mesh, std::size_t primitive)
{
    return "meshes[" + std::to_string(mesh) + "].primitives[" + std::to_string(primitive) + "]";
}

// The mesh and skin data the import decodes, counted at every use. The Character holds one array per
// accessor (primitives share it), but every consumer that lays primitives out for a hot loop (skinned mesh
// data, the viewport's vertex buffers) copies each use, so counting uses bounds those copies too.
struct ImportBudget {
    std::uint64_t decodedLeft = 0;
    std::uint64_t virtualLeft = kMaxVirtualBytesPerImport;

    static ImportBudget forModel(const tinygltf::Model& model)
    {
        std::uint64_t bufferBytes = 0;
        for (const tinygltf::Buffer& buffer : model.buffers)
            bufferBytes += buffer.data.size();
        return ImportBudget{kMaxDecodedBytesPerBufferByte * bufferBytes + kMaxVirtualBytesPerImport};
    }

    Result<void> spend(const tinygltf::Model& model, int index)
    {
        if (index < 0 || std::size_t(index) >= model.accessors.size())
            return {}; // the reader reports it
        const tinygltf::Accessor& a = model.accessors[std::size_t(index)];
        const io::ElementLayout layout = io::elementLayout(a.componentType, a.type);
        // Decoded to 4-byte floats or integers, whatever the component size.
        const std::uint64_t bytes = std::uint64_t(a.count) * std::uint64_t(layout.components) * 4u;
        if (a.bufferView < 0) {
            if (bytes > virtualLeft)
                return makeError(io::accessorPlace(index),
                                 "accessors without a bufferView, counted at every use, exceed " +
                                     std::to_string(kMaxVirtualBytesPerImport) + " bytes of decoded data");
            virtualLeft -= bytes;
        }
        if (bytes > decodedLeft)
            return makeError(io::accessorPlace(index),
                             "mesh and skin data, counted at every use of an accessor, exceed " +
                                 std::to_string(kMaxDecodedBytesPerBufferByte) + " times the buffers' size plus " +
                                 std::to_string(kMaxVirtualBytesPerImport) + " bytes");
        decodedLeft -= bytes;
        return {};
    }
};

// Skin attributes of one primitive after merging its JOINTS_n/WEIGHTS_n sets into 4 influences, with the
// counts its warnings report. Primitives that read the same sets under the same joint count share it.
struct SkinAttributes {
    SharedArray<glm::u16vec4> joints;
    SharedArray<glm::vec4> weights;
    int influences = 0;
    std::uint32_t truncatedVertices = 0; // more than 4 non-zero influences
    std::uint32_t unweighted = 0;        // all weights zero
    std::uint32_t offUnitSum = 0;        // file weights not summing to 1 (the spec requires it)
    float worstSum = 1.0f;
};
using SkinSets =
    std::pair<std::vector<std::pair<int, int>>, std::size_t>; // (JOINTS_n, WEIGHTS_n) accessors, joint count

// Node transforms are doubles in tinygltf and floats here: a value beyond FLT_MAX (or a NaN, which JSON
// cannot spell but a corrupt number parser could produce) would turn every world matrix below the node
// into infinities or NaNs, so it is refused where it is read.
Result<void> finiteTransform(const tinygltf::Node& node, const std::string& place)
{
    const std::pair<const char*, const std::vector<double>*> properties[] = {{"matrix", &node.matrix},
                                                                             {"translation", &node.translation},
                                                                             {"rotation", &node.rotation},
                                                                             {"scale", &node.scale}};
    for (const auto& [name, values] : properties)
        for (std::size_t k = 0; k < values->size(); ++k)
            if (!std::isfinite(float((*values)[k]))) {
                char number[32];
                std::snprintf(number, sizeof number, "%g", (*values)[k]);
                return makeError(place + "." + name + "[" + std::to_string(k) + "]",
                                 std::string("value ") + number + " is not a finite 32-bit float");
            }
    return {};
}

struct Importer {
    const tinygltf::Model& m;
    Character c;
    ImportBudget budget = ImportBudget::forModel(m);
    // What each accessor (or set of them) became, for the next primitive that reads it: the import decodes
    // an accessor once and every primitive on it holds the same array.
    std::map<int, SharedArray<glm::vec3>> vec3Of{};                 // POSITION / NORMAL, by accessor
    std::map<int, SharedArray<std::uint32_t>> indicesOf{};          // by accessor
    std::map<std::size_t, SharedArray<std::uint32_t>> identityOf{}; // generated 0..n-1, by vertex count
    std::map<SkinSets, SkinAttributes> skinOf{};

    Result<std::vector<float>> readFloats(int index)
    {
        if (Result<void> r = budget.spend(m, index); !r)
            return r.error();
        return io::readAccessorAsFloats(m, index);
    }

    Result<void> nodes()
    {
        c.nodes.resize(m.nodes.size());
        for (std::size_t i = 0; i < m.nodes.size(); ++i) {
            const tinygltf::Node& src = m.nodes[i];
            Node& dst = c.nodes[i];
            dst.name = src.name;
            dst.mesh = src.mesh;
            dst.skin = src.skin;
            dst.children = src.children;
            if (Result<void> r = finiteTransform(src, "nodes[" + std::to_string(i) + "]"); !r)
                return r;
            if (src.matrix.size() == 16) {
                float values[16];
                for (int k = 0; k < 16; ++k)
                    values[k] = float(src.matrix[std::size_t(k)]);
                dst.hasMatrix = true;
                dst.restMatrix = glm::make_mat4(values); // glTF matrices are column-major, as glm's
                glm::vec3 skew;
                glm::vec4 perspective;
                if (!glm::decompose(dst.restMatrix, dst.rest.scale, dst.rest.rotation, dst.rest.translation, skew,
                                    perspective))
                    return makeError("nodes[" + std::to_string(i) + "]", "matrix cannot be decomposed into TRS");
            } else {
                if (src.translation.size() == 3)
                    dst.rest.translation = glm::vec3(src.translation[0], src.translation[1], src.translation[2]);
                if (src.rotation.size() == 4)
                    dst.rest.rotation = glm::quat(float(src.rotation[3]), float(src.rotation[0]),
                                                  float(src.rotation[1]), float(src.rotation[2]));
                if (src.scale.size() == 3)
                    dst.rest.scale = glm::vec3(src.scale[0], src.scale[1], src.scale[2]);
                dst.restMatrix = dst.rest.toMatrix();
            }
        }
        for (std::size_t i = 0; i < m.nodes.size(); ++i)
            for (int child : m.nodes[i].children)
                c.nodes[std::size_t(child)].parent = int(i);

        const int scene = m.defaultScene >= 0 ? m.defaultScene : (m.scenes.empty() ? -1 : 0);
        if (scene >= 0) {
            // glTF requires the scene's nodes to be unique; one listed twice is one root, said once.
            std::vector<bool> listed(c.nodes.size(), false);
            std::size_t repeats = 0;
            int firstRepeat = -1;
            for (int root : m.scenes[std::size_t(scene)].nodes) {
                if (listed[std::size_t(root)]) {
                    if (repeats++ == 0)
                        firstRepeat = root;
                    continue;
                }
                listed[std::size_t(root)] = true;
                if (c.nodes[std::size_t(root)].parent == -1)
                    c.sceneRoots.push_back(root);
            }
            if (repeats > 0)
                c.warnings.push_back("scenes[" + std::to_string(scene) + "].nodes: " + std::to_string(repeats) +
                                     " repeated entries (first: node " + std::to_string(firstRepeat) +
                                     "), counted once");
        } else {
            for (int i = 0; i < int(c.nodes.size()); ++i)
                if (c.nodes[std::size_t(i)].parent == -1)
                    c.sceneRoots.push_back(i);
        }
        return {};
    }

    Result<void> skins()
    {
        for (std::size_t i = 0; i < m.skins.size(); ++i) {
            const tinygltf::Skin& src = m.skins[i];
            Skin dst;
            dst.name = src.name;
            dst.joints = src.joints;
            dst.skeleton = src.skeleton;
            if (src.inverseBindMatrices >= 0) {
                Result<std::vector<float>> values = readFloats(src.inverseBindMatrices);
                if (!values)
                    return values.error();
                dst.inverseBindMatrices.resize(src.joints.size());
                for (std::size_t j = 0; j < src.joints.size(); ++j) {
                    const float* v = values->data() + j * 16;
                    if (!std::all_of(v, v + 16, [](float x) { return std::isfinite(x); }))
                        return makeError("skins[" + std::to_string(i) + "]",
                                         "inverse bind matrix " + std::to_string(j) + " of " +
                                             io::accessorPlace(src.inverseBindMatrices) + " is not finite");
                    dst.inverseBindMatrices[j] = glm::make_mat4(v);
                }
            } else {
                dst.inverseBindMatrices.assign(src.joints.size(), glm::mat4(1.0f));
            }
            c.skins.push_back(std::move(dst));
        }
        return {};
    }

    // The fewest joints among the skins applied to mesh `mesh` (joint indices must be below it), or 0
    // when no node skins this mesh.
    std::size_t jointLimit(int mesh) const
    {
        std::size_t limit = 0;
        bool any = false;
        for (const tinygltf::Node& node : m.nodes) {
            if (node.mesh != mesh || node.skin < 0)
                continue;
            const std::size_t joints = m.skins[std::size_t(node.skin)].joints.size();
            limit = any ? std::min(limit, joints) : joints;
            any = true;
        }
        return limit;
    }

    // POSITION or NORMAL (VEC3, finite), `vertices` elements unless 0.
    Result<SharedArray<glm::vec3>> vec3Attribute(const tinygltf::Primitive& prim, const std::string& name,
                                                 const std::string& place, std::size_t vertices)
    {
        const int index = prim.attributes.at(name);
        const tinygltf::Accessor& a = m.accessors[std::size_t(index)];
        if (a.type != TINYGLTF_TYPE_VEC3)
            return makeError(place + ".attributes." + name, io::accessorPlace(index) + " has the wrong type");
        if (vertices != 0 && a.count != vertices)
            return makeError(place + ".attributes." + name, io::accessorPlace(index) + " has " +
                                                                std::to_string(a.count) + " elements for " +
                                                                std::to_string(vertices) + " vertices");
        if (Result<void> r = budget.spend(m, index); !r)
            return r.error();
        if (auto shared = vec3Of.find(index); shared != vec3Of.end())
            return shared->second;
        Result<std::vector<float>> flat = io::readAccessorAsFloats(m, index);
        if (!flat)
            return flat.error();
        const char* what = name == "POSITION" ? "vertex " : "normal ";
        std::vector<glm::vec3> values(flat->size() / 3);
        for (std::size_t v = 0; v < values.size(); ++v) {
            values[v] = glm::vec3((*flat)[v * 3], (*flat)[v * 3 + 1], (*flat)[v * 3 + 2]);
            if (!std::isfinite(values[v].x) || !std::isfinite(values[v].y) || !std::isfinite(values[v].z))
                return makeError(place + ".attributes." + name, what + std::to_string(v) + " is not finite");
        }
        return vec3Of.emplace(index, std::move(values)).first->second;
    }

    Result<void> skinWeights(const tinygltf::Primitive& prim, const std::string& place, std::size_t jointCount,
                             Primitive& out)
    {
        int sets = 0;
        while (prim.attributes.count("JOINTS_" + std::to_string(sets)) &&
               prim.attributes.count("WEIGHTS_" + std::to_string(sets)))
            ++sets;
        if (sets == 0) {
            if (prim.attributes.count("JOINTS_0") || prim.attributes.count("WEIGHTS_0"))
                return makeError(place, "has only one of JOINTS_0 and WEIGHTS_0");
            return {};
        }
        const std::size_t vertices = out.positions.size();
        SkinSets key{{}, jointCount};
        for (int s = 0; s < sets; ++s) {
            const std::string jn = "JOINTS_" + std::to_string(s), wn = "WEIGHTS_" + std::to_string(s);
            const int ji = prim.attributes.at(jn), wi = prim.attributes.at(wn);
            const tinygltf::Accessor& ja = m.accessors[std::size_t(ji)];
            const tinygltf::Accessor& wa = m.accessors[std::size_t(wi)];
            if (ja.type != TINYGLTF_TYPE_VEC4 || (ja.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                                                  ja.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT))
                return makeError(place + ".attributes." + jn,
                                 io::accessorPlace(ji) + " is not VEC4 of unsigned byte/short");
            if (wa.type != TINYGLTF_TYPE_VEC4 ||
                !(wa.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
                  (wa.normalized && (wa.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                     wa.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT))))
                return makeError(place + ".attributes." + wn,
                                 io::accessorPlace(wi) + " is not VEC4 of float or normalized unsigned byte/short");
            if (ja.count != vertices || wa.count != vertices)
                return makeError(place,
                                 jn + "/" + wn + " counts differ from the vertex count " + std::to_string(vertices));
            for (int index : {ji, wi})
                if (Result<void> r = budget.spend(m, index); !r)
                    return r;
            key.first.emplace_back(ji, wi);
        }
        auto shared = skinOf.find(key);
        if (shared == skinOf.end()) {
            Result<SkinAttributes> merged = mergeInfluences(key, place, vertices);
            if (!merged)
                return merged.error();
            shared = skinOf.emplace(std::move(key), std::move(*merged)).first;
        }
        const SkinAttributes& skin = shared->second;
        out.influences = skin.influences;
        out.joints = skin.joints;
        out.weights = skin.weights;
        out.truncatedVertices = skin.truncatedVertices;
        if (skin.truncatedVertices > 0)
            c.warnings.push_back(place + ": " + std::to_string(skin.truncatedVertices) +
                                 " vertices have more than 4 influences; kept the 4 largest, renormalised");
        if (skin.unweighted > 0)
            c.warnings.push_back(place + ": " + std::to_string(skin.unweighted) + " vertices have all weights zero");
        if (skin.offUnitSum > 0)
            c.warnings.push_back(place + ": " + std::to_string(skin.offUnitSum) +
                                 " vertices have weights that do not sum to 1 (worst sum " +
                                 std::to_string(skin.worstSum) + "); renormalised");
        return {};
    }

    // Decodes the JOINTS_n/WEIGHTS_n sets of `key` (checked by skinWeights) into 4 influences per vertex.
    Result<SkinAttributes> mergeInfluences(const SkinSets& key, const std::string& place, std::size_t vertices)
    {
        const std::size_t sets = key.first.size();
        const std::size_t jointCount = key.second;
        std::vector<std::vector<std::uint32_t>> joints(sets);
        std::vector<std::vector<float>> weights(sets);
        for (std::size_t s = 0; s < sets; ++s) {
            const auto [ji, wi] = key.first[s];
            const std::string jn = "JOINTS_" + std::to_string(s), wn = "WEIGHTS_" + std::to_string(s);
            Result<std::vector<std::uint32_t>> j = io::readAccessorAsUints(m, ji);
            if (!j)
                return j.error();
            Result<std::vector<float>> w = io::readAccessorAsFloats(m, wi);
            if (!w)
                return w.error();
            if (jointCount > 0)
                for (std::size_t k = 0; k < j->size(); ++k)
                    if ((*j)[k] >= jointCount)
                        return makeError(place + ".attributes." + jn, "joint index " + std::to_string((*j)[k]) +
                                                                          " at vertex " + std::to_string(k / 4) +
                                                                          " is not below the skin's joint count " +
                                                                          std::to_string(jointCount));
            for (std::size_t k = 0; k < w->size(); ++k)
                if (!std::isfinite((*w)[k]) || (*w)[k] < 0.0f)
                    return makeError(place + ".attributes." + wn,
                                     "weight at vertex " + std::to_string(k / 4) + " is negative or not finite");
            joints[s] = std::move(*j);
            weights[s] = std::move(*w);
        }

        SkinAttributes out;
        out.influences = int(4 * sets);
        std::vector<glm::u16vec4> outJoints(vertices);
        std::vector<glm::vec4> outWeights(vertices);
        std::vector<std::pair<float, std::uint32_t>> influences(4 * sets);
        for (std::size_t v = 0; v < vertices; ++v) {
            std::size_t nonZero = 0;
            for (std::size_t s = 0; s < sets; ++s)
                for (std::size_t k = 0; k < 4; ++k) {
                    const float w = weights[s][v * 4 + k];
                    influences[s * 4 + k] = {w, joints[s][v * 4 + k]};
                    nonZero += w > 0.0f ? 1 : 0;
                }
            float fileSum = 0.0f;
            for (const auto& influence : influences)
                fileSum += influence.first;
            // The validator's tolerance is a few ulps per weight; normalized u8 weights round to 1/255 steps,
            // so anything within 1% is exporter rounding rather than a rig problem worth a warning.
            if (fileSum > 0.0f && std::abs(fileSum - 1.0f) > 0.01f) {
                ++out.offUnitSum;
                if (std::abs(fileSum - 1.0f) > std::abs(out.worstSum - 1.0f))
                    out.worstSum = fileSum;
            }
            if (sets > 1) {
                // Non-zero influences first in file order, so a vertex that fits in 4 keeps its layout;
                // past 4, the largest weights win (ties keep file order: deterministic).
                std::stable_partition(influences.begin(), influences.end(),
                                      [](const auto& i) { return i.first > 0.0f; });
                if (nonZero > 4) {
                    std::stable_sort(influences.begin(), influences.end(),
                                     [](const auto& a, const auto& b) { return a.first > b.first; });
                    ++out.truncatedVertices;
                }
            }
            float sum = 0.0f;
            for (int k = 0; k < 4; ++k)
                sum += influences[std::size_t(k)].first;
            glm::vec4 w(0.0f);
            glm::u16vec4 j(0);
            for (int k = 0; k < 4; ++k) {
                w[k] = sum > 0.0f ? influences[std::size_t(k)].first / sum : 0.0f;
                j[k] = std::uint16_t(influences[std::size_t(k)].second);
            }
            if (sum <= 0.0f)
                ++out.unweighted;
            outJoints[v] = j;
            outWeights[v] = w;
        }
        out.joints = std::move(outJoints);
        out.weights = std::move(outWeights);
        return out;
    }

    Result<void> primitive(std::size_t meshIndex, std::size_t primIndex, std::size_t jointCount, Primitive& out)
    {
        const tinygltf::Primitive& prim = m.meshes[meshIndex].primitives[primIndex];
        const std::string place = primitivePlace(meshIndex, primIndex);
        out.mode = prim.mode;
        out.material = prim.material;
        if (!prim.attributes.count("POSITION"))
            return makeError(place, "has no POSITION attribute");
        Result<SharedArray<glm::vec3>> positions = vec3Attribute(prim, "POSITION", place, 0);
        if (!positions)
            return positions.error();
        const std::size_t vertices = positions->size();
        if (vertices > std::size_t(std::numeric_limits<std::uint32_t>::max()))
            return makeError(place, "more vertices than 32-bit indices can address");
        out.positions = std::move(*positions);
        if (prim.attributes.count("NORMAL")) {
            Result<SharedArray<glm::vec3>> normals = vec3Attribute(prim, "NORMAL", place, vertices);
            if (!normals)
                return normals.error();
            out.normals = std::move(*normals);
        }
        if (Result<void> r = skinWeights(prim, place, jointCount, out); !r)
            return r;

        if (prim.indices >= 0) {
            const tinygltf::Accessor& a = m.accessors[std::size_t(prim.indices)];
            if (a.type != TINYGLTF_TYPE_SCALAR)
                return makeError(place + ".indices", io::accessorPlace(prim.indices) + " is not SCALAR");
            if (Result<void> r = budget.spend(m, prim.indices); !r)
                return r;
            auto shared = indicesOf.find(prim.indices);
            if (shared == indicesOf.end()) {
                Result<std::vector<std::uint32_t>> indices = io::readAccessorAsUints(m, prim.indices);
                if (!indices)
                    return indices.error();
                shared = indicesOf.emplace(prim.indices, std::move(*indices)).first;
            }
            // Checked at every use: primitives sharing indices may have different vertex counts.
            const SharedArray<std::uint32_t>& indices = shared->second;
            for (std::size_t k = 0; k < indices.size(); ++k)
                if (indices[k] >= vertices)
                    return makeError(place + ".indices", "index " + std::to_string(indices[k]) + " at position " +
                                                             std::to_string(k) + " is not below the vertex count " +
                                                             std::to_string(vertices));
            out.indices = indices;
        } else {
            auto shared = identityOf.find(vertices);
            if (shared == identityOf.end()) {
                std::vector<std::uint32_t> identity(vertices);
                for (std::size_t v = 0; v < vertices; ++v)
                    identity[v] = std::uint32_t(v);
                shared = identityOf.emplace(vertices, std::move(identity)).first;
            }
            out.indices = shared->second;
        }
        return {};
    }

    Result<void> meshes()
    {
        c.meshes.resize(m.meshes.size());
        for (std::size_t i = 0; i < m.meshes.size(); ++i) {
            c.meshes[i].name = m.meshes[i].name;
            const std::size_t jointCount = jointLimit(int(i));
            c.meshes[i].primitives.resize(m.meshes[i].primitives.size());
            for (std::size_t p = 0; p < m.meshes[i].primitives.size(); ++p)
                if (Result<void> r = primitive(i, p, jointCount, c.meshes[i].primitives[p]); !r)
                    return r;
        }
        return {};
    }

    Result<void> clips()
    {
        std::unordered_map<int, SharedFloats> timesOf;  // by input accessor index
        std::unordered_map<int, SharedFloats> valuesOf; // by output accessor index
        for (std::size_t a = 0; a < m.animations.size(); ++a) {
            const tinygltf::Animation& anim = m.animations[a];
            const std::string place = "animations[" + std::to_string(a) + "]";
            Clip clip;
            clip.name = anim.name;
            for (std::size_t ci = 0; ci < anim.channels.size(); ++ci) {
                const tinygltf::AnimationChannel& src = anim.channels[ci];
                if (src.target_node < 0) {
                    c.warnings.push_back(place + ".channels[" + std::to_string(ci) +
                                         "]: no target node; not a clip channel (written back as it is)");
                    continue;
                }
                const tinygltf::AnimationSampler& sampler = anim.samplers[std::size_t(src.sampler)];
                const std::string sp = place + ".samplers[" + std::to_string(src.sampler) + "]";
                Channel ch;
                ch.targetNode = src.target_node;
                ch.sourceSampler = src.sampler;
                if (src.target_path == "translation") {
                    ch.path = AnimationPath::Translation;
                    ch.components = 3;
                } else if (src.target_path == "rotation") {
                    ch.path = AnimationPath::Rotation;
                    ch.components = 4;
                } else if (src.target_path == "scale") {
                    ch.path = AnimationPath::Scale;
                    ch.components = 3;
                } else {
                    ch.path = AnimationPath::Weights;
                    const int mesh = m.nodes[std::size_t(src.target_node)].mesh;
                    ch.components = int(m.meshes[std::size_t(mesh)].primitives.front().targets.size());
                }
                ch.interpolation = sampler.interpolation == "STEP"          ? Interpolation::Step
                                   : sampler.interpolation == "CUBICSPLINE" ? Interpolation::CubicSpline
                                                                            : Interpolation::Linear;
                // Channels on one input (output) accessor share its array: read and check it once.
                if (auto shared = timesOf.find(sampler.input); shared != timesOf.end()) {
                    ch.times = shared->second;
                } else {
                    Result<std::vector<float>> times = io::readAccessorAsFloats(m, sampler.input);
                    if (!times)
                        return times.error();
                    for (std::size_t k = 0; k < times->size(); ++k) {
                        const float t = (*times)[k];
                        if (!std::isfinite(t))
                            return makeError(sp + ".input", "key time " + std::to_string(k) + " of " +
                                                                io::accessorPlace(sampler.input) + " is not finite");
                        if (k > 0 && !(t > (*times)[k - 1]))
                            return makeError(sp + ".input",
                                             "key times of " + io::accessorPlace(sampler.input) +
                                                 " are not strictly increasing at key " + std::to_string(k) + " (" +
                                                 std::to_string((*times)[k - 1]) + " then " + std::to_string(t) + ")");
                    }
                    ch.times = std::move(*times);
                    timesOf.emplace(sampler.input, ch.times);
                }
                if (auto shared = valuesOf.find(sampler.output); shared != valuesOf.end()) {
                    ch.values = shared->second;
                } else {
                    Result<std::vector<float>> values = io::readAccessorAsFloats(m, sampler.output);
                    if (!values)
                        return values.error();
                    for (std::size_t k = 0; k < values->size(); ++k)
                        if (!std::isfinite((*values)[k]))
                            return makeError(sp + ".output", "value " + std::to_string(k) + " of " +
                                                                 io::accessorPlace(sampler.output) + " is not finite");
                    ch.values = std::move(*values);
                    valuesOf.emplace(sampler.output, ch.values);
                }
                clip.channels.push_back(std::move(ch));
            }
            c.clips.push_back(std::move(clip));
        }
        return {};
    }
};

} // namespace

Result<Character> importCharacter(const GltfDocument& document)
{
    assert(document.model);
    const tinygltf::Model& model = *document.model;
    const auto withFile = [&](Error e) {
        e.file = document.path;
        return e;
    };
    for (const std::string& ext : model.extensionsRequired)
        if (isUnsupportedRequiredExtension(ext))
            return withFile(makeError("extensionsRequired", "requires " + ext + ", which RigScope does not read"));
    try {
        Importer importer{model, {}};
        importer.c.sourcePath = document.path;
        importer.c.warnings = document.warnings;
        for (auto step : {&Importer::nodes, &Importer::skins, &Importer::meshes, &Importer::clips})
            if (Result<void> r = (importer.*step)(); !r)
                return withFile(r.error());
        if (Result<void> r = validate(importer.c); !r)
            return withFile(r.error());
        return std::move(importer.c);
    } catch (const std::bad_alloc&) {
        return Error{document.path, {}, "out of memory while importing"};
    }
}

Result<Character> loadCharacter(const std::string& path, const ReadOptions& options)
{
    Result<GltfDocument> document = readGltfDocument(path, options);
    if (!document)
        return document.error();
    return importCharacter(*document);
}

} // namespace rigscope
