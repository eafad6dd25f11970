// writeGltfDocument: atomic .glb / .gltf output that keeps everything, images byte for byte.
#include "tests/core/io/io_fixtures.h"

#include "core/io/character_import.h"

#include <QFile>
#include <QProcess>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QtTest>

#include <tiny_gltf.h>

using namespace rigscope;
using namespace rigscope::test;

namespace {

QByteArray imageBytes(const tinygltf::Model& m, std::size_t image)
{
    const tinygltf::Image& img = m.images.at(image);
    if (img.bufferView < 0)
        return QByteArray(reinterpret_cast<const char*>(img.image.data()), qsizetype(img.image.size()));
    const tinygltf::BufferView& view = m.bufferViews[std::size_t(img.bufferView)];
    const auto& data = m.buffers[std::size_t(view.buffer)].data;
    return QByteArray(reinterpret_cast<const char*>(data.data() + view.byteOffset), qsizetype(view.byteLength));
}

void compareCharacters(const Character& a, const Character& b)
{
    QCOMPARE(a.nodes.size(), b.nodes.size());
    for (std::size_t i = 0; i < a.nodes.size(); ++i) {
        QCOMPARE(a.nodes[i].name, b.nodes[i].name);
        QCOMPARE(a.nodes[i].parent, b.nodes[i].parent);
    }
    QCOMPARE(a.skins.size(), b.skins.size());
    for (std::size_t i = 0; i < a.skins.size(); ++i)
        QCOMPARE(a.skins[i].joints, b.skins[i].joints);
    QCOMPARE(a.meshes.size(), b.meshes.size());
    for (std::size_t i = 0; i < a.meshes.size(); ++i)
        for (std::size_t p = 0; p < a.meshes[i].primitives.size(); ++p) {
            QCOMPARE(a.meshes[i].primitives[p].positions, b.meshes[i].primitives[p].positions);
            QCOMPARE(a.meshes[i].primitives[p].indices, b.meshes[i].primitives[p].indices);
            QCOMPARE(a.meshes[i].primitives[p].weights, b.meshes[i].primitives[p].weights);
        }
    QCOMPARE(a.clips.size(), b.clips.size());
    for (std::size_t i = 0; i < a.clips.size(); ++i) {
        QCOMPARE(a.clips[i].name, b.clips[i].name);
        QCOMPARE(a.clips[i].channels.size(), b.clips[i].channels.size());
        for (std::size_t c = 0; c < a.clips[i].channels.size(); ++c)
            QCOMPARE(a.clips[i].channels[c].values, b.clips[i].channels[c].values);
    }
}

// Errors the Khronos glTF-Validator reports for `path`, or -1 when the validator is not configured
// ($RIGSCOPE_GLTF_VALIDATOR names packaging/gltf-validator/validate.mjs).
int validatorErrors(const QString& path, QByteArray* report)
{
    const QString script = qEnvironmentVariable("RIGSCOPE_GLTF_VALIDATOR");
    if (script.isEmpty())
        return -1;
    QProcess node;
    node.start(QStringLiteral("node"), {script, path});
    if (!node.waitForFinished(120000))
        return -2;
    *report = node.readAllStandardOutput() + node.readAllStandardError();
    return node.exitCode() == 0 ? 0 : qMax(1, node.exitCode());
}

} // namespace

class TestIoRoundtrip : public QObject {
    Q_OBJECT

private:
    QTemporaryDir m_dir;

    void roundTrip(const QString& input, const QString& outputName, bool checkImages)
    {
        Result<GltfDocument> doc = readGltfDocument(input.toStdString());
        QVERIFY2(doc.ok(), doc.ok() ? "" : doc.error().toString().c_str());
        const QString output = m_dir.filePath(outputName);
        Result<void> written = writeGltfDocument(*doc, output.toStdString());
        QVERIFY2(written.ok(), written.ok() ? "" : written.error().toString().c_str());
        Result<GltfDocument> again = readGltfDocument(output.toStdString());
        QVERIFY2(again.ok(), again.ok() ? "" : again.error().toString().c_str());
        QByteArray report;
        if (validatorErrors(input, &report) != -1) { // every input here is valid glTF, and so must the output be
            QVERIFY2(validatorErrors(input, &report) == 0, report.constData());
            QVERIFY2(validatorErrors(output, &report) == 0, report.constData());
        }
        Result<Character> a = importCharacter(*doc);
        Result<Character> b = importCharacter(*again);
        QVERIFY(a.ok() && b.ok());
        compareCharacters(*a, *b);
        if (checkImages) {
            QCOMPARE(again->model->images.size(), doc->model->images.size());
            QVERIFY(!doc->model->images.empty());
            for (std::size_t i = 0; i < doc->model->images.size(); ++i) {
                QCOMPARE(again->model->images[i].mimeType, doc->model->images[i].mimeType);
                QCOMPARE(imageBytes(*again->model, i), imageBytes(*doc->model, i));
            }
        }
    }

private Q_SLOTS:
    void fixture_data()
    {
        QTest::addColumn<bool>("png");
        QTest::addColumn<QString>("inputName");
        QTest::addColumn<QString>("outputName");
        QTest::newRow("glb -> glb") << false << "in.glb"
                                    << "out.glb";
        QTest::newRow("glb -> gltf") << false << "in2.glb"
                                     << "out.gltf";
        QTest::newRow("textured glb -> glb") << true << "tex.glb"
                                             << "tex-out.glb";
        QTest::newRow("textured glb -> gltf") << true << "tex2.glb"
                                              << "tex-out.gltf";
    }

