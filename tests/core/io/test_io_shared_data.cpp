// Primitives that read the same accessors hold one array after import (issue 12: shared data is shared),
// and every use is still checked on its own (index bounds against its own vertex count, the budget).
#include "tests/core/io/io_fixtures.h"

#include "core/io/character_import.h"
#include "core/io/gltf_document.h"
#include "tests/core/io/file_checks.h"

#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include <tiny_gltf.h>

using namespace rigscope;
using namespace rigscope::test;

class TestIoSharedData : public QObject {
    Q_OBJECT

private:
    QTemporaryDir m_dir;

    Result<Character> load(const QString& name, const FixtureBuilder& builder)
    {
        const QString path = m_dir.filePath(name);
        if (!builder.writeGlb(path))
            return Error{path.toStdString(), {}, "test could not write the fixture"};
        return loadCharacter(path.toStdString());
    }

    // The fixture with its skinned primitive repeated `copies` times (the same accessors each time).
    static void repeatedPrimitive(FixtureBuilder& builder, int copies, bool indexed = true)
    {
        FixtureSpec spec;
        spec.indexed = indexed;
        buildFixture(builder, spec);
        std::vector<tinygltf::Primitive>& primitives = builder.model().meshes[0].primitives;
        for (int i = 1; i < copies; ++i)
            primitives.push_back(primitives[0]);
    }

private Q_SLOTS:
    // Many images naming one file (issue 18: 32 images of one 64 MiB texture took 2.2 GB): the file is read
    // from disk once, no image holds a copy of its bytes, and a written copy still names it.
    void imagesNamingOneFileReadItOnce_data()
    {
        QTest::addColumn<QString>("output");
        QTest::newRow(".gltf") << "copy.gltf";
        QTest::newRow(".glb") << "copy.glb";
    }
    void imagesNamingOneFileReadItOnce()
    {
        QFETCH(QString, output);
        QTemporaryDir dir;
        constexpr int kImages = 32;
        constexpr int kTextureBytes = 256 * 1024;
        QVERIFY(writeFile(dir.filePath(QStringLiteral("tex.png")), QByteArray(kTextureBytes, 't')));
        QByteArray images;
        for (int i = 0; i < kImages; ++i)
            images += QByteArray(i ? "," : "") + (i % 2 ? R"({"uri":"tex.png"})" : R"({"uri":"./tex%2Epng"})");
        const QString model = dir.filePath(QStringLiteral("textured.gltf"));
        QVERIFY(writeFile(model, R"({"asset":{"version":"2.0"},"images":[)" + images + "]}"));
        ReadOptions options;
        QStringList reads;
        options.onExternalFileRead = [&](const std::string& path) { reads.append(QString::fromStdString(path)); };
        options.maxFileBytes = kTextureBytes; // per distinct file: 32 references are not 32 times the size
        Result<GltfDocument> read = readGltfDocument(model.toStdString(), options);
        QVERIFY2(read.ok(), read.ok() ? "" : read.error().toString().c_str());
        QVERIFY2(read->warnings.empty(), read->warnings.empty() ? "" : read->warnings.front().c_str());
        QCOMPARE(reads.size(), 1);
        QCOMPARE(read->model->images.size(), std::size_t(kImages));
        for (const tinygltf::Image& image : read->model->images) {
            QVERIFY(image.image.empty());
            QVERIFY(image.uri == "tex.png" || image.uri == "./tex%2Epng");
        }
        const QString copy = dir.filePath(output);
        Result<void> written = writeGltfDocument(*read, copy.toStdString());
        QVERIFY2(written.ok(), written.ok() ? "" : written.error().toString().c_str());
        QVERIFY(QFileInfo(copy).size() < kTextureBytes / 16); // references, not 32 embedded copies
        Result<GltfDocument> reread = readGltfDocument(copy.toStdString());
        QVERIFY2(reread.ok(), reread.ok() ? "" : reread.error().toString().c_str());
        QCOMPARE(reread->model->images.size(), std::size_t(kImages));
        QCOMPARE(reread->model->images[1].uri, std::string("tex.png"));
    }

