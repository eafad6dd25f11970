// The one glTF writer (core/io/gltf_writer.h): compaction (garbage collection, renumbering, repacking),
// in-memory serialisation, atomic writes; and GltfDocument as a value type.
#include "tests/core/io/io_fixtures.h"

#include "core/io/gltf_document.h"
#include "core/io/gltf_writer.h"
#include "core/io/serialized_json.h"

#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include <tiny_gltf.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>

using namespace rigscope;
using namespace rigscope::test;

namespace {

// Accessors 0 (POSITION), 1 (unused), 2 (indices); bufferViews 0, 1, 2 under them and 3 for an image.
tinygltf::Model modelWithGarbage()
{
    FixtureBuilder b;
    tinygltf::Model& m = b.model();
    const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const float unused[6] = {7, 7, 7, 7, 7, 7};
    const std::uint16_t indices[3] = {0, 1, 2};
    tinygltf::Primitive primitive;
    primitive.attributes["POSITION"] = b.addAccessor(positions, 3, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3);
    b.addAccessor(unused, 2, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3);
    primitive.indices = b.addAccessor(indices, 3, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR);
    tinygltf::Mesh mesh;
    mesh.primitives.push_back(primitive);
    m.meshes.push_back(mesh);
    const QByteArray png = tinyPng();
    tinygltf::Image image;
    image.mimeType = "image/png";
    image.bufferView = b.addBufferView(png.constData(), std::size_t(png.size()));
    m.images.push_back(image);
    return m;
}

QByteArray viewBytes(const tinygltf::Model& m, int view)
{
    const tinygltf::BufferView& v = m.bufferViews.at(std::size_t(view));
    const auto& data = m.buffers.at(std::size_t(v.buffer)).data;
    return QByteArray(reinterpret_cast<const char*>(data.data() + v.byteOffset), qsizetype(v.byteLength));
}

} // namespace

class TestIoWriter : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void documentCopiesAreIndependent();
    void compactDropsUnusedAndRenumbers();
    void compactRefusesUnknownExtensions();
    void compactRejectsViewPastItsBuffer();
    void serialisedSizeIsTheWrittenSize();
    void numbersAreWrittenShort_data();
    void numbersAreWrittenShort();
    void shortNumbersParseToTheSameDoubles();
    void serialisedNumbersAreShort();
};

void TestIoWriter::documentCopiesAreIndependent()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("a.glb"));
    QVERIFY(writeFile(path, fixtureGlb()));
    Result<GltfDocument> read = readGltfDocument(path.toStdString());
    QVERIFY(read.ok());
    const std::string name = read->model->nodes[0].name;
    GltfDocument copy = *read;
    copy.model->nodes[0].name = "edited";
    copy.model->buffers[0].data[0] ^= 0xFF;
    QCOMPARE(read->model->nodes[0].name, name);
    QVERIFY(read->model->buffers[0].data[0] != copy.model->buffers[0].data[0]);
    GltfDocument assigned;
    assigned = copy;
    assigned.model->nodes[0].name = "again";
    QCOMPARE(copy.model->nodes[0].name, std::string("edited"));
    const tinygltf::Model* storage = copy.model.get();
    GltfDocument moved = std::move(copy);
    QCOMPARE(moved.model.get(), storage); // a move takes the model, it does not copy it
}

void TestIoWriter::compactDropsUnusedAndRenumbers()
{
    tinygltf::Model m = modelWithGarbage();
    const QByteArray png = viewBytes(m, m.images[0].bufferView);
    const QByteArray indices = viewBytes(m, m.accessors[2].bufferView);
    const std::size_t before = m.buffers[0].data.size();
    QVERIFY(io::compactGltfModel(m, "model.glb").ok());
    QCOMPARE(m.accessors.size(), std::size_t(2));
    QCOMPARE(m.bufferViews.size(), std::size_t(3));
    QCOMPARE(m.meshes[0].primitives[0].attributes.at("POSITION"), 0);
    QCOMPARE(m.meshes[0].primitives[0].indices, 1);
    QCOMPARE(m.accessors[1].bufferView, 1);
    QCOMPARE(m.images[0].bufferView, 2);
    QCOMPARE(viewBytes(m, m.accessors[1].bufferView), indices);
    QCOMPARE(viewBytes(m, m.images[0].bufferView), png);
    // Positions (36 bytes), indices (6, padded to 8), the image (padded to 4): the unused view is gone.
    QCOMPARE(m.buffers[0].data.size(), std::size_t(36 + 8 + ((png.size() + 3) & ~3)));
    QVERIFY(m.buffers[0].data.size() < before);
    for (const tinygltf::BufferView& view : m.bufferViews)
        QCOMPARE(view.byteOffset % 4, std::size_t(0));
}

void TestIoWriter::compactRefusesUnknownExtensions()
{
    tinygltf::Model m = modelWithGarbage();
    m.extensionsUsed = {"KHR_materials_unlit", "EXT_meshopt_compression"};
    const tinygltf::Model before = m;
    const Result<void> r = io::compactGltfModel(m, "model.glb");
    QVERIFY(!r.ok());
    QCOMPARE(r.error().file, std::string("model.glb"));
    QCOMPARE(r.error().place, std::string("extensionsUsed"));
    QVERIFY(r.error().message.find("EXT_meshopt_compression") != std::string::npos);
    QVERIFY(m == before);
}