    void fixture()
    {
        QFETCH(bool, png);
        QFETCH(QString, inputName);
        QFETCH(QString, outputName);
        FixtureSpec spec;
        spec.embeddedPng = png;
        spec.secondMesh = true;
        const QString input = m_dir.filePath(inputName);
        QVERIFY(writeFile(input, fixtureGlb(spec)));
        roundTrip(input, outputName, png);
        if (png) {
            Result<GltfDocument> out = readGltfDocument(m_dir.filePath(outputName).toStdString());
            QVERIFY(out.ok());
            QCOMPARE(imageBytes(*out->model, 0), tinyPng());
        }
    }

    void dataUriImageStaysADataUri()
    {
        const QByteArray json = editJson(fixtureGltf(), [](QJsonObject& root) {
            root[QStringLiteral("images")] = QJsonArray{QJsonObject{
                {QStringLiteral("uri"), QString::fromLatin1("data:image/png;base64," + tinyPng().toBase64())}}};
        });
        const QString input = m_dir.filePath(QStringLiteral("datauri.gltf"));
        QVERIFY(writeFile(input, json));
        roundTrip(input, QStringLiteral("datauri-out.gltf"), true);
        QFile out(m_dir.filePath(QStringLiteral("datauri-out.gltf")));
        QVERIFY(out.open(QIODevice::ReadOnly));
        QVERIFY(out.readAll().contains("data:image/png;base64," + tinyPng().toBase64()));
    }

    void externalBinBecomesBinChunk()
    {
        const QByteArray glb = fixtureGlb();
        QVERIFY(writeFile(m_dir.filePath(QStringLiteral("rig.bin")), glbBin(glb)));
        const QString input = m_dir.filePath(QStringLiteral("external.gltf"));
        QVERIFY(writeFile(input, editJson(glbJson(glb), [](QJsonObject& root) {
                              setJsonPath(root, QStringLiteral("buffers/0/uri"), QStringLiteral("rig.bin"));
                          })));
        roundTrip(input, QStringLiteral("external-out.glb"), false);
        QFile out(m_dir.filePath(QStringLiteral("external-out.glb")));
        QVERIFY(out.open(QIODevice::ReadOnly));
        const QByteArray bytes = out.readAll();
        QVERIFY(!glbJson(bytes).contains("uri"));
        QVERIFY(glbBin(bytes).startsWith(glbBin(glb)));
    }

    void emptyValuesInExtrasAndExtensionsSurvive_data()
    {
        QTest::addColumn<QString>("outputName");
        QTest::newRow("to .glb") << "empties-out.glb";
        QTest::newRow("to .gltf") << "empties-out.gltf";
    }
    void emptyValuesInExtrasAndExtensionsSurvive()
    {
        // tinygltf alone reads `[]`, `{}` and `null` as absent (an array loses the element) and writes an empty
        // array or object as null: VRM blocks are full of them.
        QFETCH(QString, outputName);
        const QJsonObject extras = QJsonDocument::fromJson(R"({"list": [], "map": {}, "none": null,
            "mixed": [1, null, [], {"deep": {}}, 2], "kept": 0.5})")
                                       .object();
        const QJsonObject extension = QJsonDocument::fromJson(R"({"groups": [{"binds": [], "values": {}}],
            "count": 3})")
                                          .object();
        const QByteArray json = editJson(fixtureGltf(), [&](QJsonObject& root) {
            root[QStringLiteral("extras")] = extras;
            setJsonPath(root, QStringLiteral("nodes/0/extensions"),
                        QJsonObject{{QStringLiteral("EXT_fixture"), extension}});
        });
        const QString input = m_dir.filePath(QStringLiteral("empties.gltf"));
        QVERIFY(writeFile(input, json));
        Result<GltfDocument> doc = readGltfDocument(input.toStdString());
        QVERIFY2(doc.ok(), doc.ok() ? "" : doc.error().toString().c_str());
        const QString output = m_dir.filePath(outputName);
        QVERIFY(writeGltfDocument(*doc, output.toStdString()).ok());
        QFile file(output);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QByteArray bytes = file.readAll();
        const QJsonObject written = QJsonDocument::fromJson(bytes.startsWith("glTF") ? glbJson(bytes) : bytes).object();
        QCOMPARE(written.value(QStringLiteral("extras")).toObject(), extras);
        QCOMPARE(written.value(QStringLiteral("nodes"))
                     .toArray()[0]
                     .toObject()
                     .value(QStringLiteral("extensions"))
                     .toObject()
                     .value(QStringLiteral("EXT_fixture"))
                     .toObject(),
                 extension);
    }

    void unwritablePathIsAnError()
    {
        const QString input = m_dir.filePath(QStringLiteral("w.glb"));
        QVERIFY(writeFile(input, fixtureGlb()));
        Result<GltfDocument> doc = readGltfDocument(input.toStdString());
        QVERIFY(doc.ok());
        const std::string target = m_dir.filePath(QStringLiteral("no/such/folder/out.glb")).toStdString();
        Result<void> written = writeGltfDocument(*doc, target);
        QVERIFY(!written.ok());
        QCOMPARE(written.error().file, target);
        QVERIFY(written.error().message.find("cannot write") != std::string::npos);
    }

    void realTexturedCharacter()
    {
        RIGSCOPE_REQUIRE_ASSET(soldier, "Soldier.glb");
        roundTrip(soldier, QStringLiteral("Soldier-out.glb"), true);
        roundTrip(soldier, QStringLiteral("Soldier-out.gltf"), true);
    }
};

QTEST_GUILESS_MAIN(TestIoRoundtrip)
#include "test_io_roundtrip.moc"