    void primitivesOnOneAccessorShareItsArrays_data()
    {
        QTest::addColumn<bool>("indexed");
        QTest::newRow("indices accessor") << true;
        QTest::newRow("generated indices") << false;
    }
    void primitivesOnOneAccessorShareItsArrays()
    {
        QFETCH(bool, indexed);
        FixtureBuilder single, repeated;
        repeatedPrimitive(single, 1, indexed);
        repeatedPrimitive(repeated, 3, indexed);
        Result<Character> one = load(QStringLiteral("single.glb"), single);
        Result<Character> three = load(QStringLiteral("repeated.glb"), repeated);
        QVERIFY2(one.ok(), one.ok() ? "" : one.error().toString().c_str());
        QVERIFY2(three.ok(), three.ok() ? "" : three.error().toString().c_str());
        const std::vector<Primitive>& primitives = three->meshes[0].primitives;
        QCOMPARE(primitives.size(), std::size_t(3));
        const Primitive& reference = one->meshes[0].primitives[0];
        QVERIFY(!reference.normals.empty() && reference.isSkinned());
        for (std::size_t p = 1; p < primitives.size(); ++p) {
            QVERIFY(primitives[p].positions.sharesStorageWith(primitives[0].positions));
            QVERIFY(primitives[p].normals.sharesStorageWith(primitives[0].normals));
            QVERIFY(primitives[p].joints.sharesStorageWith(primitives[0].joints));
            QVERIFY(primitives[p].weights.sharesStorageWith(primitives[0].weights));
            QVERIFY(primitives[p].indices.sharesStorageWith(primitives[0].indices));
        }
        // What each shared primitive holds is what the same primitive imports alone.
        for (const Primitive& primitive : primitives) {
            QVERIFY(std::equal(primitive.positions.begin(), primitive.positions.end(), reference.positions.begin(),
                               reference.positions.end()));
            QVERIFY(std::equal(primitive.normals.begin(), primitive.normals.end(), reference.normals.begin(),
                               reference.normals.end()));
            QVERIFY(std::equal(primitive.joints.begin(), primitive.joints.end(), reference.joints.begin(),
                               reference.joints.end()));
            QVERIFY(std::equal(primitive.weights.begin(), primitive.weights.end(), reference.weights.begin(),
                               reference.weights.end()));
            QVERIFY(std::equal(primitive.indices.begin(), primitive.indices.end(), reference.indices.begin(),
                               reference.indices.end()));
            QCOMPARE(primitive.influences, reference.influences);
        }
    }

    // A warning about shared weights is given for every primitive that has them, as before sharing.
    void sharedSkinWeightsWarnForEachPrimitive()
    {
        FixtureBuilder builder;
        FixtureSpec spec;
        spec.eightInfluences = true; // vertex 0 has 5 non-zero influences
        buildFixture(builder, spec);
        std::vector<tinygltf::Primitive>& primitives = builder.model().meshes[0].primitives;
        primitives.push_back(primitives[0]);
        Result<Character> c = load(QStringLiteral("eight.glb"), builder);
        QVERIFY2(c.ok(), c.ok() ? "" : c.error().toString().c_str());
        QVERIFY(c->meshes[0].primitives[1].joints.sharesStorageWith(c->meshes[0].primitives[0].joints));
        QCOMPARE(c->meshes[0].primitives[1].truncatedVertices, std::uint32_t(1));
        QStringList truncation;
        for (const std::string& w : c->warnings)
            if (QString::fromStdString(w).contains(QLatin1String("more than 4 influences")))
                truncation << QString::fromStdString(w);
        QCOMPARE(truncation.size(), 2);
        QVERIFY(truncation[0].startsWith(QLatin1String("meshes[0].primitives[0]: 1 vertices")));
        QVERIFY(truncation[1].startsWith(QLatin1String("meshes[0].primitives[1]: 1 vertices")));
    }

    // Shared indices are checked against each primitive's own vertex count: a primitive whose POSITION
    // has fewer vertices than an index it shares is refused at its own place.
    void sharedIndicesAreCheckedForEachPrimitive()
    {
        FixtureBuilder builder;
        FixtureSpec spec;
        buildFixture(builder, spec);
        tinygltf::Model& m = builder.model();
        tinygltf::Primitive second = m.meshes[0].primitives[0];
        tinygltf::Accessor fewer = m.accessors[std::size_t(second.attributes.at("POSITION"))];
        fewer.count = 3; // the quad's indices reach vertex 3
        fewer.maxValues.clear();
        fewer.minValues.clear();
        m.accessors.push_back(fewer);
        second.attributes = {{"POSITION", int(m.accessors.size()) - 1}};
        m.meshes[0].primitives.push_back(second);
        Result<Character> c = load(QStringLiteral("fewer.glb"), builder);
        QVERIFY(!c.ok());
        QCOMPARE(QString::fromStdString(c.error().place), QStringLiteral("meshes[0].primitives[1].indices"));
        QVERIFY2(QString::fromStdString(c.error().message).contains(QLatin1String("is not below the vertex count 3")),
                 c.error().message.c_str());
    }

    // Sharing is copy-on-write: changing one primitive's vertices leaves the others as imported.
    void changingOneSharedPrimitiveLeavesTheOthers()
    {
        FixtureBuilder builder;
        repeatedPrimitive(builder, 2);
        Result<Character> c = load(QStringLiteral("two.glb"), builder);
        QVERIFY2(c.ok(), c.ok() ? "" : c.error().toString().c_str());
        std::vector<Primitive>& primitives = c->meshes[0].primitives;
        const glm::vec3 before = primitives[1].positions[0];
        primitives[0].positions.set(0, glm::vec3(7.0f, 8.0f, 9.0f));
        QVERIFY(!primitives[0].positions.sharesStorageWith(primitives[1].positions));
        QCOMPARE(primitives[0].positions[0], glm::vec3(7.0f, 8.0f, 9.0f));
        QCOMPARE(primitives[1].positions[0], before);
    }
};

QTEST_GUILESS_MAIN(TestIoSharedData)
#include "test_io_shared_data.moc"
