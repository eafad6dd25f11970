// Import of every accessor layout the spec allows for the data a rig needs, through .glb and .gltf.
#include "tests/core/io/io_fixtures.h"

#include "core/io/character_import.h"

#include <QJsonArray>
#include <QTemporaryDir>
#include <QtTest>

#include <tiny_gltf.h>

using namespace rigscope;
using namespace rigscope::test;

Q_DECLARE_METATYPE(rigscope::test::FixtureSpec)

namespace {

bool near(float a, float b, float tolerance = 1e-3f)
{
    return std::abs(a - b) <= tolerance;
}

} // namespace

class TestIoImport : public QObject {
    Q_OBJECT

private:
    QTemporaryDir m_dir;

    Result<Character> loadBytes(const QString& name, const QByteArray& bytes)
    {
        const QString path = m_dir.filePath(name);
        if (!writeFile(path, bytes))
            return Error{path.toStdString(), {}, "test could not write the fixture"};
        return loadCharacter(path.toStdString());
    }

private Q_SLOTS:
    // Weights that do not sum to 1 (RobotExpressive's hands reach 1.755) are renormalised, and said so.
    void weightsNotSummingToOneWarn()
    {
        FixtureBuilder builder;
        buildFixture(builder);
        tinygltf::Model& m = builder.model();
        const tinygltf::Accessor& a = m.accessors[std::size_t(m.meshes[0].primitives[0].attributes.at("WEIGHTS_0"))];
        const tinygltf::BufferView& view = m.bufferViews[std::size_t(a.bufferView)];
        float* w = reinterpret_cast<float*>(m.buffers[0].data.data() + view.byteOffset + a.byteOffset);
        for (int k = 0; k < 4; ++k)
            w[k] *= 1.5f; // vertex 0 now sums to 1.5
        Result<Character> c = loadBytes(QStringLiteral("overweight.glb"), builder.toGlb());
        QVERIFY2(c.ok(), c.ok() ? "" : c.error().toString().c_str());
        QCOMPARE(c->warnings.size(), std::size_t(1));
        const QString warning = QString::fromStdString(c->warnings[0]);
        QVERIFY2(warning.contains(QLatin1String("1 vertices have weights that do not sum to 1 (worst sum 1.5")),
                 qPrintable(warning));
        const glm::vec4 w0 = c->meshes[0].primitives[0].weights[0];
        QVERIFY(near(w0.x + w0.y + w0.z + w0.w, 1.0f, 1e-5f));
    }

    void accessorVariants_data()
    {
        QTest::addColumn<FixtureSpec>("spec");
        FixtureSpec s;
        QTest::newRow("u8 joints, float weights") << s;
        s = {};
        s.jointsComponent = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
        QTest::newRow("u16 joints") << s;
        s = {};
        s.weightsComponent = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
        QTest::newRow("normalized u8 weights") << s;
        s = {};
        s.weightsComponent = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
        QTest::newRow("normalized u16 weights") << s;
        s = {};
        s.interleaved = true;
        QTest::newRow("interleaved position+normal, byteStride 24") << s;
        s = {};
        s.sparse = 1;
        QTest::newRow("sparse over a base bufferView") << s;
        s = {};
        s.sparse = 2;
        QTest::newRow("sparse without a bufferView") << s;
        s = {};
        s.eightInfluences = true;
        QTest::newRow("JOINTS_1/WEIGHTS_1") << s;
        s.weightsComponent = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
        s.jointsComponent = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
        QTest::newRow("JOINTS_1/WEIGHTS_1 u16") << s;
        s = {};
        s.inverseBindMatrices = false;
        QTest::newRow("no inverseBindMatrices") << s;
        s = {};
        s.indexed = false;
        QTest::newRow("non-indexed") << s;
        s = {};
        s.indexComponent = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
        QTest::newRow("u8 indices") << s;
        s = {};
        s.indexComponent = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
        QTest::newRow("u32 indices") << s;
        s = {};
        s.cubic = true;
        QTest::newRow("CUBICSPLINE sampler") << s;
        s = {};
        s.secondMesh = true;
        QTest::newRow("two meshes, two skins") << s;
    }

