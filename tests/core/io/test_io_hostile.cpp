// Hostile files: each known hazard of tinygltf 2.7.0 and every kind of garbage input must end in a clean
// error (or, for image bombs, in a clean load that never decodes the image).
#include "tests/core/io/io_fixtures.h"

#include "core/io/character_import.h"
#include "core/io/safe_fs.h"

#include <QDir>
#include <QJsonArray>
#include <QTemporaryDir>
#include <QtTest>

#include <cstring>
#include <tiny_gltf.h>

using namespace rigscope;
using namespace rigscope::test;

Q_DECLARE_METATYPE(rigscope::ReadOptions)

namespace {

void putU32(QByteArray& bytes, qsizetype offset, std::uint32_t v)
{
    std::memcpy(bytes.data() + offset, &v, 4);
}

std::uint32_t u32(const QByteArray& bytes, qsizetype offset)
{
    std::uint32_t v = 0;
    std::memcpy(&v, bytes.constData() + offset, 4);
    return v;
}

QByteArray withJson(const QByteArray& glb, const std::function<void(QJsonObject&)>& edit)
{
    return makeGlb(editJson(glbJson(glb), edit), glbBin(glb));
}

// A PNG header that claims 100000 x 100000 pixels (a decoder would try to allocate 30 GB).
QByteArray pngBomb()
{
    QByteArray png = tinyPng();
    putU32(png, 16, 0xA0860100); // width 100000, big-endian
    putU32(png, 20, 0xA0860100); // height 100000
    return png;
}

QByteArray deepExtras(int depth, bool insideString)
{
    QByteArray json = fixtureGltf();
    const QByteArray open(depth, '['), close(depth, ']');
    const QByteArray extras = insideString ? "\"extras\":\"" + open + "\"," : "\"extras\":" + open + close + ",";
    const qsizetype asset = json.indexOf("\"asset\"");
    json.insert(asset, extras);
    return json;
}

} // namespace

class TestIoHostile : public QObject {
    Q_OBJECT

private:
    QTemporaryDir m_dir;

private Q_SLOTS:
    void refused_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<ReadOptions>("options");
        QTest::addColumn<QString>("message");
        const QByteArray glb = fixtureGlb();
        const ReadOptions defaults;

