// Export of optimized clips: everything else kept, old animation data dropped, the Khronos validator
// reports no errors, and re-importing gives the reported key counts and the same (or within tolerance) curves.
#include "core/io/character_import.h"
#include "core/io/gltf_document.h"
#include "core/optimize/keyframe_optimizer.h"
#include "core/optimize/optimized_export.h"
#include "tests/core/optimize/optimize_fixtures.h"
#include "tests/support/test_support.h"

#include <QFile>
#include <QTemporaryDir>

#include <tiny_gltf.h>

#include <cmath>
#include <set>

using namespace rigscope;

namespace {

const unsigned char kPng[] = {0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
                              0x44, 0x52, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x02, 0x00, 0x00,
                              0x00, 0x90, 0x77, 0x53, 0xde, 0x00, 0x00, 0x00, 0x0c, 0x49, 0x44, 0x41, 0x54, 0x78,
                              0x9c, 0x63, 0xf8, 0xdf, 0xc0, 0x00, 0x00, 0x04, 0x01, 0x01, 0x80, 0xc5, 0x2a, 0x18,
                              0x5d, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};

// A skinned triangle with a textured material, extras everywhere, and two clips: one with float outputs
// sharing one input accessor (constant runs, a sine rotation, a STEP scale), one with normalized-short
// rotations.
bool writeFixture(const QString& path)
{
    test::FixtureBuilder b;
    tinygltf::Model& m = b.model();
    m.asset.extras = tinygltf::Value(tinygltf::Value::Object{{"author", tinygltf::Value(std::string("rigscope"))}});
    const int root = b.addNode("Armature");
    const int hips = b.addNode("hips", root, {0, 1, 0});
    const int meshNode = b.addNode("body", root);
    m.nodes[std::size_t(hips)].extras = tinygltf::Value(tinygltf::Value::Object{{"tag", tinygltf::Value(7)}});
    m.scenes.resize(1);
    m.scenes[0].nodes = {root};
    m.defaultScene = 0;

    const std::vector<float> positions{0, 0, 0, 1, 0, 0, 0, 1, 0};
    const std::vector<std::uint8_t> joints(12, 0);
    const std::vector<float> weights{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
    const std::vector<float> uvs{0, 0, 1, 0, 0, 1};
    const std::vector<std::uint16_t> indices{0, 1, 2};
    tinygltf::Primitive primitive;
    primitive.attributes["POSITION"] =
        b.addAccessor(positions.data(), 3, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, false);
    m.accessors[std::size_t(primitive.attributes["POSITION"])].minValues = {0, 0, 0};
    m.accessors[std::size_t(primitive.attributes["POSITION"])].maxValues = {1, 1, 0};
    primitive.attributes["JOINTS_0"] =
        b.addAccessor(joints.data(), 3, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_VEC4);
    primitive.attributes["WEIGHTS_0"] =
        b.addAccessor(weights.data(), 3, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4);
    primitive.attributes["TEXCOORD_0"] =
        b.addAccessor(uvs.data(), 3, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2);
    primitive.indices = b.addAccessor(indices.data(), 3, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR);
    primitive.material = 0;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Mesh mesh;
    mesh.name = "body";
    mesh.primitives.push_back(primitive);
    m.meshes.push_back(mesh);
    m.nodes[std::size_t(meshNode)].mesh = 0;
    m.nodes[std::size_t(meshNode)].skin = 0;

    const float identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    std::vector<float> ibms(identity, identity + 16);
    ibms[13] = -1.0f; // inverse of hips' translation (0, 1, 0)
    tinygltf::Skin skin;
    skin.joints = {hips};
    skin.inverseBindMatrices = b.addAccessor(ibms.data(), 1, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4);
    m.skins.push_back(skin);

    tinygltf::Image image;
    image.name = "albedo";
    image.mimeType = "image/png";
    image.bufferView = b.addBufferView(kPng, sizeof(kPng));
    m.images.push_back(image);
    tinygltf::Texture texture;
    texture.source = 0;
    m.textures.push_back(texture);
    tinygltf::Material material;
    material.name = "skin";
    material.pbrMetallicRoughness.baseColorTexture.index = 0;
    material.extras = tinygltf::Value(tinygltf::Value::Object{{"shader", tinygltf::Value(std::string("toon"))}});
    m.materials.push_back(material);

    // Clip "Wave": 61 keys at 30 fps; the translation holds still for the first half.
    std::vector<float> times;
    std::vector<float> translation;
    std::vector<float> rotation;
    std::vector<float> scale;
    for (int k = 0; k <= 60; ++k) {
        const float t = float(k) / 30.0f;
        times.push_back(t);
        const float y = k < 30 ? 1.0f : 1.0f + 0.01f * float(k - 30);
        translation.insert(translation.end(), {0.0f, y, 0.0f});
        const float a = 0.5f * std::sin(t * 3.0f);
        rotation.insert(rotation.end(), {std::sin(a / 2), 0.0f, 0.0f, std::cos(a / 2)});
        scale.insert(scale.end(), {1.0f, 1.0f, 1.0f});
    }
    const int input = b.addFloats(times, TINYGLTF_TYPE_SCALAR);
    tinygltf::Animation wave;
    wave.name = "Wave";
    wave.extras = tinygltf::Value(tinygltf::Value::Object{{"loop", tinygltf::Value(true)}});
    const struct {
        const char* path;
        const std::vector<float>* values;
        int type;
        const char* interpolation;
    } tracks[] = {{"translation", &translation, TINYGLTF_TYPE_VEC3, "LINEAR"},
                  {"rotation", &rotation, TINYGLTF_TYPE_VEC4, "LINEAR"},
                  {"scale", &scale, TINYGLTF_TYPE_VEC3, "STEP"}};
    for (const auto& track : tracks) {
        tinygltf::AnimationSampler sampler;
        sampler.input = input;
        sampler.output = b.addFloats(*track.values, track.type);
        sampler.interpolation = track.interpolation;
        wave.samplers.push_back(sampler);
        tinygltf::AnimationChannel channel;
        channel.sampler = int(wave.samplers.size()) - 1;
        channel.target_node = hips;
        channel.target_path = track.path;
        wave.channels.push_back(channel);
    }
    m.animations.push_back(wave);

    // Clip "Nod": rotation as normalized shorts, with repeated keys.
    std::vector<float> nodTimes;
    std::vector<std::int16_t> nod;
    for (int k = 0; k < 20; ++k) {
        nodTimes.push_back(float(k) * 0.1f);
        const float a = k < 10 ? 0.0f : 0.05f * float(k - 10);
        const float q[4] = {std::sin(a / 2), 0.0f, 0.0f, std::cos(a / 2)};
        for (float c : q)
            nod.push_back(std::int16_t(std::lround(c * 32767.0f)));
    }
    tinygltf::Animation nodClip;
    nodClip.name = "Nod";
    tinygltf::AnimationSampler nodSampler;
    nodSampler.input = b.addFloats(nodTimes, TINYGLTF_TYPE_SCALAR);
    nodSampler.output = b.addAccessor(nod.data(), 20, TINYGLTF_COMPONENT_TYPE_SHORT, TINYGLTF_TYPE_VEC4, true);
    nodClip.samplers.push_back(nodSampler);
    tinygltf::AnimationChannel nodChannel;
    nodChannel.sampler = 0;
    nodChannel.target_node = hips;
    nodChannel.target_path = "rotation";
    nodClip.channels.push_back(nodChannel);
    m.animations.push_back(nodClip);
    return b.writeGlb(path);
}

// See test_optimize_lossless.cpp for why slerp/Hermite segments may differ in the last bits.
constexpr std::uint64_t kLosslessUlps = 4;

using RoundTrip = test::OptimizedRoundTrip;

// Every accessor and bufferView of the written model is referenced by something.
void verifyNothingUnused(const tinygltf::Model& m)
{
    std::set<int> accessors;
    std::set<int> views;
    for (const auto& mesh : m.meshes)
        for (const auto& p : mesh.primitives) {
            for (const auto& [name, index] : p.attributes)
                accessors.insert(index);
            if (p.indices >= 0)
                accessors.insert(p.indices);
            for (const auto& target : p.targets)
                for (const auto& [name, index] : target)
                    accessors.insert(index);
        }
    for (const auto& skin : m.skins)
        if (skin.inverseBindMatrices >= 0)
            accessors.insert(skin.inverseBindMatrices);
    for (const auto& animation : m.animations)
        for (const auto& sampler : animation.samplers) {
            accessors.insert(sampler.input);
            accessors.insert(sampler.output);
        }
    for (const auto& accessor : m.accessors) {
        if (accessor.bufferView >= 0)
            views.insert(accessor.bufferView);
        if (accessor.sparse.isSparse) {
            views.insert(accessor.sparse.indices.bufferView);
            views.insert(accessor.sparse.values.bufferView);
        }
    }
    for (const auto& image : m.images)
        if (image.bufferView >= 0)
            views.insert(image.bufferView);
    QCOMPARE(accessors.size(), m.accessors.size());
    QCOMPARE(views.size(), m.bufferViews.size());
}

// Every reimported channel has the reported key count and the optimized channel's data; and its curve
// matches the original's within `tolerance` (0 for lossless: kLosslessUlps of rounding allowed, see the lossless
// test).
void verifyCurves(const RoundTrip& r, double tolerance)
{
    QCOMPARE(r.reimported.clips.size(), r.optimized.clips.size());
    for (std::size_t c = 0; c < r.optimized.clips.size(); ++c) {
        const Clip& opt = r.optimized.clips[c];
        const Clip& re = r.reimported.clips[c];
        const Clip& orig = r.original.clips[c];
        QCOMPARE(re.name, opt.name);
        QCOMPARE(re.channels.size(), opt.channels.size());
        for (std::size_t i = 0; i < opt.channels.size(); ++i) {
            const Channel& a = opt.channels[i];
            const Channel& b = re.channels[i];
            QCOMPARE(std::uint64_t(b.keyCount()), r.stats.clips[c].tracks[i].fileKeysAfter);
            QCOMPARE(b.targetNode, a.targetNode);
            QCOMPARE(b.path, a.path);
            QCOMPARE(b.interpolation, a.interpolation);
            QCOMPARE(b.times, a.times);
            QCOMPARE(b.values.size(), a.values.size());
            for (std::size_t k = 0; k < a.values.size(); ++k)
                QVERIFY2(std::abs(a.values[k] - b.values[k]) <= 1e-6f, "values change through the file");
            const double distance = 0.0;
            if (tolerance == 0.0) {
                std::mt19937 random(3);
                const std::uint64_t ulps =
                    test::maxUlpDifference(orig.channels[i], b, test::probeTimes(orig.channels[i], random, 16));
                QVERIFY2(ulps <= kLosslessUlps,
                         qPrintable(QStringLiteral("clip %1 channel %2: %3 ulps").arg(c).arg(i).arg(ulps)));
            } else {
                const double e = test::denseMaxError(orig.channels[i], b, 7, distance);
                // Re-quantized outputs add at most half a quantization step on top of the tolerance.
                QVERIFY2(e <= tolerance + 1e-4,
                         qPrintable(QStringLiteral("clip %1 channel %2: error %3").arg(c).arg(i).arg(e)));
            }
        }
    }
}

} // namespace

class TestOptimizeExport : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void fixtureRoundTrip_data();
    void fixtureRoundTrip();
    void keepsEverythingElse();
    void gltfOutput();
    void refusesToOverwriteInput();
    void refusesUnknownExtensions();
    void vrmLicenceDecidesTheWrite();
    void refusesForeignCharacter();
    void realFiles_data();
    void realFiles();
    void sampleShowsReductions();

private:
    QTemporaryDir m_dir;
    QString m_fixture;
};