void TestIoWriter::compactRejectsViewPastItsBuffer()
{
    tinygltf::Model m = modelWithGarbage();
    m.bufferViews[2].byteLength = m.buffers[0].data.size() + 1;
    const Result<void> r = io::compactGltfModel(m, "model.glb");
    QVERIFY(!r.ok());
    QCOMPARE(r.error().place, std::string("bufferViews[2]"));
    tinygltf::Model missing = modelWithGarbage();
    missing.bufferViews[0].buffer = 5;
    const Result<void> m2 = io::compactGltfModel(missing, "model.glb");
    QVERIFY(!m2.ok());
    QCOMPARE(m2.error().place, std::string("bufferViews[0]"));
}

void TestIoWriter::serialisedSizeIsTheWrittenSize()
{
    QTemporaryDir dir;
    const QString in = dir.filePath(QStringLiteral("in.glb"));
    QVERIFY(writeFile(in, fixtureGlb({.embeddedPng = true})));
    Result<GltfDocument> doc = readGltfDocument(in.toStdString());
    QVERIFY(doc.ok());
    for (const char* name : {"out.glb", "out.gltf"}) {
        const QString out = dir.filePath(QLatin1String(name));
        const Result<std::string> bytes =
            io::serializeGltfModel(*doc->model, io::isBinaryGltfPath(out.toStdString()), out.toStdString());
        QVERIFY(bytes.ok());
        QVERIFY(writeGltfDocument(*doc, out.toStdString()).ok());
        QFile file(out);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QCOMPARE(file.readAll(), QByteArray(bytes->data(), qsizetype(bytes->size())));
    }
    QCOMPARE(io::gltfFileBytesOnDisk(*doc->model, in.toStdString()), std::uint64_t(QFileInfo(in).size()));
    QCOMPARE(io::gltfFileBytesOnDisk(*doc->model, dir.filePath(QStringLiteral("absent.glb")).toStdString()),
             std::uint64_t(0));
}

void TestIoWriter::numbersAreWrittenShort_data()
{
    QTest::addColumn<QString>("json");
    QTest::addColumn<QString>("expected");
    QTest::newRow("whole double") << "[2.0,-1.0,0.0,-0.0]"
                                  << "[2,-1,0,-0]";
    QTest::newRow("trailing zeros") << "[2.50,0.1000]"
                                    << "[2.5,0.1]";
    QTest::newRow("negative exponent") << "[6.891789183782748e-08]"
                                       << "[6.891789183782748e-8]";
    QTest::newRow("plus exponent") << "[1e+05,1.5E+20]"
                                   << "[1e5,1.5e20]";
    QTest::newRow("zero exponent") << "[1.5e-00,3e+0,7E0]"
                                   << "[1.5,3,7]";
    QTest::newRow("whole double with exponent") << "[1.0e-05]"
                                                << "[1e-5]";
    QTest::newRow("integers kept") << "[0,10,100,-20,1e10]"
                                   << "[0,10,100,-20,1e10]";
    QTest::newRow("strings kept") << R"({"name":"v1.0e+05","uri":"a\"2.0\"b","x":1.0})"
                                  << R"({"name":"v1.0e+05","uri":"a\"2.0\"b","x":1})";
    QTest::newRow("unterminated string") << R"(["2.0)"
                                         << R"(["2.0)";
    QTest::newRow("dangling exponent") << "[1e,2.0e+]"
                                       << "[1e,2e+]";
}

void TestIoWriter::numbersAreWrittenShort()
{
    QFETCH(QString, json);
    QFETCH(QString, expected);
    QCOMPARE(QString::fromStdString(io::compactJsonNumbers(json.toStdString())), expected);
}

void TestIoWriter::shortNumbersParseToTheSameDoubles()
{
    // Doubles as nlohmann::json (tinygltf) spells them, across magnitudes: parsing the short spelling must
    // give the same bits.
    std::uint64_t seed = 88172645463325252ull;
    for (int i = 0; i < 20000; ++i) {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        double value = 0;
        const std::uint64_t bits = (seed & 0x800FFFFFFFFFFFFFull) | (std::uint64_t(0x300 + (seed >> 40) % 0x200) << 52);
        std::memcpy(&value, &bits, sizeof value);
        if (i % 3 == 0)
            value = std::round(value);
        const std::string written = nlohmann::json(value).dump();
        const std::string shortened = io::compactJsonNumbers(written);
        QVERIFY2(shortened.size() <= written.size(), written.c_str());
        QCOMPARE(std::strtod(shortened.c_str(), nullptr), value);
    }
}

void TestIoWriter::serialisedNumbersAreShort()
{
    tinygltf::Model m = modelWithGarbage();
    tinygltf::Node node;
    node.translation = {2.0, 0.5, 1e-8};
    node.scale = {1.0, 1.0, 2.0};
    m.nodes.push_back(node);
    for (const bool binary : {true, false}) {
        const Result<std::string> bytes = io::serializeGltfModel(m, binary, "out.glb");
        QVERIFY(bytes.ok());
        QVERIFY2(bytes->find(R"("translation":[2,0.5,1e-8])") != std::string::npos, bytes->c_str());
        QVERIFY(bytes->find(R"("scale":[1,1,2])") != std::string::npos);
        if (binary) {
            std::uint32_t total = 0, json = 0;
            std::memcpy(&total, bytes->data() + 8, 4);
            std::memcpy(&json, bytes->data() + 12, 4);
            QCOMPARE(std::size_t(total), bytes->size());
            QCOMPARE(json % 4, std::uint32_t(0));
        }
    }
}

QTEST_GUILESS_MAIN(TestIoWriter)
#include "test_io_writer.moc"