        {
            // BIN chunk length that runs to the end of the file: tinygltf 2.7.0 reads 8 bytes past it.
            QByteArray b = glb;
            const qsizetype binHeader = 20 + qsizetype(u32(b, 12));
            putU32(b, binHeader, std::uint32_t(b.size() - binHeader));
            QTest::newRow("over-long BIN chunk") << "overlong.glb" << b << defaults << "runs past the declared length";
        }
        {
            QByteArray b = glb;
            putU32(b, 8, std::uint32_t(b.size() + 64));
            QTest::newRow("declared length past the file")
                << "declared.glb" << b << defaults << "past the end of the file";
        }
        {
            QByteArray b = glb;
            putU32(b, 12, std::uint32_t(b.size()));
            QTest::newRow("JSON chunk past the file") << "json.glb" << b << defaults << "JSON chunk length";
        }
        {
            QByteArray b = glb;
            putU32(b, 20 + qsizetype(u32(b, 12)) + 4, 0x12345678);
            QTest::newRow("second chunk not BIN") << "type.glb" << b << defaults << "not of type BIN";
        }
        {
            QByteArray b = glb;
            putU32(b, 4, 1);
            QTest::newRow("GLB version 1") << "v1.glb" << b << defaults << "version 1 is not 2";
        }
        {
            FixtureSpec spec;
            spec.embeddedPng = true;
            const QByteArray png = fixtureGlb(spec);
            QTest::newRow("image bufferView past its buffer") << "image.glb" << withJson(png, [](QJsonObject& root) {
                const int view =
                    root[QStringLiteral("images")].toArray()[0].toObject()[QStringLiteral("bufferView")].toInt();
                setJsonPath(root, QStringLiteral("bufferViews/%1/byteLength").arg(view), 1 << 24);
            }) << defaults << "images[0]: bufferViews[";
            QTest::newRow("image bufferView index out of range")
                << "image2.glb"
                << withJson(png,
                            [](QJsonObject& root) { setJsonPath(root, QStringLiteral("images/0/bufferView"), 999); })
                << defaults << "images[0]: bufferView is not a valid bufferViews index";
        }
        QTest::newRow("20,000-deep extras")
            << "deep.gltf" << deepExtras(20000, false) << defaults << "JSON: nesting deeper than 512 levels";
        QTest::newRow("%00 buffer URI") << "nul.gltf" << editJson(fixtureGltf(), [](QJsonObject& root) {
            setJsonPath(root, QStringLiteral("buffers/0/uri"), QStringLiteral("%00"));
        }) << defaults << "buffers[0].uri: uri '%00' decodes to a control byte";
        QTest::newRow("%00 image URI") << "nulimage.gltf" << editJson(fixtureGltf(), [](QJsonObject& root) {
            root[QStringLiteral("images")] =
                QJsonArray{QJsonObject{{QStringLiteral("uri"), QStringLiteral("a%00b.png")}}};
        }) << defaults << "images[0].uri";
        QTest::newRow("../ URI") << "up.gltf" << editJson(fixtureGltf(), [](QJsonObject& root) {
            setJsonPath(root, QStringLiteral("buffers/0/uri"), QStringLiteral("sub/../../x.bin"));
        }) << defaults << "leaves the model's folder";
        QTest::newRow("absolute URI") << "abs.gltf" << editJson(fixtureGltf(), [](QJsonObject& root) {
            setJsonPath(root, QStringLiteral("buffers/0/uri"), QStringLiteral("/etc/passwd"));
        }) << defaults << "absolute path";
        QTest::newRow("URI with a scheme") << "http.gltf" << editJson(fixtureGltf(), [](QJsonObject& root) {
            setJsonPath(root, QStringLiteral("buffers/0/uri"), QStringLiteral("http://example.com/x.bin"));
        }) << defaults << "has a scheme";
        QTest::newRow("huge count") << "count.glb" << withJson(glb, [](QJsonObject& root) {
            setJsonPath(root, QStringLiteral("accessors/1/count"), qint64(1) << 31);
        }) << defaults << "accessors[1]: range ends past bufferViews[1]";
        QTest::newRow("huge count without bufferView") << "virtual.glb" << withJson(glb, [](QJsonObject& root) {
            removeJsonPath(root, QStringLiteral("accessors/1/bufferView"));
            setJsonPath(root, QStringLiteral("accessors/1/count"), qint64(1) << 40);
        }) << defaults << "without a bufferView exceeds the limit";
        {
            FixtureBuilder b;
            buildFixture(b);
            tinygltf::Model& m = b.model();
            const tinygltf::BufferView& view = m.bufferViews[std::size_t(m.accessors[5].bufferView)];
            std::uint32_t seed = 12345;
            for (std::size_t i = 0; i < view.byteLength; ++i) {
                seed = seed * 1664525u + 1013904223u;
                m.buffers[0].data[view.byteOffset + i] = std::uint8_t(seed >> 24);
            }
            QTest::newRow("garbage indices")
                << "garbage.glb" << b.toGlb() << defaults << "is not below the vertex count";
        }
        QTest::newRow("truncated GLB") << "truncated.glb" << glb.left(glb.size() / 2) << defaults
                                       << "past the end of the file";
        QTest::newRow("truncated header") << "short.glb" << glb.left(10) << defaults << "shorter than a GLB header";
        QTest::newRow("truncated .gltf") << "truncated.gltf" << fixtureGltf().left(300) << defaults << "JSON";
        QTest::newRow("empty file") << "empty.glb" << QByteArray() << defaults << "file is empty";
        QTest::newRow("not glTF: text") << "text.gltf" << QByteArray("hello, world\n") << defaults << "not a glTF file";
        QTest::newRow("not glTF: PNG") << "image.glb" << tinyPng() << defaults << "not a glTF file";
        QTest::newRow("JSON array, not object")
            << "array.gltf" << QByteArray("[1, 2, 3]") << defaults << "not a glTF file";
        QTest::newRow("JSON without asset") << "noasset.gltf" << QByteArray("{\"nodes\": []}") << defaults << "asset";
        ReadOptions small;
        small.maxFileBytes = 1000;
        QTest::newRow("file above the size limit") << "big.glb" << glb << small << "larger than the limit";
    }

    void refused()
    {
        QFETCH(QString, name);
        QFETCH(QByteArray, bytes);
        QFETCH(ReadOptions, options);
        QFETCH(QString, message);
        const QString path = m_dir.filePath(name);
        QVERIFY(writeFile(path, bytes));
        Result<Character> loaded = loadCharacter(path.toStdString(), options);
        QVERIFY2(!loaded.ok(), "hostile file accepted");
        const QString text = QString::fromStdString(loaded.error().toString());
        QVERIFY2(text.startsWith(path + QLatin1String(": ")), qPrintable(text));
        QVERIFY2(text.contains(message), qPrintable(text));
    }

    void directoryAsPath()
    {
        Result<Character> loaded = loadCharacter(m_dir.path().toStdString());
        QVERIFY(!loaded.ok());
        QVERIFY(QString::fromStdString(loaded.error().message).contains(QLatin1String("is a directory")));
    }

    void missingFile()
    {
        Result<Character> loaded = loadCharacter(m_dir.filePath(QStringLiteral("nope.glb")).toStdString());
        QVERIFY(!loaded.ok());
        QCOMPARE(loaded.error().message, std::string("no such file"));
    }

    void bracketsInsideStringsDoNotCount()
    {
        const QString path = m_dir.filePath(QStringLiteral("string.gltf"));
        QVERIFY(writeFile(path, deepExtras(20000, true)));
        Result<Character> loaded = loadCharacter(path.toStdString());
        QVERIFY2(loaded.ok(), loaded.ok() ? "" : loaded.error().toString().c_str());
    }

    void imageBombsAreNeverDecoded()
    {
        // In a bufferView and as a data URI: both load, and the bytes stay as they were.
        FixtureBuilder b;
        FixtureSpec spec;
        spec.embeddedPng = true;
        buildFixture(b, spec);
        const QByteArray bomb = pngBomb();
        tinygltf::Model& m = b.model();
        tinygltf::BufferView& view = m.bufferViews[std::size_t(m.images[0].bufferView)];
        view.byteOffset = m.buffers[0].data.size();
        view.byteLength = std::size_t(bomb.size());
        m.buffers[0].data.insert(m.buffers[0].data.end(), bomb.begin(), bomb.end());
        const QString glbPath = m_dir.filePath(QStringLiteral("bomb.glb"));
        QVERIFY(b.writeGlb(glbPath));
        Result<GltfDocument> doc = readGltfDocument(glbPath.toStdString());
        QVERIFY2(doc.ok(), doc.ok() ? "" : doc.error().toString().c_str());
        QCOMPARE(doc->model->images.size(), std::size_t(1));
        QVERIFY(doc->model->images[0].image.empty()); // nothing decoded, nothing copied

        const QByteArray json = editJson(fixtureGltf(), [&](QJsonObject& root) {
            root[QStringLiteral("images")] = QJsonArray{
                QJsonObject{{QStringLiteral("uri"), QString::fromLatin1("data:image/png;base64," + bomb.toBase64())}}};
        });
        const QString gltfPath = m_dir.filePath(QStringLiteral("bomb.gltf"));
        QVERIFY(writeFile(gltfPath, json));
        Result<GltfDocument> uriDoc = readGltfDocument(gltfPath.toStdString());
        QVERIFY2(uriDoc.ok(), uriDoc.ok() ? "" : uriDoc.error().toString().c_str());
        const std::vector<unsigned char>& kept = uriDoc->model->images.at(0).image;
        QCOMPARE(QByteArray(reinterpret_cast<const char*>(kept.data()), qsizetype(kept.size())), bomb);
        QCOMPARE(uriDoc->model->images[0].mimeType, std::string("image/png"));
    }

    void pathsOutsideTheFolderWhenAllowed()
    {
        const QByteArray glb = fixtureGlb();
        QVERIFY(writeFile(m_dir.filePath(QStringLiteral("shared.bin")), glbBin(glb)));
        const QByteArray json = editJson(glbJson(glb), [](QJsonObject& root) {
            setJsonPath(root, QStringLiteral("buffers/0/uri"), QStringLiteral("../shared.bin"));
        });
        const QString path = m_dir.filePath(QStringLiteral("inner/model.gltf"));
        QVERIFY(writeFile(path, json));
        QVERIFY(!loadCharacter(path.toStdString()).ok());
        ReadOptions allow;
        allow.allowPathsOutsideFolder = true;
        Result<Character> loaded = loadCharacter(path.toStdString(), allow);
        QVERIFY2(loaded.ok(), loaded.ok() ? "" : loaded.error().toString().c_str());
    }

    void safeFsRefusesWhatTinygltfWouldOpen()
    {
        io::SafeFsContext context;
        context.folder = QDir(m_dir.path()).canonicalPath().toStdString();
        context.maxBytes = 100;
        QVERIFY(writeFile(m_dir.filePath(QStringLiteral("small.bin")), QByteArray(10, 'x')));
        QVERIFY(writeFile(m_dir.filePath(QStringLiteral("large.bin")), QByteArray(200, 'x')));
        QVERIFY(QDir(m_dir.path()).mkpath(QStringLiteral("folder")));
        QVERIFY(io::refuseReason(context, m_dir.filePath(QStringLiteral("small.bin")).toStdString()).empty());
        QVERIFY(!io::refuseReason(context, m_dir.filePath(QStringLiteral("large.bin")).toStdString()).empty());
        QVERIFY(!io::refuseReason(context, m_dir.filePath(QStringLiteral("folder")).toStdString()).empty());
        QVERIFY(!io::refuseReason(context, context.folder + "/").empty());
        QVERIFY(!io::refuseReason(context, std::string("a\0b", 3)).empty());
        QVERIFY(!io::refuseReason(context, m_dir.filePath(QStringLiteral("../x")).toStdString()).empty());

        tinygltf::FsCallbacks fs = io::makeSafeFsCallbacks(&context);
        std::vector<unsigned char> data;
        std::string err;
        QVERIFY(!fs.ReadWholeFile(&data, &err, context.folder, fs.user_data));
        QVERIFY(data.empty());
        QVERIFY(fs.ReadWholeFile(&data, &err, m_dir.filePath(QStringLiteral("small.bin")).toStdString(), fs.user_data));
        QCOMPARE(data.size(), std::size_t(10));
        QVERIFY(!fs.WriteWholeFile(&err, m_dir.filePath(QStringLiteral("w.bin")).toStdString(), data, fs.user_data));
    }
};

QTEST_GUILESS_MAIN(TestIoHostile)
#include "test_io_hostile.moc"