void TestOptimizeExport::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_fixture = m_dir.filePath(QStringLiteral("fixture.glb"));
    QVERIFY(writeFixture(m_fixture));
}

void TestOptimizeExport::fixtureRoundTrip_data()
{
    QTest::addColumn<int>("mode");
    QTest::addColumn<double>("tolerance");
    QTest::newRow("meep") << int(OptimizeMode::Meep) << -1.0;
    QTest::newRow("lossless") << int(OptimizeMode::Lossless) << 0.0;
    QTest::newRow("lossy 1e-3") << int(OptimizeMode::Lossy) << 1e-3;
    QTest::newRow("lossy 1e-2") << int(OptimizeMode::Lossy) << 1e-2;
}

void TestOptimizeExport::fixtureRoundTrip()
{
    QFETCH(int, mode);
    QFETCH(double, tolerance);
    OptimizeOptions options{OptimizeMode(mode), OptimizeTolerances::fromLinear(std::max(tolerance, 0.0))};
    const QString out = m_dir.filePath(QStringLiteral("out_%1.glb").arg(QTest::currentDataTag()).replace(' ', '_'));
    const RoundTrip r = test::optimizeWriteAndReimport(m_fixture, options, out);
    QVERIFY(r.stats.totals.keysAfter < r.stats.totals.keysBefore);
    verifyCurves(r, tolerance < 0 ? 0.0 : tolerance); // meep equals lossless on this fixture (no jumps)
    verifyNothingUnused(*r.written.model);
    RIGSCOPE_VALIDATE_GLTF(out);
}

