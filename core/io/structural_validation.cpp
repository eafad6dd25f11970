#include "core/io/structural_validation.h"

#include "core/rig/hierarchy.h"

#include "core/io/accessor_reader.h"

#include <cmath>
#include <string>
#include <vector>

namespace rigscope::io {

namespace {

std::string at(const char* array, std::size_t index)
{
    return std::string(array) + "[" + std::to_string(index) + "]";
}

// An optional reference: -1 (absent) or a valid index.
bool optionalIndex(int index, std::size_t size)
{
    return index == -1 || (index >= 0 && std::size_t(index) < size);
}

bool requiredIndex(int index, std::size_t size)
{
    return index >= 0 && std::size_t(index) < size;
}

Error badReference(const std::string& place, const char* what, int index, const char* array)
{
    return makeError(place, std::string(what) + " " + std::to_string(index) + " is not a valid " + array + " index");
}

bool allFinite(const std::vector<double>& values)
{
    for (double v : values)
        if (!std::isfinite(v))
            return false;
    return true;
}

Result<void> checkBuffersAndViews(const tinygltf::Model& m)
{
    for (std::size_t i = 0; i < m.bufferViews.size(); ++i) {
        const tinygltf::BufferView& bv = m.bufferViews[i];
        if (bv.byteLength == 0)
            return makeError(at("bufferViews", i), "byteLength is 0");
        if (bv.byteStride != 0 && (bv.byteStride < 4 || bv.byteStride > 252 || bv.byteStride % 4 != 0))
            return makeError(at("bufferViews", i),
                             "byteStride " + std::to_string(bv.byteStride) + " is not a multiple of 4 in 4..252");
        if (Result<void> r = checkBufferViewRange(m, int(i)); !r)
            return r;
    }
    for (std::size_t i = 0; i < m.accessors.size(); ++i) {
        const tinygltf::Accessor& a = m.accessors[i];
        if (!optionalIndex(a.bufferView, m.bufferViews.size()))
            return badReference(at("accessors", i), "bufferView", a.bufferView, "bufferViews");
        if (a.normalized && (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
                             a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
            return makeError(at("accessors", i), "normalized is set on a float or unsigned int accessor");
        if (Result<void> r = checkAccessorRanges(m, int(i)); !r)
            return r;
    }
    for (std::size_t i = 0; i < m.images.size(); ++i) {
        const tinygltf::Image& image = m.images[i];
        if (!optionalIndex(image.bufferView, m.bufferViews.size()))
            return badReference(at("images", i), "bufferView", image.bufferView, "bufferViews");
    }
    for (std::size_t i = 0; i < m.textures.size(); ++i) {
        if (!optionalIndex(m.textures[i].source, m.images.size()))
            return badReference(at("textures", i), "source", m.textures[i].source, "images");
        if (!optionalIndex(m.textures[i].sampler, m.samplers.size()))
            return badReference(at("textures", i), "sampler", m.textures[i].sampler, "samplers");
    }
    return {};
}

Result<void> checkMeshes(const tinygltf::Model& m)
{
    const std::size_t accessors = m.accessors.size();
    for (std::size_t i = 0; i < m.meshes.size(); ++i) {
        const tinygltf::Mesh& mesh = m.meshes[i];
        for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
            const tinygltf::Primitive& prim = mesh.primitives[p];
            const std::string place = at("meshes", i) + "." + at("primitives", p);
            if (prim.mode < 0 || prim.mode > 6)
                return makeError(place, "mode " + std::to_string(prim.mode) + " is not a glTF primitive mode");
            if (!optionalIndex(prim.indices, accessors))
                return badReference(place, "indices", prim.indices, "accessors");
            if (!optionalIndex(prim.material, m.materials.size()))
                return badReference(place, "material", prim.material, "materials");
            for (const auto& [name, index] : prim.attributes)
                if (!requiredIndex(index, accessors))
                    return badReference(place + ".attributes." + name, "accessor", index, "accessors");
            for (std::size_t t = 0; t < prim.targets.size(); ++t)
                for (const auto& [name, index] : prim.targets[t])
                    if (!requiredIndex(index, accessors))
                        return badReference(place + "." + at("targets", t) + "." + name, "accessor", index,
                                            "accessors");
        }
    }
    return {};
}

Result<void> checkNodes(const tinygltf::Model& m)
{
    const std::size_t count = m.nodes.size();
    std::vector<int> parent(count, -1);
    for (std::size_t i = 0; i < count; ++i) {
        const tinygltf::Node& node = m.nodes[i];
        const std::string place = at("nodes", i);
        if (!optionalIndex(node.mesh, m.meshes.size()))
            return badReference(place, "mesh", node.mesh, "meshes");
        if (!optionalIndex(node.skin, m.skins.size()))
            return badReference(place, "skin", node.skin, "skins");
        if (!optionalIndex(node.camera, m.cameras.size()))
            return badReference(place, "camera", node.camera, "cameras");
        if (node.skin >= 0 && node.mesh < 0)
            return makeError(place, "has a skin but no mesh");
        if (!(node.matrix.empty() || node.matrix.size() == 16) ||
            !(node.translation.empty() || node.translation.size() == 3) ||
            !(node.rotation.empty() || node.rotation.size() == 4) || !(node.scale.empty() || node.scale.size() == 3))
            return makeError(place, "matrix/translation/rotation/scale has the wrong number of values");
        if (!allFinite(node.matrix) || !allFinite(node.translation) || !allFinite(node.rotation) ||
            !allFinite(node.scale))
            return makeError(place, "transform has a value that is not finite");
        for (std::size_t c = 0; c < node.children.size(); ++c) {
            const int child = node.children[c];
            if (!requiredIndex(child, count))
                return badReference(place + "." + at("children", c), "node", child, "nodes");
            if (std::size_t(child) == i)
                return makeError(place, "is its own child (node cycle)");
            if (parent[std::size_t(child)] != -1)
                return makeError(at("nodes", std::size_t(child)), "has two parents (nodes[" +
                                                                      std::to_string(parent[std::size_t(child)]) +
                                                                      "] and nodes[" + std::to_string(i) + "])");
            parent[std::size_t(child)] = int(i);
        }
    }
    // With one parent per node, a cycle is a parent chain that never reaches a root.
    if (const int n = findNodeOnParentCycle(count, [&](std::size_t node) { return parent[node]; }); n != -1)
        return makeError(at("nodes", std::size_t(n)), "is part of a node cycle");
    for (std::size_t s = 0; s < m.scenes.size(); ++s)
        for (std::size_t k = 0; k < m.scenes[s].nodes.size(); ++k)
            if (!requiredIndex(m.scenes[s].nodes[k], count))
                return badReference(at("scenes", s) + "." + at("nodes", k), "node", m.scenes[s].nodes[k], "nodes");
    if (!optionalIndex(m.defaultScene, m.scenes.size()))
        return badReference("scene", "scene", m.defaultScene, "scenes");
    return {};
}

Result<void> checkSkins(const tinygltf::Model& m)
{
    for (std::size_t i = 0; i < m.skins.size(); ++i) {
        const tinygltf::Skin& skin = m.skins[i];
        const std::string place = at("skins", i);
        if (skin.joints.empty())
            return makeError(place, "has no joints");
        std::vector<bool> seen(m.nodes.size(), false);
        for (std::size_t j = 0; j < skin.joints.size(); ++j) {
            const int joint = skin.joints[j];
            if (!requiredIndex(joint, m.nodes.size()))
                return badReference(place + "." + at("joints", j), "node", joint, "nodes");
            if (seen[std::size_t(joint)])
                return makeError(place + "." + at("joints", j), "nodes[" + std::to_string(joint) + "] is listed twice");
            seen[std::size_t(joint)] = true;
        }
        if (!optionalIndex(skin.skeleton, m.nodes.size()))
            return badReference(place, "skeleton", skin.skeleton, "nodes");
        if (!optionalIndex(skin.inverseBindMatrices, m.accessors.size()))
            return badReference(place, "inverseBindMatrices", skin.inverseBindMatrices, "accessors");
        if (skin.inverseBindMatrices >= 0) {
            const tinygltf::Accessor& a = m.accessors[std::size_t(skin.inverseBindMatrices)];
            const std::string ibm = accessorPlace(skin.inverseBindMatrices);
            if (a.type != TINYGLTF_TYPE_MAT4 || a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
                return makeError(place, "inverseBindMatrices " + ibm + " is not a float MAT4 accessor");
            if (a.count != skin.joints.size())
                return makeError(place, "inverseBindMatrices " + ibm + " has " + std::to_string(a.count) +
                                            " matrices for " + std::to_string(skin.joints.size()) + " joints");
        }
    }
    return {};
}

// Morph targets of the mesh instanced by `node`, or 0.
std::size_t morphTargetCount(const tinygltf::Model& m, int node)
{
    const int mesh = m.nodes[std::size_t(node)].mesh;
    if (mesh < 0 || m.meshes[std::size_t(mesh)].primitives.empty())
        return 0;
    return m.meshes[std::size_t(mesh)].primitives.front().targets.size();
}

Result<void> checkAnimations(const tinygltf::Model& m)
{
    for (std::size_t i = 0; i < m.animations.size(); ++i) {
        const tinygltf::Animation& anim = m.animations[i];
        const std::string place = at("animations", i);
        for (std::size_t s = 0; s < anim.samplers.size(); ++s) {
            const tinygltf::AnimationSampler& sampler = anim.samplers[s];
            const std::string sp = place + "." + at("samplers", s);
            if (!requiredIndex(sampler.input, m.accessors.size()))
                return badReference(sp, "input", sampler.input, "accessors");
            if (!requiredIndex(sampler.output, m.accessors.size()))
                return badReference(sp, "output", sampler.output, "accessors");
            if (sampler.interpolation != "LINEAR" && sampler.interpolation != "STEP" &&
                sampler.interpolation != "CUBICSPLINE")
                return makeError(sp,
                                 "interpolation '" + sampler.interpolation + "' is not LINEAR, STEP or CUBICSPLINE");
            const tinygltf::Accessor& input = m.accessors[std::size_t(sampler.input)];
            if (input.type != TINYGLTF_TYPE_SCALAR || input.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
                return makeError(sp, "input " + accessorPlace(sampler.input) + " is not a float SCALAR accessor");
        }
        for (std::size_t c = 0; c < anim.channels.size(); ++c) {
            const tinygltf::AnimationChannel& ch = anim.channels[c];
            const std::string cp = place + "." + at("channels", c);
            if (!requiredIndex(ch.sampler, anim.samplers.size()))
                return badReference(cp, "sampler", ch.sampler, "samplers");
            if (!optionalIndex(ch.target_node, m.nodes.size()))
                return badReference(cp + ".target", "node", ch.target_node, "nodes");
            std::size_t components = 0;
            int expectedType = TINYGLTF_TYPE_VEC3;
            if (ch.target_path == "translation" || ch.target_path == "scale") {
                components = 1;
            } else if (ch.target_path == "rotation") {
                components = 1;
                expectedType = TINYGLTF_TYPE_VEC4;
            } else if (ch.target_path == "weights") {
                expectedType = TINYGLTF_TYPE_SCALAR;
                components = ch.target_node >= 0 ? morphTargetCount(m, ch.target_node) : 0;
                if (components == 0 && ch.target_node >= 0)
                    return makeError(cp, "animates weights of a node whose mesh has no morph targets");
            } else {
                return makeError(cp + ".target",
                                 "path '" + ch.target_path + "' is not translation, rotation, scale or weights");
            }
            if (ch.target_node < 0)
                continue; // animates no node: readers ignore it, and so does the importer
            const tinygltf::AnimationSampler& sampler = anim.samplers[std::size_t(ch.sampler)];
            const tinygltf::Accessor& input = m.accessors[std::size_t(sampler.input)];
            const tinygltf::Accessor& output = m.accessors[std::size_t(sampler.output)];
            const std::string op = "output " + accessorPlace(sampler.output);
            if (output.type != expectedType)
                return makeError(cp, op + " has the wrong type for path " + ch.target_path);
            if (output.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT &&
                !(output.normalized && expectedType != TINYGLTF_TYPE_VEC3))
                return makeError(cp, op + " must be float (or normalized integers for rotation/weights)");
            const std::size_t perKey = (sampler.interpolation == "CUBICSPLINE" ? 3 : 1) * components;
            if (output.count != input.count * perKey)
                return makeError(place + "." + at("samplers", std::size_t(ch.sampler)),
                                 op + " has " + std::to_string(output.count) + " elements, expected " +
                                     std::to_string(input.count * perKey) + " for " + std::to_string(input.count) +
                                     " keys (" + sampler.interpolation + ")");
        }
    }
    return {};
}

} // namespace

Result<void> validateGltfStructure(const tinygltf::Model& model)
{
    if (Result<void> r = checkBuffersAndViews(model); !r)
        return r;
    if (Result<void> r = checkMeshes(model); !r)
        return r;
    if (Result<void> r = checkNodes(model); !r)
        return r;
    if (Result<void> r = checkSkins(model); !r)
        return r;
    return checkAnimations(model);
}

} // namespace rigscope::io
