// The protection of inputs (core/output/input_protection.h), through the readers that register what they read
// and the one writer that consults it: a model's buffers and images, links to them, the lifetime of a
// registration, --force's one exception, and destinations compared as directory entries.
#include "core/io/gltf_document.h"
#include "core/output/atomic_write.h"
#include "core/output/input_protection.h"
#include "core/profile/mapping_formats.h"
#include "tests/core/io/file_checks.h"
#include "tests/support/test_support.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <unistd.h>

using namespace rigscope;
using namespace rigscope::test;

namespace {

// model.gltf (a triangle) with its buffer in "my buffer.bin" (a URI with '+' for the space, as tinygltf
// decodes it) and one image tex.png; `dir` gets all three.
void writeModel(const QString& dir)
{
    const float positions[] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    QByteArray bin(reinterpret_cast<const char*>(positions), sizeof(positions));
    QVERIFY(writeFile(QDir(dir).filePath(QStringLiteral("my buffer.bin")), bin));
    QVERIFY(writeFile(QDir(dir).filePath(QStringLiteral("tex.png")), "\x89PNG fake"));
    const QByteArray json = R"({"asset":{"version":"2.0"},
        "buffers":[{"uri":"my+buffer.bin","byteLength":36}],
        "bufferViews":[{"buffer":0,"byteLength":36}],
        "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],
        "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
        "nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}],
        "images":[{"uri":"tex.png"}],"textures":[{"source":0}]})";
    QVERIFY(writeFile(QDir(dir).filePath(QStringLiteral("model.gltf")), json));
}

} // namespace