void TestOptimizeExport::keepsEverythingElse()
{
    const QString out = m_dir.filePath(QStringLiteral("kept.glb"));
    const RoundTrip r = test::optimizeWriteAndReimport(m_fixture, {OptimizeMode::Lossless, {}}, out);
    const tinygltf::Model& a = *r.source.model;
    const tinygltf::Model& b = *r.written.model;
    QCOMPARE(b.nodes.size(), a.nodes.size());
    QVERIFY(b.nodes == a.nodes);
    QVERIFY(b.materials == a.materials);
    QVERIFY(b.textures == a.textures);
    QVERIFY(b.scenes == a.scenes);
    QCOMPARE(b.asset.extras.Get("author").Get<std::string>(), std::string("rigscope"));
    QCOMPARE(b.animations.size(), a.animations.size());
    QCOMPARE(b.animations[0].name, std::string("Wave"));
    QVERIFY(b.animations[0].extras.Get("loop").Get<bool>());
    for (std::size_t i = 0; i < a.animations.size(); ++i) {
        QCOMPARE(b.animations[i].channels.size(), a.animations[i].channels.size());
        for (std::size_t j = 0; j < a.animations[i].channels.size(); ++j) {
            QCOMPARE(b.animations[i].channels[j].target_node, a.animations[i].channels[j].target_node);
            QCOMPARE(b.animations[i].channels[j].target_path, a.animations[i].channels[j].target_path);
        }
    }
    // Mesh, skin and image data byte for byte.
    QCOMPARE(r.reimported.meshes.size(), r.original.meshes.size());
    QVERIFY(r.reimported.meshes[0].primitives[0].positions == r.original.meshes[0].primitives[0].positions);
    QVERIFY(r.reimported.meshes[0].primitives[0].weights == r.original.meshes[0].primitives[0].weights);
    QVERIFY(r.reimported.meshes[0].primitives[0].indices == r.original.meshes[0].primitives[0].indices);
    QVERIFY(r.reimported.skins[0].inverseBindMatrices == r.original.skins[0].inverseBindMatrices);
    const tinygltf::BufferView& view = b.bufferViews[std::size_t(b.images[0].bufferView)];
    const std::vector<unsigned char>& data = b.buffers[std::size_t(view.buffer)].data;
    QCOMPARE(view.byteLength, sizeof(kPng));
    QVERIFY(std::equal(kPng, kPng + sizeof(kPng), data.begin() + std::ptrdiff_t(view.byteOffset)));
    // The normalized-short clip stays normalized shorts, and the input accessors have min/max.
    const tinygltf::Accessor& nodOutput = b.accessors[std::size_t(b.animations[1].samplers[0].output)];
    QCOMPARE(nodOutput.componentType, TINYGLTF_COMPONENT_TYPE_SHORT);
    QVERIFY(nodOutput.normalized);
    for (const auto& animation : b.animations)
        for (const auto& sampler : animation.samplers) {
            const tinygltf::Accessor& in = b.accessors[std::size_t(sampler.input)];
            QCOMPARE(in.minValues.size(), std::size_t(1));
            QCOMPARE(in.maxValues.size(), std::size_t(1));
        }
    // The old animation data is gone: the buffer shrank.
    QVERIFY(b.buffers[0].data.size() < a.buffers[0].data.size());
    QCOMPARE(r.stats.clips[1].tracks[0].bytesBefore, std::uint64_t(20 * 4 + 80 * 2));
}