    void accessorVariants()
    {
        QFETCH(FixtureSpec, spec);
        QVERIFY(m_dir.isValid());
        Result<Character> loaded = loadBytes(QStringLiteral("variant.glb"), fixtureGlb(spec));
        QVERIFY2(loaded.ok(), loaded.ok() ? "" : loaded.error().toString().c_str());
        const Character& c = *loaded;

        QCOMPARE(c.nodes.size(), std::size_t(spec.secondMesh ? 8 : 7));
        QCOMPARE(c.nodes[2].name, std::string("spine"));
        QCOMPARE(c.nodes[2].parent, 1);
        QCOMPARE(c.sceneRoots, (std::vector<int>{0}));
        QVERIFY(near(c.nodes[1].rest.translation.y, 1.0f));
        QCOMPARE(c.nodes[6].mesh, 0);
        QCOMPARE(c.nodes[6].skin, 0);

        QCOMPARE(c.skins.size(), std::size_t(spec.secondMesh ? 2 : 1));
        QCOMPARE(c.skins[0].joints, (std::vector<int>{1, 2, 3, 4, 5}));
        QCOMPARE(c.skins[0].skeleton, 1);
        QCOMPARE(c.skins[0].inverseBindMatrices.size(), std::size_t(5));
        const float expectedIbmY = spec.inverseBindMatrices ? -1.0f : 0.0f;
        QVERIFY(near(c.skins[0].inverseBindMatrices[1][3].y, expectedIbmY));
        QVERIFY(near(c.skins[0].inverseBindMatrices[1][0].x, 1.0f));

        QCOMPARE(c.meshes.size(), std::size_t(spec.secondMesh ? 2 : 1));
        const Primitive& p = c.meshes[0].primitives.at(0);
        QCOMPARE(p.vertexCount(), std::size_t(4));
        if (spec.indexed) {
            QCOMPARE(p.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
            QCOMPARE(p.triangleCount(), std::size_t(2));
        } else {
            QCOMPARE(p.indices, (std::vector<std::uint32_t>{0, 1, 2, 3})); // generated 0..n-1
            QCOMPARE(p.triangleCount(), std::size_t(1));
        }
        const glm::vec3 v1 = spec.sparse ? glm::vec3(3, 0, 0) : glm::vec3(1, 0, 0);
        const glm::vec3 v2 = spec.sparse ? glm::vec3(2, 2, 0) : glm::vec3(1, 1, 0);
        const glm::vec3 v3 = spec.sparse == 2 ? glm::vec3(0) : glm::vec3(0, 1, 0);
        QCOMPARE(p.positions[1], v1);
        QCOMPARE(p.positions[2], v2);
        QCOMPARE(p.positions[3], v3);
        if (!spec.sparse) {
            QCOMPARE(p.normals.size(), std::size_t(4));
            QCOMPARE(p.normals[3], glm::vec3(0, 0, 1));
        }

        QCOMPARE(p.influences, spec.eightInfluences ? 8 : 4);
        QCOMPARE(p.joints.size(), std::size_t(4));
        QCOMPARE(p.weights.size(), std::size_t(4));
        for (const glm::vec4& w : p.weights)
            QVERIFY(near(w.x + w.y + w.z + w.w, 1.0f, 1e-5f));
        QCOMPARE(p.joints[1], glm::u16vec4(0, 1, 0, 0));
        QVERIFY(near(p.weights[1].x, 0.4f) && near(p.weights[1].y, 0.6f));
        QVERIFY(near(p.weights[2].y, 0.8f));
        QCOMPARE(p.joints[3].x, std::uint16_t(1));
        if (spec.eightInfluences) {
            // 0.3 (joint 0), 0.3 (joint 4), 0.25 (joint 1), 0.1 (joint 3) kept; 0.05 (joint 2) dropped.
            QCOMPARE(p.truncatedVertices, std::uint32_t(1));
            QCOMPARE(p.joints[0], glm::u16vec4(0, 4, 1, 3));
            QVERIFY(near(p.weights[0].x, 0.3f / 0.95f) && near(p.weights[0].w, 0.1f / 0.95f));
            QCOMPARE(c.warnings.size(), std::size_t(1));
            QVERIFY(QString::fromStdString(c.warnings[0]).contains(QLatin1String("1 vertices have more than 4")));
            QVERIFY(QString::fromStdString(c.warnings[0]).startsWith(QLatin1String("meshes[0].primitives[0]")));
        } else {
            QCOMPARE(p.truncatedVertices, std::uint32_t(0));
            QVERIFY(c.warnings.empty());
        }
        if (spec.secondMesh) {
            QCOMPARE(c.meshes[1].primitives.size(), std::size_t(2));
            QVERIFY(!c.meshes[1].primitives[1].isSkinned());
            QCOMPARE(c.meshes[1].primitives[1].positions[0].z, 1.0f);
            QCOMPARE(c.skins[1].joints, (std::vector<int>{3, 4}));
            QCOMPARE(c.skins[1].inverseBindMatrices.size(), std::size_t(2));
        }

        QCOMPARE(c.clips.size(), std::size_t(1));
        const Clip& clip = c.clips[0];
        QCOMPARE(clip.name, std::string("walk"));
        QCOMPARE(clip.channels.size(), std::size_t(2));
        QCOMPARE(clip.duration(), 1.0f);
        const Channel& t = clip.channels[0];
        QCOMPARE(t.targetNode, 1);
        QCOMPARE(t.path, AnimationPath::Translation);
        QCOMPARE(t.interpolation, Interpolation::Linear);
        QCOMPARE(t.sourceSampler, 0);
        QCOMPARE(t.times, (std::vector<float>{0.0f, 0.5f, 1.0f}));
        QCOMPARE(t.values.size(), std::size_t(9));
        QCOMPARE(t.values[4], 1.5f);
        const Channel& r = clip.channels[1];
        QCOMPARE(r.path, AnimationPath::Rotation);
        QCOMPARE(r.components, 4);
        QCOMPARE(r.sourceSampler, 1);
        QCOMPARE(r.interpolation, spec.cubic ? Interpolation::CubicSpline : Interpolation::Step);
        QCOMPARE(r.values.size(), std::size_t(spec.cubic ? 24 : 8));
    }

    void gltfWithDataUri()
    {
        Result<Character> loaded = loadBytes(QStringLiteral("embedded.gltf"), fixtureGltf());
        QVERIFY2(loaded.ok(), loaded.ok() ? "" : loaded.error().toString().c_str());
        QCOMPARE(loaded->meshes[0].primitives[0].vertexCount(), std::size_t(4));
        QCOMPARE(loaded->clips[0].channels.size(), std::size_t(2));
    }

    void gltfWithExternalBin()
    {
        const QByteArray glb = fixtureGlb();
        QVERIFY(writeFile(m_dir.filePath(QStringLiteral("ext/rig data.bin")), glbBin(glb)));
        const QByteArray json = editJson(glbJson(glb), [](QJsonObject& root) {
            setJsonPath(root, QStringLiteral("buffers/0/uri"), QStringLiteral("rig%20data.bin"));
        });
        Result<Character> loaded = loadBytes(QStringLiteral("ext/external.gltf"), json);
        QVERIFY2(loaded.ok(), loaded.ok() ? "" : loaded.error().toString().c_str());
        QCOMPARE(loaded->skins[0].joints.size(), std::size_t(5));
        QCOMPARE(loaded->meshes[0].primitives[0].positions[2], glm::vec3(1, 1, 0));
    }

    void missingExternalBinIsAnError()
    {
        const QByteArray json = editJson(glbJson(fixtureGlb()), [](QJsonObject& root) {
            setJsonPath(root, QStringLiteral("buffers/0/uri"), QStringLiteral("missing.bin"));
        });
        Result<Character> loaded = loadBytes(QStringLiteral("missing.gltf"), json);
        QVERIFY(!loaded.ok());
        QVERIFY(QString::fromStdString(loaded.error().toString()).contains(QLatin1String("missing.gltf")));
    }
};

QTEST_GUILESS_MAIN(TestIoImport)
#include "test_io_import.moc"
