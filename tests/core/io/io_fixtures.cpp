#include "tests/core/io/io_fixtures.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <cstring>
#include <tiny_gltf.h>

namespace rigscope::test {

namespace {

template <typename T>
int addTyped(FixtureBuilder& b, const std::vector<T>& values, std::size_t count, int componentType, int type,
             bool normalized = false)
{
    return b.addAccessor(values.data(), count, componentType, type, normalized);
}

int addJoints(FixtureBuilder& b, const std::vector<int>& joints, int componentType)
{
    if (componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) {
        std::vector<std::uint8_t> v(joints.begin(), joints.end());
        return addTyped(b, v, v.size() / 4, componentType, TINYGLTF_TYPE_VEC4);
    }
    std::vector<std::uint16_t> v(joints.begin(), joints.end());
    return addTyped(b, v, v.size() / 4, componentType, TINYGLTF_TYPE_VEC4);
}

int addWeights(FixtureBuilder& b, const std::vector<float>& weights, int componentType)
{
    if (componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
        return addTyped(b, weights, weights.size() / 4, componentType, TINYGLTF_TYPE_VEC4);
    if (componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) {
        std::vector<std::uint8_t> v;
        for (float w : weights)
            v.push_back(std::uint8_t(std::lround(w * 255.0f)));
        return addTyped(b, v, v.size() / 4, componentType, TINYGLTF_TYPE_VEC4, true);
    }
    std::vector<std::uint16_t> v;
    for (float w : weights)
        v.push_back(std::uint16_t(std::lround(w * 65535.0f)));
    return addTyped(b, v, v.size() / 4, componentType, TINYGLTF_TYPE_VEC4, true);
}

int addIndices(FixtureBuilder& b, const std::vector<std::uint32_t>& indices, int componentType)
{
    if (componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE)
        return addTyped(b, std::vector<std::uint8_t>(indices.begin(), indices.end()), indices.size(), componentType,
                        TINYGLTF_TYPE_SCALAR);
    if (componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
        return addTyped(b, std::vector<std::uint16_t>(indices.begin(), indices.end()), indices.size(), componentType,
                        TINYGLTF_TYPE_SCALAR);
    return addTyped(b, indices, indices.size(), componentType, TINYGLTF_TYPE_SCALAR);
}

// POSITION accessors must carry min/max (the glTF-Validator requires them).
void setVec3Bounds(tinygltf::Model& m, int accessor, const std::vector<float>& xyz)
{
    std::vector<double> lo(3, 1e30), hi(3, -1e30);
    for (std::size_t i = 0; i < xyz.size(); ++i) {
        lo[i % 3] = std::min(lo[i % 3], double(xyz[i]));
        hi[i % 3] = std::max(hi[i % 3], double(xyz[i]));
    }
    m.accessors[std::size_t(accessor)].minValues = lo;
    m.accessors[std::size_t(accessor)].maxValues = hi;
}

QJsonValue editValue(const QJsonValue& current, QStringList path, const QJsonValue* value)
{
    const QString key = path.takeFirst();
    bool isIndex = false;
    const int index = key.toInt(&isIndex);
    if (isIndex) {
        QJsonArray array = current.toArray();
        while (array.size() <= index)
            array.append(QJsonValue());
        if (path.isEmpty()) {
            if (value)
                array[index] = *value;
            else
                array.removeAt(index);
        } else {
            array[index] = editValue(array[index], path, value);
        }
        return array;
    }
    QJsonObject object = current.toObject();
    if (path.isEmpty()) {
        if (value)
            object[key] = *value;
        else
            object.remove(key);
    } else {
        object[key] = editValue(object[key], path, value);
    }
    return object;
}

} // namespace

QByteArray tinyPng()
{
    // 1x1 opaque red pixel, a valid PNG (signature, IHDR, IDAT, IEND with their CRCs).
    static const unsigned char png[] = {
        0x89, 0x50, 0x4E, 0x47, 0x0D, 0x0A, 0x1A, 0x0A, 0x00, 0x00, 0x00, 0x0D, 0x49, 0x48, 0x44, 0x52, 0x00, 0x00,
        0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x02, 0x00, 0x00, 0x00, 0x90, 0x77, 0x53, 0xDE, 0x00, 0x00, 0x00,
        0x0C, 0x49, 0x44, 0x41, 0x54, 0x08, 0xD7, 0x63, 0xF8, 0xCF, 0xC0, 0x00, 0x00, 0x03, 0x01, 0x01, 0x00, 0x18,
        0xDD, 0x8D, 0xB0, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4E, 0x44, 0xAE, 0x42, 0x60, 0x82};
    return QByteArray(reinterpret_cast<const char*>(png), sizeof(png));
}

void buildFixture(FixtureBuilder& b, const FixtureSpec& spec)
{
    tinygltf::Model& m = b.model();
    const int root = b.addNode("root");
    const int hips = b.addNode("hips", root, {0, 1, 0});
    const int spine = b.addNode("spine", hips, {0, 0.5, 0});
    const int chest = b.addNode("chest", spine, {0, 0.5, 0});
    const int neck = b.addNode("neck", chest, {0, 0.5, 0});
    b.addNode("head", neck, {0, 0.2, 0}, {0, 0, 0, 1}, {1, 1, 1});
    const int body = b.addNode("body", root);
    m.nodes[std::size_t(body)].mesh = 0;
    m.nodes[std::size_t(body)].skin = 0;

    tinygltf::Skin skin;
    skin.name = "rig";
    skin.joints = {hips, spine, chest, neck, hips + 4};
    skin.skeleton = hips;
    if (spec.inverseBindMatrices) {
        std::vector<float> ibm;
        for (int j = 0; j < 5; ++j) {
            const float matrix[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -float(j), 0, 1};
            ibm.insert(ibm.end(), matrix, matrix + 16);
        }
        skin.inverseBindMatrices = b.addFloats(ibm, TINYGLTF_TYPE_MAT4);
    }
    m.skins.push_back(skin);

    const std::vector<float> positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    const std::vector<float> normals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    if (spec.interleaved) {
        std::vector<float> interleaved;
        for (int v = 0; v < 4; ++v) {
            interleaved.insert(interleaved.end(), positions.begin() + v * 3, positions.begin() + v * 3 + 3);
            interleaved.insert(interleaved.end(), normals.begin() + v * 3, normals.begin() + v * 3 + 3);
        }
        const int view = b.addBufferView(interleaved.data(), interleaved.size() * 4, 24, 34962);
        for (int k = 0; k < 2; ++k) {
            tinygltf::Accessor a;
            a.bufferView = view;
            a.byteOffset = std::size_t(k) * 12;
            a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
            a.type = TINYGLTF_TYPE_VEC3;
            a.count = 4;
            m.accessors.push_back(a);
            prim.attributes[k == 0 ? "POSITION" : "NORMAL"] = int(m.accessors.size() - 1);
        }
    } else if (spec.sparse != 0) {
        int position = -1;
        if (spec.sparse == 1) {
            position = b.addFloats(positions, TINYGLTF_TYPE_VEC3);
        } else {
            tinygltf::Accessor a;
            a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
            a.type = TINYGLTF_TYPE_VEC3;
            a.count = 4;
            m.accessors.push_back(a);
            position = int(m.accessors.size() - 1);
        }
        // Vertices 1 and 2 replaced: (1,0,0) -> (3,0,0) and (1,1,0) -> (2,2,0).
        const std::uint16_t sparseIndices[2] = {1, 2};
        const float sparseValues[6] = {3, 0, 0, 2, 2, 0};
        tinygltf::Accessor& a = m.accessors[std::size_t(position)];
        a.sparse.isSparse = true;
        a.sparse.count = 2;
        a.sparse.indices.bufferView = b.addBufferView(sparseIndices, sizeof(sparseIndices));
        a.sparse.indices.byteOffset = 0;
        a.sparse.indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
        a.sparse.values.bufferView = b.addBufferView(sparseValues, sizeof(sparseValues));
        a.sparse.values.byteOffset = 0;
        prim.attributes["POSITION"] = position;
    } else {
        prim.attributes["POSITION"] = b.addFloats(positions, TINYGLTF_TYPE_VEC3);
        prim.attributes["NORMAL"] = b.addFloats(normals, TINYGLTF_TYPE_VEC3);
    }

    if (spec.eightInfluences) {
        prim.attributes["JOINTS_0"] =
            addJoints(b, {0, 1, 2, 3, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0}, spec.jointsComponent);
        prim.attributes["WEIGHTS_0"] = addWeights(
            b, {0.3f, 0.25f, 0.05f, 0.1f, 0.4f, 0.6f, 0, 0, 0.2f, 0.8f, 0, 0, 1, 0, 0, 0}, spec.weightsComponent);
        prim.attributes["JOINTS_1"] =
            addJoints(b, std::vector<int>{4, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, spec.jointsComponent);
        prim.attributes["WEIGHTS_1"] =
            addWeights(b, {0.3f, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, spec.weightsComponent);
    } else {
        prim.attributes["JOINTS_0"] =
            addJoints(b, {0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0}, spec.jointsComponent);
        prim.attributes["WEIGHTS_0"] =
            addWeights(b, {1, 0, 0, 0, 0.4f, 0.6f, 0, 0, 0.2f, 0.8f, 0, 0, 1, 0, 0, 0}, spec.weightsComponent);
    }
    if (spec.indexed)
        prim.indices = addIndices(b, {0, 1, 2, 0, 2, 3}, spec.indexComponent);
    if (spec.sparse == 0)
        setVec3Bounds(m, prim.attributes["POSITION"], positions);
    else
        setVec3Bounds(m, prim.attributes["POSITION"],
                      {0, 0, 0, 3, 0, 0, 2, 2, 0, 0, spec.sparse == 1 ? 1.0f : 0.0f, 0});

    if (spec.embeddedPng) {
        const QByteArray png = tinyPng();
        tinygltf::Image image;
        image.name = "swatch";
        image.mimeType = "image/png";
        image.bufferView = b.addBufferView(png.constData(), std::size_t(png.size()));
        m.images.push_back(image);
        tinygltf::Texture texture;
        texture.source = 0;
        m.textures.push_back(texture);
        tinygltf::Material material;
        material.name = "skin";
        material.pbrMetallicRoughness.baseColorTexture.index = 0;
        m.materials.push_back(material);
        prim.material = 0;
        prim.attributes["TEXCOORD_0"] = b.addFloats({0, 0, 1, 0, 1, 1, 0, 1}, TINYGLTF_TYPE_VEC2);
    }

    tinygltf::Mesh mesh;
    mesh.name = "body";
    mesh.primitives.push_back(prim);
    m.meshes.push_back(mesh);

    if (spec.secondMesh) {
        tinygltf::Mesh prop;
        prop.name = "prop";
        for (int p = 0; p < 2; ++p) {
            tinygltf::Primitive rigid;
            rigid.mode = TINYGLTF_MODE_TRIANGLES;
            const std::vector<float> corners = {0, 0, float(p), 1, 0, float(p), 0, 1, float(p)};
            rigid.attributes["POSITION"] = b.addFloats(corners, TINYGLTF_TYPE_VEC3);
            setVec3Bounds(m, rigid.attributes["POSITION"], corners);
            prop.primitives.push_back(rigid);
        }
        m.meshes.push_back(prop);
        const int propNode = b.addNode("prop", chest);
        m.nodes[std::size_t(propNode)].mesh = 1;
        tinygltf::Skin second;
        second.name = "upper";
        second.joints = {chest, neck};
        m.skins.push_back(second);
    }

    tinygltf::Animation anim;
    anim.name = "walk";
    tinygltf::AnimationSampler translation;
    translation.input = b.addFloats({0.0f, 0.5f, 1.0f}, TINYGLTF_TYPE_SCALAR);
    translation.output = b.addFloats({0, 1, 0, 0, 1.5f, 0, 0, 1, 0}, TINYGLTF_TYPE_VEC3);
    translation.interpolation = "LINEAR";
    anim.samplers.push_back(translation);
    tinygltf::AnimationSampler rotation;
    rotation.input = b.addFloats({0.0f, 1.0f}, TINYGLTF_TYPE_SCALAR);
    if (spec.cubic)
        rotation.output = b.addFloats(
            {0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.7071f, 0, 0.7071f, 0, 0, 0, 0}, TINYGLTF_TYPE_VEC4);
    else
        rotation.output = b.addFloats({0, 0, 0, 1, 0, 0.7071f, 0, 0.7071f}, TINYGLTF_TYPE_VEC4);
    rotation.interpolation = spec.cubic ? "CUBICSPLINE" : "STEP";
    anim.samplers.push_back(rotation);
    tinygltf::AnimationChannel c0;
    c0.sampler = 0;
    c0.target_node = hips;
    c0.target_path = "translation";
    tinygltf::AnimationChannel c1;
    c1.sampler = 1;
    c1.target_node = spine;
    c1.target_path = "rotation";
    anim.channels = {c0, c1};
    m.animations.push_back(anim);
}

QByteArray fixtureGlb(const FixtureSpec& spec)
{
    FixtureBuilder b;
    buildFixture(b, spec);
    return b.toGlb();
}

QByteArray fixtureGltf(const FixtureSpec& spec)
{
    FixtureBuilder b;
    buildFixture(b, spec);
    return b.toGltfJson();
}

QByteArray editJson(const QByteArray& json, const std::function<void(QJsonObject&)>& edit)
{
    QJsonObject root = QJsonDocument::fromJson(json).object();
    edit(root);
    return QJsonDocument(root).toJson(QJsonDocument::Compact);
}

static std::uint32_t u32At(const QByteArray& bytes, qsizetype offset)
{
    std::uint32_t v = 0;
    std::memcpy(&v, bytes.constData() + offset, 4);
    return v;
}

QByteArray glbJson(const QByteArray& glb)
{
    return glb.mid(20, qsizetype(u32At(glb, 12))).trimmed();
}

QByteArray glbBin(const QByteArray& glb)
{
    const qsizetype binHeader = 20 + qsizetype(u32At(glb, 12));
    if (glb.size() < binHeader + 8)
        return {};
    QByteArray bin = glb.mid(binHeader + 8, qsizetype(u32At(glb, binHeader)));
    // Without the chunk's padding: an external .bin must be exactly buffers[0].byteLength long.
    const QJsonObject root = QJsonDocument::fromJson(glbJson(glb)).object();
    const qint64 length =
        root[QStringLiteral("buffers")].toArray()[0].toObject()[QStringLiteral("byteLength")].toInteger();
    if (length > 0 && length <= bin.size())
        bin.truncate(qsizetype(length));
    return bin;
}

void setJsonPath(QJsonObject& root, const QString& path, const QJsonValue& value)
{
    root = editValue(root, path.split(QLatin1Char('/')), &value).toObject();
}

void removeJsonPath(QJsonObject& root, const QString& path)
{
    root = editValue(root, path.split(QLatin1Char('/')), nullptr).toObject();
}

} // namespace rigscope::test