void TestOptimizeExport::gltfOutput()
{
    const QString out = m_dir.filePath(QStringLiteral("out.gltf"));
    const RoundTrip r =
        test::optimizeWriteAndReimport(m_fixture, {OptimizeMode::Lossy, OptimizeTolerances::fromLinear(1e-3)}, out);
    verifyCurves(r, 1e-3);
    RIGSCOPE_VALIDATE_GLTF(out);
}

void TestOptimizeExport::refusesToOverwriteInput()
{
    const QString copy = m_dir.filePath(QStringLiteral("copy.glb"));
    QVERIFY(QFile::copy(m_fixture, copy));
    Result<GltfDocument> doc = readGltfDocument(copy.toStdString());
    QVERIFY(doc.ok());
    Result<Character> character = importCharacter(*doc);
    QVERIFY(character.ok());
    const Result<void> refused = exportOptimizedDocument(*doc, *character, copy.toStdString());
    QVERIFY(!refused.ok());
    QCOMPARE(refused.error().message, "refusing to write: it is the input '" + copy.toStdString() + "'");
    ExportOptions force;
    force.allowOverwritingSource = true;
    QVERIFY(exportOptimizedDocument(*doc, *character, copy.toStdString(), force).ok());
}

void TestOptimizeExport::refusesUnknownExtensions()
{
    Result<GltfDocument> doc = readGltfDocument(m_fixture.toStdString());
    QVERIFY(doc.ok());
    Result<Character> character = importCharacter(*doc);
    QVERIFY(character.ok());
    doc->model->extensionsUsed.push_back("EXT_meshopt_compression");
    const Result<GltfDocument> built = buildOptimizedDocument(*doc, *character);
    QVERIFY(!built.ok());
    QCOMPARE(built.error().place, std::string("extensionsUsed"));
    QVERIFY(built.error().message.find("EXT_meshopt_compression") != std::string::npos);
    // Extensions whose indices are known are fine.
    doc->model->extensionsUsed = {"KHR_materials_unlit", "KHR_texture_transform"};
    QVERIFY(buildOptimizedDocument(*doc, *character).ok());
}

