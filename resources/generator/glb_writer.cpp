#include "glb_writer.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <limits>

namespace sample {

namespace {

// Appends typed data to buffer 0 and describes it with a bufferView and an accessor.
class ModelBuilder {
public:
    explicit ModelBuilder(tinygltf::Model& model) : m_model(model) { m_model.buffers.emplace_back(); }

    int addAccessor(const void* data, std::size_t count, std::size_t elementBytes, int componentType, int type,
                    int target = 0)
    {
        std::vector<unsigned char>& bytes = m_model.buffers[0].data;
        while (bytes.size() % 4 != 0)
            bytes.push_back(0);
        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteOffset = bytes.size();
        view.byteLength = count * elementBytes;
        view.target = target;
        const auto* begin = static_cast<const unsigned char*>(data);
        bytes.insert(bytes.end(), begin, begin + view.byteLength);
        m_model.bufferViews.push_back(view);

        tinygltf::Accessor accessor;
        accessor.bufferView = static_cast<int>(m_model.bufferViews.size()) - 1;
        accessor.componentType = componentType;
        accessor.type = type;
        accessor.count = count;
        m_model.accessors.push_back(accessor);
        return static_cast<int>(m_model.accessors.size()) - 1;
    }

    // Floats with per-component min/max (required for POSITION and animation inputs; kept for all).
    int addFloats(const std::vector<float>& values, int components, int type, int target = 0)
    {
        const std::size_t count = values.size() / static_cast<std::size_t>(components);
        const int index = addAccessor(values.data(), count, sizeof(float) * static_cast<std::size_t>(components),
                                      TINYGLTF_COMPONENT_TYPE_FLOAT, type, target);
        tinygltf::Accessor& accessor = m_model.accessors[static_cast<std::size_t>(index)];
        accessor.minValues.assign(static_cast<std::size_t>(components), std::numeric_limits<double>::max());
        accessor.maxValues.assign(static_cast<std::size_t>(components), std::numeric_limits<double>::lowest());
        for (std::size_t i = 0; i < values.size(); ++i) {
            const std::size_t c = i % static_cast<std::size_t>(components);
            accessor.minValues[c] = std::min(accessor.minValues[c], static_cast<double>(values[i]));
            accessor.maxValues[c] = std::max(accessor.maxValues[c], static_cast<double>(values[i]));
        }
        return index;
    }

private:
    tinygltf::Model& m_model;
};

template <typename Vec> std::vector<float> flatten(const std::vector<Vec>& v, int components)
{
    std::vector<float> out;
    out.reserve(v.size() * static_cast<std::size_t>(components));
    for (const Vec& e : v)
        for (int c = 0; c < components; ++c)
            out.push_back(e[c]);
    return out;
}

void addNodes(const Skeleton& skeleton, tinygltf::Model& model)
{
    // Node i is joint i; the mesh node comes after the joints.
    for (std::size_t i = 0; i < skeleton.joints.size(); ++i) {
        tinygltf::Node node;
        node.name = skeleton.joints[i].name;
        const glm::vec3 t = skeleton.localTranslation(static_cast<int>(i));
        if (t != glm::vec3(0.0f))
            node.translation = {t.x, t.y, t.z};
        model.nodes.push_back(node);
    }
    for (std::size_t i = 0; i < skeleton.joints.size(); ++i)
        if (skeleton.joints[i].parent >= 0)
            model.nodes[static_cast<std::size_t>(skeleton.joints[i].parent)].children.push_back(static_cast<int>(i));
}

void addSkinnedMesh(const Skeleton& skeleton, const BodyMesh& mesh, ModelBuilder& builder, tinygltf::Model& model)
{
    tinygltf::Material material;
    material.name = "Body_Mat";
    material.pbrMetallicRoughness.baseColorFactor = {0.64, 0.68, 0.74, 1.0};
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    material.pbrMetallicRoughness.roughnessFactor = 0.6;
    model.materials.push_back(material);

    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.material = 0;
    primitive.attributes["POSITION"] =
        builder.addFloats(flatten(mesh.positions, 3), 3, TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER);
    primitive.attributes["NORMAL"] =
        builder.addFloats(flatten(mesh.normals, 3), 3, TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER);
    primitive.attributes["JOINTS_0"] =
        builder.addAccessor(mesh.joints.data(), mesh.joints.size(), sizeof(glm::u16vec4),
                            TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER);
    primitive.attributes["WEIGHTS_0"] =
        builder.addFloats(flatten(mesh.weights, 4), 4, TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER);
    if (mesh.positions.size() <= 65535) {
        std::vector<std::uint16_t> shortIndices(mesh.indices.begin(), mesh.indices.end());
        primitive.indices = builder.addAccessor(shortIndices.data(), shortIndices.size(), sizeof(std::uint16_t),
                                                TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR,
                                                TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    } else {
        primitive.indices = builder.addAccessor(mesh.indices.data(), mesh.indices.size(), sizeof(std::uint32_t),
                                                TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                                                TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    }
    tinygltf::Mesh gltfMesh;
    gltfMesh.name = "Body";
    gltfMesh.primitives.push_back(primitive);
    model.meshes.push_back(gltfMesh);

    // Rest rotations are identity, so each inverse bind matrix just undoes the joint's rest position.
    std::vector<float> inverseBind;
    tinygltf::Skin skin;
    skin.name = "Body_Skin";
    for (std::size_t i = 0; i < skeleton.joints.size(); ++i) {
        skin.joints.push_back(static_cast<int>(i));
        const glm::vec3 p = skeleton.joints[i].position;
        inverseBind.insert(inverseBind.end(), {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -p.x, -p.y, -p.z, 1});
    }
    skin.skeleton = 0;
    skin.inverseBindMatrices = builder.addFloats(inverseBind, 16, TINYGLTF_TYPE_MAT4);
    model.skins.push_back(skin);

    tinygltf::Node node;
    node.name = "Body_Geo";
    node.mesh = 0;
    node.skin = 0;
    model.nodes.push_back(node);
}

const char* interpolationName(TrackInterpolation interpolation)
{
    switch (interpolation) {
    case TrackInterpolation::Step: return "STEP";
    case TrackInterpolation::Linear: return "LINEAR";
    case TrackInterpolation::CubicSpline: return "CUBICSPLINE";
    }
    return "LINEAR";
}

void addClips(const std::vector<ClipData>& clips, ModelBuilder& builder, tinygltf::Model& model)
{
    for (const ClipData& clip : clips) {
        tinygltf::Animation animation;
        animation.name = clip.name;
        for (const Track& track : clip.tracks) {
            tinygltf::AnimationSampler sampler;
            // Each channel gets its own time accessor even where they are equal, as exporters write them.
            sampler.input = builder.addFloats(track.times, 1, TINYGLTF_TYPE_SCALAR);
            const bool rotation = track.path == TrackPath::Rotation;
            sampler.output =
                builder.addFloats(track.values, rotation ? 4 : 3, rotation ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3);
            sampler.interpolation = interpolationName(track.interpolation);
            animation.samplers.push_back(sampler);

            tinygltf::AnimationChannel channel;
            channel.sampler = static_cast<int>(animation.samplers.size()) - 1;
            channel.target_node = track.joint;
            channel.target_path = rotation ? "rotation" : "translation";
            animation.channels.push_back(channel);
        }
        model.animations.push_back(animation);
    }
}

} // namespace

bool writeSampleGlb(const Skeleton& skeleton, const BodyMesh& mesh, const std::vector<ClipData>& clips,
                    const std::string& path, std::string& error)
{
    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "rigscope-make-sample";
    model.asset.copyright = "RigScope sample character; generated, free to use";
    ModelBuilder builder(model);
    addNodes(skeleton, model);
    addSkinnedMesh(skeleton, mesh, builder, model);
    addClips(clips, builder, model);

    tinygltf::Scene scene;
    scene.name = "Sample";
    scene.nodes = {static_cast<int>(model.nodes.size()) - 1, 0}; // the mesh node and the skeleton root
    model.scenes.push_back(scene);
    model.defaultScene = 0;

    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToFile(&model, path, /*embedImages=*/false, /*embedBuffers=*/true,
                                     /*prettyPrint=*/false, /*writeBinary=*/true)) {
        error = "cannot write " + path;
        return false;
    }
    return true;
}

} // namespace sample
