// Every validation error, one row each: a valid fixture with one thing broken, and the error must name
// the file, the place and the problem.
#include "tests/core/io/io_fixtures.h"

#include "core/io/character_import.h"

#include <QJsonArray>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <tiny_gltf.h>

using namespace rigscope;
using namespace rigscope::test;

using JsonEdit = std::function<void(QJsonObject&)>;
using ModelEdit = std::function<void(tinygltf::Model&)>;
Q_DECLARE_METATYPE(JsonEdit)
Q_DECLARE_METATYPE(ModelEdit)

namespace {

// Accessors of the default fixture: 0 IBM, 1 POSITION, 2 NORMAL, 3 JOINTS_0, 4 WEIGHTS_0, 5 indices,
// 6/7 translation input/output, 8/9 rotation input/output; accessor i uses bufferViews[i].
template <typename T> void poke(tinygltf::Model& m, int accessor, std::size_t element, T value)
{
    const tinygltf::BufferView& view = m.bufferViews[std::size_t(m.accessors[std::size_t(accessor)].bufferView)];
    std::memcpy(m.buffers[0].data.data() + view.byteOffset + element * sizeof(T), &value, sizeof(T));
}

JsonEdit set(const char* path, const QJsonValue& value)
{
    return [path = QString::fromLatin1(path), value](QJsonObject& root) { setJsonPath(root, path, value); };
}

JsonEdit removeAt(const char* path)
{
    return [path = QString::fromLatin1(path)](QJsonObject& root) { removeJsonPath(root, path); };
}

} // namespace