void TestOptimizeExport::vrmLicenceDecidesTheWrite()
{
    // The GUI's optimized copy goes through here without an override: a licence that forbids modification refuses.
    Result<GltfDocument> doc = readGltfDocument(m_fixture.toStdString());
    QVERIFY(doc.ok());
    Result<Character> character = importCharacter(*doc);
    QVERIFY(character.ok());
    using Value = tinygltf::Value;
    const auto withModification = [&](const char* modification) {
        doc->model->extensions["VRMC_vrm"] =
            Value(Value::Object{{"specVersion", Value(std::string("1.0"))},
                                {"meta", Value(Value::Object{{"name", Value(std::string("fixture"))},
                                                             {"modification", Value(std::string(modification))}})}});
        doc->model->extensionsUsed = {"VRMC_vrm"};
    };
    const std::string out = m_dir.filePath(QStringLiteral("licensed.glb")).toStdString();
    withModification("prohibited");
    const Result<void> refused = exportOptimizedDocument(*doc, *character, out);
    QVERIFY(!refused.ok());
    QCOMPARE(refused.error().place, std::string("extensions.VRMC_vrm.meta.modification"));
    QVERIFY(!QFile::exists(QString::fromStdString(out)));
    ExportOptions anyway;
    anyway.writeDespiteLicence = true;
    QVERIFY(exportOptimizedDocument(*doc, *character, out, anyway).ok());
    withModification("allowModification");
    QVERIFY(exportOptimizedDocument(*doc, *character, out).ok());
    const Result<GltfDocument> written = readGltfDocument(out);
    QVERIFY(written.ok());
    QVERIFY(written->model->extensions.count("VRMC_vrm")); // the block is kept
}

