// The malformed-file corpus of issue 12 (tests/core/io/malformed, made by generate.py there): each file
// through the reader and the importer, with the exact outcome: accepted or refused, the place, the words
// of the message, and what is written back.
#include "core/io/character_import.h"
#include "core/io/gltf_document.h"
#include "core/io/json_preflight.h"
#include "tests/core/io/file_checks.h"
#include "tests/support/test_support.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <tiny_gltf.h>

#include <sys/stat.h>
#include <unistd.h>

using namespace rigscope;
using namespace rigscope::test;

namespace {

// A copy of a corpus file in `dir` (external buffers are looked up beside the model).
QString copyToDir(const QTemporaryDir& dir, const QString& name)
{
    const QString target = dir.filePath(name);
    QFile::remove(target);
    if (!QFile::copy(corpusFile(name), target))
        qFatal("cannot copy %s", qPrintable(name));
    return target;
}

} // namespace

class TestIoMalformed : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void refused_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QString>("place");
        QTest::addColumn<QString>("words");
        QTest::newRow("40 primitives share a 24 MB accessor without bufferView")
            << "shared_virtual_accessor.gltf"
            << "accessors[1]"
            << "without a bufferView, counted at every use, exceed";
        QTest::newRow("URI with an embedded NUL") << "uri_with_nul.gltf"
                                                  << "buffers[0].uri"
                                                  << "uri 'pay\\x00load.bin' decodes to a control byte";
        QTest::newRow("bad base64") << "bad_base64.gltf"
                                    << "buffers[0]"
                                    << "data URI has a character that is not base64 at offset 100037";
        QTest::newRow("accessor without componentType") << "accessor_without_component_type.gltf"
                                                        << "accessors[0]"
                                                        << "componentType";
        QTest::newRow("bufferView without buffer") << "buffer_view_without_buffer.gltf"
                                                   << "bufferViews[0]"
                                                   << "buffer";
        QTest::newRow("buffer without byteLength") << "buffer_without_byte_length.gltf"
                                                   << "buffers[0]"
                                                   << "byteLength";
        QTest::newRow("asset without version") << "asset_without_version.gltf"
                                               << "asset"
                                               << "\"asset\" object";
        QTest::newRow("not JSON") << "invalid_json.gltf"
                                  << "JSON"
                                  << "not valid JSON at line 3, column 14 (byte 45)";
        QTest::newRow("GLB view past the BIN chunk") << "glb_view_past_bin.glb"
                                                     << "bufferViews[1]"
                                                     << "range (offset 36, length 40) ends past buffers[0] (36 bytes)";
        QTest::newRow("translation beyond the float range") << "translation_beyond_float.gltf"
                                                            << "nodes[0].translation[0]"
                                                            << "value 1e+39 is not a finite 32-bit float";
        QTest::newRow("matrix beyond the float range") << "matrix_beyond_float.gltf"
                                                       << "nodes[0].matrix[13]"
                                                       << "value -1e+300 is not a finite 32-bit float";
        QTest::newRow("infinite normal") << "normal_infinite.gltf"
                                         << "meshes[0].primitives[0].attributes.NORMAL"
                                         << "normal 2 is not finite";
        QTest::newRow("number beyond a double")
            << "number_beyond_double.gltf"
            << "nodes[0].translation[1]"
            << "number 1e400 out of range (beyond a double) at line 19, column 5 (byte 179)";
        QTest::newRow("VRM 1.0 node 2^32 (tinygltf: node 0)") << "vrm1_node_wraps_to_valid.gltf"
                                                              << "extensions.VRMC_vrm.humanoid.humanBones.hips.node"
                                                              << "node 4294967296 is not in the file (1 nodes)";
        QTest::newRow("VRM 0.x node 2^31 (tinygltf: INT_MIN)") << "vrm0_node_past_int_max.gltf"
                                                               << "extensions.VRM.humanoid.humanBones[0].node"
                                                               << "node 2147483648 is not in the file (1 nodes)";
        QTest::newRow("VRM 0.x negative node") << "vrm0_node_negative.gltf"
                                               << "extensions.VRM.humanoid.humanBones[0].node"
                                               << "node -1 is not a node index (negative)";
        QTest::newRow("VRM 1.0 fractional node") << "vrm1_node_fraction.gltf"
                                                 << "extensions.VRMC_vrm.humanoid.humanBones.hips.node"
                                                 << "node 0.5 is not a node index (not an integer)";
        QTest::newRow("VRM 1.0 node past the node count") << "vrm1_node_past_node_count.gltf"
                                                          << "extensions.VRMC_vrm.humanoid.humanBones.hips.node"
                                                          << "node 1 is not in the file (1 nodes)";
    }

    void refused()
    {
        QFETCH(QString, name);
        QFETCH(QString, place);
        QFETCH(QString, words);
        const std::string path = corpusFile(name).toStdString();
        Result<Character> loaded = loadCharacter(path);
        QVERIFY2(!loaded.ok(), "accepted");
        QCOMPARE(loaded.error().file, path);
        QCOMPARE(QString::fromStdString(loaded.error().place), place);
        QVERIFY2(QString::fromStdString(loaded.error().message).contains(words), loaded.error().message.c_str());
        // One short line: never the 100 kB data URI, never a newline.
        QVERIFY2(loaded.error().toString().size() < 400, loaded.error().toString().c_str());
        QVERIFY(loaded.error().toString().find('\n') == std::string::npos);
    }

    void refusedExternalBufferSaysWhy_data()
    {
        QTest::addColumn<QString>("kind");
        QTest::addColumn<QString>("words");
        QTest::newRow("directory") << "directory"
                                   << "uri 'payload.bin' is a directory, not a file";
        QTest::newRow("FIFO") << "fifo"
                              << "uri 'payload.bin' is a FIFO, not a regular file";
        QTest::newRow("symbolic link out of the folder")
            << "symlink"
            << "uri 'payload.bin' resolves outside the model's folder (a symbolic link)";
        QTest::newRow("over the size limit") << "large"
                                             << "uri 'payload.bin' is larger than the limit of 1000 bytes (4096 bytes)";
        QTest::newRow("absent") << "absent"
                                << "uri 'payload.bin' does not exist";
    }

    void refusedExternalBufferSaysWhy()
    {
        QFETCH(QString, kind);
        QFETCH(QString, words);
        QTemporaryDir outside;
        QTemporaryDir dir;
        const QString model = copyToDir(dir, QStringLiteral("external_buffer.gltf"));
        const QString payload = dir.filePath(QStringLiteral("payload.bin"));
        ReadOptions options;
        if (kind == QLatin1String("directory")) {
            QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("payload.bin")));
        } else if (kind == QLatin1String("fifo")) {
            QCOMPARE(::mkfifo(payload.toLocal8Bit().constData(), 0600), 0);
        } else if (kind == QLatin1String("symlink")) {
            const QString target = outside.filePath(QStringLiteral("real.bin"));
            QVERIFY(writeFile(target, QByteArray(36, '\0')));
            QVERIFY(QFile::link(target, payload));
        } else if (kind == QLatin1String("large")) {
            QVERIFY(writeFile(payload, QByteArray(4096, '\0')));
            options.maxFileBytes = 1000;
        }
        Result<GltfDocument> read = readGltfDocument(model.toStdString(), options);
        QVERIFY2(!read.ok(), "accepted");
        QCOMPARE(read.error().place, std::string("buffers[0]"));
        QCOMPARE(QString::fromStdString(read.error().message), words);
        // Never a probe relative to the current directory.
        QVERIFY(read.error().message.find("./") == std::string::npos);
    }

    // tinygltf words every refused image "File not found"; the warning gives the reason the reader refused it.
    void refusedExternalImageSaysWhy_data()
    {
        QTest::addColumn<QString>("kind");
        QTest::addColumn<QString>("reason");
        QTest::newRow("symbolic link out of the folder") << "symlink"
                                                         << "resolves outside the model's folder (a symbolic link)";
        QTest::newRow("FIFO") << "fifo"
                              << "is a FIFO, not a regular file";
        QTest::newRow("device (a link to /dev/zero)") << "device"
                                                      << "is a device or other special file, not a regular file";
        QTest::newRow("directory") << "directory"
                                   << "is a directory, not a file";
        QTest::newRow("absent") << "absent"
                                << "does not exist";
    }

    void refusedExternalImageSaysWhy()
    {
        QFETCH(QString, kind);
        QFETCH(QString, reason);
        QTemporaryDir outside;
        QTemporaryDir dir;
        const QString model = dir.filePath(QStringLiteral("textured.gltf"));
        QVERIFY(writeFile(model, R"({"asset":{"version":"2.0"},"images":[{"uri":"tex.png","name":"skin"}]})"));
        const QString image = dir.filePath(QStringLiteral("tex.png"));
        if (kind == QLatin1String("symlink")) {
            const QString target = outside.filePath(QStringLiteral("real.png"));
            QVERIFY(writeFile(target, QByteArray(64, 'p')));
            QVERIFY(QFile::link(target, image));
        } else if (kind == QLatin1String("fifo")) {
            QCOMPARE(::mkfifo(image.toLocal8Bit().constData(), 0600), 0);
        } else if (kind == QLatin1String("device")) {
            QVERIFY(QFile::link(QStringLiteral("/dev/zero"), image));
        } else if (kind == QLatin1String("directory")) {
            QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("tex.png")));
        }
        Result<GltfDocument> read = readGltfDocument(model.toStdString());
        QVERIFY2(read.ok(), read.ok() ? "" : read.error().toString().c_str());
        QCOMPARE(read->warnings.size(), std::size_t(1));
        QCOMPARE(QString::fromStdString(read->warnings[0]),
                 QStringLiteral("images[0]: uri 'tex.png' %1; the image is kept as a reference").arg(reason));
        QCOMPARE(read->model->images.at(0).uri, std::string("tex.png"));
    }

    void sceneWithoutPropertiesIsWrittenAsAnObject_data()
    {
        QTest::addColumn<QString>("extension");
        QTest::newRow(".gltf") << "gltf";
        QTest::newRow(".glb") << "glb";
    }

    void sceneWithoutPropertiesIsWrittenAsAnObject()
    {
        QFETCH(QString, extension);
        Result<GltfDocument> read =
            readGltfDocument(corpusFile(QStringLiteral("scene_without_properties.gltf")).toStdString());
        QVERIFY2(read.ok(), read.ok() ? "" : read.error().toString().c_str());
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("out.") + extension);
        Result<void> written = writeGltfDocument(*read, out.toStdString());
        QVERIFY2(written.ok(), written.ok() ? "" : written.error().toString().c_str());
        QFile file(out);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QByteArray bytes = file.readAll();
        QVERIFY2(!bytes.contains("null"), bytes.left(400).constData());
        Result<Character> again = loadCharacter(out.toStdString());
        QVERIFY2(again.ok(), again.ok() ? "" : again.error().toString().c_str());
    }

    void sceneRootListedTwiceIsOneRoot()
    {
        Result<Character> loaded =
            loadCharacter(corpusFile(QStringLiteral("scene_root_listed_twice.gltf")).toStdString());
        QVERIFY2(loaded.ok(), loaded.ok() ? "" : loaded.error().toString().c_str());
        QCOMPARE(loaded->sceneRoots, std::vector<int>{0});
        QCOMPARE(loaded->warnings.size(), std::size_t(1));
        QCOMPARE(loaded->warnings.front(),
                 std::string("scenes[0].nodes: 1 repeated entries (first: node 0), counted once"));
    }

    void anAccessorSharedByPrimitivesReachesEachOfThem()
    {
        Result<Character> loaded = loadCharacter(corpusFile(QStringLiteral("shared_accessor.gltf")).toStdString());
        QVERIFY2(loaded.ok(), loaded.ok() ? "" : loaded.error().toString().c_str());
        QCOMPARE(loaded->meshes[0].primitives.size(), std::size_t(3));
        for (const Primitive& primitive : loaded->meshes[0].primitives) {
            QCOMPARE(primitive.positions.size(), std::size_t(3));
            QCOMPARE(primitive.positions[1], glm::vec3(1, 0, 0));
            QCOMPARE(primitive.positions[2], glm::vec3(0, 1, 0));
        }
    }

    void glbBufferShorterThanItsBinChunkIsReadWithAWarning()
    {
        const std::string path = corpusFile(QStringLiteral("glb_buffer_shorter_than_bin.glb")).toStdString();
        Result<GltfDocument> read = readGltfDocument(path);
        QVERIFY2(read.ok(), read.ok() ? "" : read.error().toString().c_str());
        QCOMPARE(read->warnings.size(), std::size_t(1));
        QCOMPARE(QString::fromStdString(read->warnings[0]),
                 QStringLiteral("buffers[0]: byteLength 36 is shorter than the GLB BIN chunk (72 bytes) and "
                                "bufferViews[1] reaches past it (BUFFER_VIEW_TOO_LONG); read from the BIN chunk, "
                                "as three.js does"));
        Result<Character> character = importCharacter(*read);
        QVERIFY2(character.ok(), character.ok() ? "" : character.error().toString().c_str());
        // The second primitive reads the triangle from the part of the chunk past byteLength.
        QCOMPARE(character->meshes[0].primitives[1].positions[1], glm::vec3(1, 0, 0));
    }

    void textPositionCountsLinesAndCharacters_data()
    {
        QTest::addColumn<QByteArray>("text");
        QTest::addColumn<int>("byte");
        QTest::addColumn<QString>("expected");
        QTest::newRow("first byte") << QByteArray("x") << 1 << "line 1, column 1 (byte 0)";
        QTest::newRow("second line") << QByteArray("{\n  ]") << 5 << "line 2, column 3 (byte 4)";
        QTest::newRow("UTF-8 counts characters")
            << QByteArray("\"\xc3\xa9\xc3\xa9\" x") << 7 << "line 1, column 5 (byte 6)";
        QTest::newRow("past the end is clamped") << QByteArray("ab") << 99 << "line 1, column 3 (byte 2)";
    }

    void textPositionCountsLinesAndCharacters()
    {
        QFETCH(QByteArray, text);
        QFETCH(int, byte);
        QFETCH(QString, expected);
        QCOMPARE(QString::fromStdString(
                     io::textPosition(std::string_view(text.constData(), std::size_t(text.size())), std::size_t(byte))),
                 expected);
    }
};

QTEST_GUILESS_MAIN(TestIoMalformed)
#include "test_io_malformed.moc"