class TestOutputInputProtection : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void everyFileOfAReadModelIsRefused_data()
    {
        QTest::addColumn<QString>("destination"); // in the model's folder
        QTest::addColumn<QString>("message");
        QTest::newRow("the model") << "model.gltf"
                                   << "refusing to write: it is the input '@DIR@/model.gltf'";
        QTest::newRow("its buffer, named by its URI")
            << "my buffer.bin"
            << "refusing to write: it is the buffer 'my+buffer.bin' of the input '@DIR@/model.gltf'";
        QTest::newRow("its image") << "tex.png"
                                   << "refusing to write: it is the image 'tex.png' of the input '@DIR@/model.gltf'";
        QTest::newRow("a symbolic link to the buffer")
            << "link.bin"
            << "refusing to write: it is the buffer 'my+buffer.bin' of the input '@DIR@/model.gltf' (a symbolic link "
               "to it)";
        QTest::newRow("a hard link to the image")
            << "hard.png"
            << "refusing to write: it is the image 'tex.png' of the input '@DIR@/model.gltf'";
        QTest::newRow("the model spelled through ..") << "sub/../model.gltf"
                                                      << "refusing to write: it is the input '@DIR@/model.gltf'";
    }

    void everyFileOfAReadModelIsRefused()
    {
        QFETCH(QString, destination);
        QFETCH(QString, message);
        QTemporaryDir dir;
        writeModel(dir.path());
        QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("sub")));
        QVERIFY(QFile::link(QStringLiteral("my buffer.bin"), dir.filePath(QStringLiteral("link.bin"))));
        QCOMPARE(::link(dir.filePath(QStringLiteral("tex.png")).toLocal8Bit().constData(),
                        dir.filePath(QStringLiteral("hard.png")).toLocal8Bit().constData()),
                 0);
        Result<GltfDocument> document = readGltfDocument(dir.filePath(QStringLiteral("model.gltf")).toStdString());
        QVERIFY(document.ok());
        const QStringList before = entries(dir.path());
        const QByteArray buffer = readAll(dir.filePath(QStringLiteral("my buffer.bin")));
        const std::string path = dir.filePath(destination).toStdString();

        const Result<void> checked = checkOutputDestination(path);
        QVERIFY(!checked.ok());
        QCOMPARE(checked.error().file, path);
        QCOMPARE(QString::fromStdString(checked.error().message), message.replace(QStringLiteral("@DIR@"), dir.path()));
        const Result<void> written = writeFileAtomically(path, "new bytes");
        QVERIFY(!written.ok());
        QCOMPARE(written.error().message, checked.error().message);
        QCOMPARE(entries(dir.path()), before);
        QCOMPARE(readAll(dir.filePath(QStringLiteral("my buffer.bin"))), buffer);
    }

    void protectionEndsWithTheLastCopyOfTheDocument()
    {
        QTemporaryDir dir;
        writeModel(dir.path());
        const std::string buffer = dir.filePath(QStringLiteral("my buffer.bin")).toStdString();
        {
            Result<GltfDocument> document = readGltfDocument(dir.filePath(QStringLiteral("model.gltf")).toStdString());
            QVERIFY(document.ok());
            const GltfDocument copy = *document;
            document = Error{};
            QVERIFY(!checkOutputDestination(buffer).ok()); // the copy still protects its files
        }
        QVERIFY(checkOutputDestination(buffer).ok());
        QVERIFY(writeFileAtomically(buffer, "replaced once nothing has it open").ok());
    }

    void aMappingFileIsProtectedWhileItsImportLives()
    {
        QTemporaryDir dir;
        const std::string profile = dir.filePath(QStringLiteral("p.json")).toStdString();
        QVERIFY(QFile::copy(QStringLiteral(RIGSCOPE_SOURCE_DIR "/tests/core/profile/data/golden_v2.json"),
                            QString::fromStdString(profile)));
        Result<ImportedMapping> imported = importMappingFile(profile);
        QVERIFY2(imported.ok(), imported ? "" : imported.error().toString().c_str());
        const Result<void> checked = checkOutputDestination(profile);
        QVERIFY(!checked.ok());
        QCOMPARE(checked.error().message, "refusing to write: it is the input '" + profile + "'");
        imported = Error{};
        QVERIFY(checkOutputDestination(profile).ok());
    }

    void mayReplaceAllowsTheModelOnly()
    {
        QTemporaryDir dir;
        writeModel(dir.path());
        const std::string model = dir.filePath(QStringLiteral("model.gltf")).toStdString();
        Result<GltfDocument> document = readGltfDocument(model);
        QVERIFY(document.ok());
        QVERIFY(checkOutputDestination(model, model).ok());
        QVERIFY(!checkOutputDestination(dir.filePath(QStringLiteral("tex.png")).toStdString(), model).ok());
        QVERIFY(!checkOutputDestination(model, dir.filePath(QStringLiteral("tex.png")).toStdString()).ok());
    }

    void aBatchInputIsProtectedBeforeItIsRead()
    {
        QTemporaryDir dir;
        const std::string input = dir.filePath(QStringLiteral("b.glb")).toStdString();
        QVERIFY(writeFile(QString::fromStdString(input), "not read yet"));
        const ProtectedInputPtr registered = protectInputFile(input);
        QVERIFY(!checkOutputDestination(input).ok());
        QVERIFY(checkOutputDestination(dir.filePath(QStringLiteral("absent.glb")).toStdString()).ok());
    }

    void destinationsAreComparedAsDirectoryEntries_data()
    {
        QTest::addColumn<QString>("a");
        QTest::addColumn<QString>("b");
        QTest::addColumn<bool>("same");
        QTest::newRow("one name") << "x.json"
                                  << "x.json" << true;
        QTest::newRow("through ..") << "sub/../x.json"
                                    << "x.json" << true;
        QTest::newRow("through a linked folder") << "linked/x.json"
                                                 << "sub/x.json" << true;
        QTest::newRow("a link and its target are two entries") << "link.json"
                                                               << "x.json" << false;
        QTest::newRow("two names") << "x.json"
                                   << "y.json" << false;
    }

    void destinationsAreComparedAsDirectoryEntries()
    {
        QFETCH(QString, a);
        QFETCH(QString, b);
        QFETCH(bool, same);
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("sub")));
        QVERIFY(QFile::link(dir.filePath(QStringLiteral("sub")), dir.filePath(QStringLiteral("linked"))));
        QVERIFY(QFile::link(QStringLiteral("x.json"), dir.filePath(QStringLiteral("link.json"))));
        QCOMPARE(sameDestination(dir.filePath(a).toStdString(), dir.filePath(b).toStdString()), same);
    }
};

QTEST_GUILESS_MAIN(TestOutputInputProtection)
#include "test_output_input_protection.moc"