void TestOptimizeExport::refusesForeignCharacter()
{
    Result<GltfDocument> doc = readGltfDocument(m_fixture.toStdString());
    QVERIFY(doc.ok());
    Result<Character> character = importCharacter(*doc);
    QVERIFY(character.ok());
    Character fewerClips = *character;
    fewerClips.clips.pop_back();
    const Result<GltfDocument> a = buildOptimizedDocument(*doc, fewerClips);
    QVERIFY(!a.ok());
    QCOMPARE(a.error().place, std::string("animations"));
    Character otherChannels = *character;
    otherChannels.clips[0].channels[0].targetNode = 2;
    const Result<GltfDocument> b = buildOptimizedDocument(*doc, otherChannels);
    QVERIFY(!b.ok());
    QCOMPARE(b.error().place, std::string("animations[0]"));
    Character noKeys = *character;
    noKeys.clips[1].channels[0].times.clear();
    noKeys.clips[1].channels[0].values.clear();
    QVERIFY(!buildOptimizedDocument(*doc, noKeys).ok());
}

void TestOptimizeExport::realFiles_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("mode");
    QTest::addColumn<double>("tolerance");
    for (const char* file : {"sample", "Soldier.glb", "Xbot.glb", "RobotExpressive.glb", "Fox.glb"}) {
        QTest::newRow(qPrintable(QStringLiteral("%1 lossless").arg(QLatin1String(file))))
            << QString::fromLatin1(file) << int(OptimizeMode::Lossless) << 0.0;
        QTest::newRow(qPrintable(QStringLiteral("%1 lossy").arg(QLatin1String(file))))
            << QString::fromLatin1(file) << int(OptimizeMode::Lossy) << 1e-3;
    }
}

void TestOptimizeExport::realFiles()
{
    QFETCH(QString, file);
    QFETCH(int, mode);
    QFETCH(double, tolerance);
    QString path;
    if (file == QLatin1String("sample")) {
        path = test::samplePath();
        if (!QFileInfo::exists(path))
            QSKIP("the bundled sample is not generated yet");
    } else {
        path = test::assetPath(file);
        if (path.isEmpty())
            QSKIP(qPrintable(QStringLiteral("real character %1 not available (../shared/assets absent)").arg(file)));
    }
    const QString out = m_dir.filePath(
        QStringLiteral("real_%1.glb").arg(QString::fromLatin1(QTest::currentDataTag())).replace(' ', '_'));
    const RoundTrip r =
        test::optimizeWriteAndReimport(path, {OptimizeMode(mode), OptimizeTolerances::fromLinear(tolerance)}, out);
    verifyCurves(r, tolerance);
    verifyNothingUnused(*r.written.model);
    qInfo("%s: keys %llu -> %llu (%.1f%%), bytes %.1f%% saved, max error %.3g", qPrintable(file),
          static_cast<unsigned long long>(r.stats.totals.keysBefore),
          static_cast<unsigned long long>(r.stats.totals.keysAfter), r.stats.totals.percentKeysSaved(),
          r.stats.totals.percentBytesSaved(), r.stats.totals.maxError);
    RIGSCOPE_VALIDATE_NO_NEW_ERRORS(path, out);
}

void TestOptimizeExport::sampleShowsReductions()
{
    const QString path = test::samplePath();
    if (!QFileInfo::exists(path))
        QSKIP("the bundled sample is not generated yet");
    Result<Character> character = loadCharacter(path.toStdString());
    QVERIFY2(character.ok(), character.ok() ? "" : character.error().toString().c_str());
    QVERIFY(!character->clips.empty());
    for (OptimizeMode mode : {OptimizeMode::Lossless, OptimizeMode::Lossy}) {
        Character copy = *character;
        KeyframeOptimizer optimizer({mode, OptimizeTolerances::fromLinear(1e-3)});
        const FileStats stats = optimizer.optimizeCharacter(copy);
        for (const ClipStats& clip : stats.clips) {
            // Non-trivial: every clip loses keys, and lossy clearly more than a few.
            QVERIFY2(clip.totals.keysAfter < clip.totals.keysBefore, clip.name.c_str());
            if (mode == OptimizeMode::Lossy)
                QVERIFY2(clip.totals.percentKeysSaved() >= 10.0, clip.name.c_str());
        }
    }
}

QTEST_GUILESS_MAIN(TestOptimizeExport)
#include "test_optimize_export.moc"