class TestIoValidation : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void refused_data()
    {
        QTest::addColumn<ModelEdit>("modelEdit");
        QTest::addColumn<JsonEdit>("jsonEdit");
        QTest::addColumn<QString>("place");
        QTest::addColumn<QString>("message");
        const ModelEdit none;
        const auto row = [](const char* name, ModelEdit me, JsonEdit je, const char* place, const char* message) {
            QTest::newRow(name) << me << je << QString::fromLatin1(place) << QString::fromLatin1(message);
        };

        // ranges
        row("accessor past its bufferView", none, set("accessors/1/byteOffset", 8), "accessors[1]",
            "range ends past bufferViews[1]");
        row("accessor count far too large", none, set("accessors/1/count", qint64(4000000000)), "accessors[1]",
            "range ends past bufferViews[1]");
        row("accessor count above 2^53", none, set("accessors/1/count", qint64(1) << 60), "accessors[1].count",
            "exceeds 2^53");
        row("accessor count 0", none, set("accessors/2/count", 0), "accessors[2]", "count is 0");
        row("byteStride below element size", none, set("bufferViews/1/byteStride", 8), "accessors[1]",
            "smaller than the element size");
        row("byteStride not a multiple of 4", none, set("bufferViews/1/byteStride", 13), "bufferViews[1]",
            "byteStride 13 is not a multiple of 4");
        row("bufferView past its buffer", none, set("bufferViews/1/byteLength", 100000), "bufferViews[1]",
            "ends past buffers[0]");
        row("bufferView offset past its buffer", none, set("bufferViews/9/byteOffset", 1 << 20), "bufferViews[9]",
            "ends past buffers[0]");
        row("buffer longer than the BIN chunk", none, set("buffers/0/byteLength", 10000000), "buffers[0]",
            "larger than the GLB BIN chunk");
        row(
            "sparse count above accessor count", none,
            [](QJsonObject& root) {
                setJsonPath(
                    root, QStringLiteral("accessors/1/sparse"),
                    QJsonObject{{QStringLiteral("count"), 9},
                                {QStringLiteral("indices"), QJsonObject{{QStringLiteral("bufferView"), 5},
                                                                        {QStringLiteral("componentType"), 5123}}},
                                {QStringLiteral("values"), QJsonObject{{QStringLiteral("bufferView"), 1}}}});
            },
            "accessors[1].sparse", "count 9 is not in 1..4");
        row(
            "sparse indices not increasing", none,
            [](QJsonObject& root) {
                // indices accessor data is 0,1,2,0,2,3: the 4th index goes back
                setJsonPath(
                    root, QStringLiteral("accessors/1/sparse"),
                    QJsonObject{{QStringLiteral("count"), 4},
                                {QStringLiteral("indices"), QJsonObject{{QStringLiteral("bufferView"), 5},
                                                                        {QStringLiteral("componentType"), 5123}}},
                                {QStringLiteral("values"), QJsonObject{{QStringLiteral("bufferView"), 1}}}});
            },
            "accessors[1].sparse.indices", "not strictly increasing");

        // enums
        row("componentType DOUBLE", none, set("accessors/1/componentType", 5130), "accessors[1]",
            "invalid componentType 5130");
        row("type VEC5", none, set("accessors/1/type", QStringLiteral("VEC5")), "accessors[1]", "type 'VEC5'");
        row("primitive mode 9", none, set("meshes/0/primitives/0/mode", 9), "meshes[0].primitives[0]", "mode 9");
        row("interpolation SMOOTH", none, set("animations/0/samplers/0/interpolation", QStringLiteral("SMOOTH")),
            "animations[0].samplers[0]", "interpolation 'SMOOTH'");
        row("channel path position", none, set("animations/0/channels/0/target/path", QStringLiteral("position")),
            "animations[0].channels[0].target", "path 'position'");
        row("normalized float", none, set("accessors/1/normalized", true), "accessors[1]", "normalized");

        // references
        row("node mesh out of range", none, set("nodes/6/mesh", 4), "nodes[6]", "mesh 4 is not a valid meshes index");
        row("node skin out of range", none, set("nodes/6/skin", 3), "nodes[6]", "skin 3 is not a valid skins index");
        row("node child out of range", none, set("nodes/0/children/0", 99), "nodes[0].children[0]", "node 99");
        row("skin on a node without mesh", none, set("nodes/1/skin", 0), "nodes[1]", "has a skin but no mesh");
        row("indices accessor out of range", none, set("meshes/0/primitives/0/indices", 50), "meshes[0].primitives[0]",
            "indices 50 is not a valid accessors index");
        row("attribute accessor out of range", none, set("meshes/0/primitives/0/attributes/POSITION", 50),
            "meshes[0].primitives[0].attributes.POSITION", "accessor 50");
        row("skin joint out of range", none, set("skins/0/joints/0", 70), "skins[0].joints[0]", "node 70");
        row("skin joint listed twice", none, set("skins/0/joints/1", 1), "skins[0].joints[1]", "listed twice");
        row("skeleton out of range", none, set("skins/0/skeleton", 70), "skins[0]", "skeleton 70");
        row("channel target out of range", none, set("animations/0/channels/0/target/node", 70),
            "animations[0].channels[0].target", "node 70");
        row("channel sampler out of range", none, set("animations/0/channels/0/sampler", 5),
            "animations[0].channels[0]", "sampler 5");
        row("sampler input out of range", none, set("animations/0/samplers/0/input", 60), "animations[0].samplers[0]",
            "input 60");
        row("scene node out of range", none, set("scenes/0/nodes/0", 40), "scenes[0].nodes[0]", "node 40");
        row("index above INT_MAX", none, set("meshes/0/primitives/0/indices", qint64(3000000000)),
            "meshes[0].primitives[0].indices", "exceeds INT_MAX");
        row("negative index", none, set("nodes/6/mesh", -2), "nodes[6].mesh", "negative");
        row("fractional index", none, set("nodes/6/mesh", 0.5), "nodes[6].mesh", "not an integer");

        // node graph
        row("node is its own child", none, set("nodes/2/children", QJsonArray{2}), "nodes[2]", "own child");
        row("node with two parents", none, set("nodes/6/children", QJsonArray{2}), "nodes[2]", "two parents");
        row("node cycle", none, set("nodes/5/children", QJsonArray{0}), "nodes[", "node cycle");

        // skins and vertex data
        row("inverse bind matrix count != joint count", none, removeAt("skins/0/joints/4"), "skins[0]",
            "has 5 matrices for 4 joints");
        row("inverse bind matrices not MAT4", none, set("accessors/0/type", QStringLiteral("VEC4")), "skins[0]",
            "not a float MAT4");
        row(
            "joint index >= joint count", [](tinygltf::Model& m) { poke<std::uint8_t>(m, 3, 5, 9); }, {},
            "meshes[0].primitives[0].attributes.JOINTS_0", "joint index 9 at vertex 1");
        row(
            "negative weight", [](tinygltf::Model& m) { poke<float>(m, 4, 0, -1.0f); }, {},
            "meshes[0].primitives[0].attributes.WEIGHTS_0", "negative");
        row("JOINTS_0 without WEIGHTS_0", none, removeAt("meshes/0/primitives/0/attributes/WEIGHTS_0"),
            "meshes[0].primitives[0]", "only one of JOINTS_0 and WEIGHTS_0");
        row("NORMAL count != POSITION count", none, set("accessors/2/count", 3),
            "meshes[0].primitives[0].attributes.NORMAL", "3 elements for 4 vertices");
        row(
            "triangle index >= vertex count", [](tinygltf::Model& m) { poke<std::uint16_t>(m, 5, 4, 7); }, {},
            "meshes[0].primitives[0].indices", "index 7 at position 4");
        row(
            "triangle index 65535", [](tinygltf::Model& m) { poke<std::uint16_t>(m, 5, 0, 0xFFFF); }, {},
            "meshes[0].primitives[0].indices", "index 65535");
        row(
            "non-finite position",
            [](tinygltf::Model& m) { poke<float>(m, 1, 3, std::numeric_limits<float>::infinity()); }, {},
            "meshes[0].primitives[0].attributes.POSITION", "not finite");

        // animation data
        row(
            "key times not increasing", [](tinygltf::Model& m) { poke<float>(m, 6, 2, 0.5f); }, {},
            "animations[0].samplers[0].input", "not strictly increasing at key 2");
        row(
            "key time NaN", [](tinygltf::Model& m) { poke<float>(m, 6, 1, std::nanf("")); }, {},
            "animations[0].samplers[0].input", "not finite");
        row(
            "output value infinite",
            [](tinygltf::Model& m) { poke<float>(m, 7, 1, std::numeric_limits<float>::infinity()); }, {},
            "animations[0].samplers[0].output", "not finite");
        row("output count mismatch", none, set("accessors/7/count", 2), "animations[0].samplers[0]",
            "has 2 elements, expected 3");
        row("CUBICSPLINE output not 3x", none,
            set("animations/0/samplers/1/interpolation", QStringLiteral("CUBICSPLINE")), "animations[0].samplers[1]",
            "expected 6");
        row("weights without morph targets", none,
            set("animations/0/channels/0/target/path", QStringLiteral("weights")), "animations[0].channels[0]",
            "no morph targets");
        row("sampler input not float", none, set("accessors/6/componentType", 5125), "animations[0].samplers[0]",
            "not a float SCALAR");
        row("required Draco extension", none,
            set("extensionsRequired", QJsonArray{QStringLiteral("KHR_draco_mesh_compression")}), "extensionsRequired",
            "KHR_draco_mesh_compression");
    }

    void refused()
    {
        QFETCH(ModelEdit, modelEdit);
        QFETCH(JsonEdit, jsonEdit);
        QFETCH(QString, place);
        QFETCH(QString, message);

        FixtureBuilder builder;
        buildFixture(builder);
        if (modelEdit)
            modelEdit(builder.model());
        QByteArray glb = builder.toGlb();
        if (jsonEdit)
            glb = makeGlb(editJson(glbJson(glb), jsonEdit), glbBin(glb));

        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("broken.glb"));
        QVERIFY(writeFile(path, glb));
        Result<Character> loaded = loadCharacter(path.toStdString());
        QVERIFY2(!loaded.ok(), "the broken file was accepted");
        const Error& error = loaded.error();
        const QString text = QString::fromStdString(error.toString());
        QCOMPARE(QString::fromStdString(error.file), path);
        QVERIFY2(QString::fromStdString(error.place).startsWith(place), qPrintable(text));
        QVERIFY2(text.contains(message), qPrintable(text));
        QVERIFY2(!text.contains(QLatin1Char('\n')), qPrintable(text));
        qInfo("%s", qPrintable(text.mid(path.size() + 2)));
    }

    void unmodifiedFixtureIsAccepted()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("ok.glb"));
        QVERIFY(writeFile(path, fixtureGlb()));
        Result<Character> loaded = loadCharacter(path.toStdString());
        QVERIFY2(loaded.ok(), loaded.ok() ? "" : loaded.error().toString().c_str());
    }
};

QTEST_GUILESS_MAIN(TestIoValidation)
#include "test_io_validation.moc"
