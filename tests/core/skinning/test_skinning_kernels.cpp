// computeSkinnedVertices against a straightforward reference (per vertex, the GLM mat4 sum of
// weight * jointWorld * inverseBind applied to the point), for both kernels, on random rigs and the sample.

#include "core/animation/pose.h"
#include "core/io/character_import.h"
#include "core/bounds/bounding_sphere.h"
#include "core/skinning/skinning.h"
#include "tests/core/skinning/random_rig.h"
#include "tests/support/test_support.h"

#include <QFileInfo>
#include <QtTest>

#include <cmath>
#include <cstring>

using namespace rigscope;

namespace {

struct Reference {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
};

// Straight from the glTF spec, per primitive of the rig model (not the compact data), in double-free float.
Reference referenceSkinning(const Character& character, int node, std::span<const glm::mat4> world)
{
    Reference ref;
    const Skin& skin = character.skins[character.nodes[node].skin];
    for (const Primitive& primitive : character.meshes[character.nodes[node].mesh].primitives) {
        if (!primitive.isSkinned())
            continue;
        for (std::size_t v = 0; v < primitive.vertexCount(); ++v) {
            glm::mat4 m(0.0f);
            for (int k = 0; k < 4; ++k) {
                const int j = primitive.joints[v][k];
                m += primitive.weights[v][k] * (world[skin.joints[j]] * skin.inverseBindMatrices[j]);
            }
            ref.positions.push_back(glm::vec3(m * glm::vec4(primitive.positions[v], 1.0f)));
            if (!primitive.normals.empty()) {
                // The glTF spec: normals go through the inverse transpose of the blended matrix.
                const glm::vec3 n = glm::transpose(glm::inverse(glm::mat3(m))) * primitive.normals[v];
                ref.normals.push_back(glm::length(n) > 0.0f ? glm::normalize(n) : n);
            }
        }
    }
    return ref;
}

std::vector<glm::mat4> poseWorld(const Character& character, const Clip* clip, float time)
{
    PoseEvaluator pose(character);
    std::vector<Transform> local(pose.nodeCount());
    std::vector<glm::mat4> world(pose.nodeCount());
    if (clip)
        pose.samplePose(*clip, time, local);
    else
        pose.restPose(local);
    pose.computeWorldMatrices(local, world);
    return world;
}

// The first skinned mesh of a random rig (its joint count follows the seed) and its joint matrices at `time`
// of the rig's clip.
struct PosedMesh {
    Character character;
    SkinnedMeshData mesh;
    std::vector<JointMatrix4x3> joints;
};

PosedMesh posedRandomMesh(int seed, int vertices, float time)
{
    test::RandomRigOptions options;
    options.seed = std::uint32_t(seed);
    options.vertexCount = vertices;
    options.jointCount = 1 + seed % 50;
    PosedMesh posed{test::makeRandomCharacter(options), {}, {}};
    const std::vector<glm::mat4> world = poseWorld(posed.character, &posed.character.clips[0], time);
    posed.mesh = buildSkinnedMeshData(posed.character).at(0);
    posed.joints.resize(posed.mesh.jointCount);
    buildJointMatrices(posed.character.skins[std::size_t(posed.mesh.skin)], world, posed.joints);
    return posed;
}

// Skins `mesh` with the AVX2 and the AVX-512 kernels (both available) into `avx2`, checking they give the
// same bits, positions and box.
void verifySameBits(const SkinnedMeshData& mesh, std::span<const JointMatrix4x3> joints, std::vector<float>& avx2)
{
    std::vector<float> avx512(mesh.positions.size());
    avx2.assign(mesh.positions.size(), 0.0f);
    const Aabb box2 = computeSkinnedVerticesWith(SkinningKernel::Avx2, mesh, joints, avx2);
    const Aabb box512 = computeSkinnedVerticesWith(SkinningKernel::Avx512, mesh, joints, avx512);
    QVERIFY(std::memcmp(avx2.data(), avx512.data(), avx2.size() * sizeof(float)) == 0);
    QCOMPARE(box512.min, box2.min);
    QCOMPARE(box512.max, box2.max);
}

// Every kernel this CPU can run (the portable one everywhere; AVX2 and AVX-512 where present).
std::vector<SkinningKernel> availableKernels()
{
    std::vector<SkinningKernel> kernels;
    for (SkinningKernel kernel : {SkinningKernel::Portable, SkinningKernel::Avx2, SkinningKernel::Avx512})
        if (skinningKernelAvailable(kernel))
            kernels.push_back(kernel);
    return kernels;
}

// Compares every kernel with the reference on every skinned mesh of the character; returns the worst
// position error relative to the extent of the mesh.
void compareWithReference(const Character& character, const Clip* clip, float time, bool withNormals)
{
    const std::vector<glm::mat4> world = poseWorld(character, clip, time);
    const std::vector<SkinnedMeshData> meshes = buildSkinnedMeshData(character);
    QCOMPARE(meshes.size(), character.skinnedMeshNodes().size());
    for (const SkinnedMeshData& mesh : meshes) {
        const Reference ref = referenceSkinning(character, mesh.node, world);
        QCOMPARE(ref.positions.size(), mesh.vertexCount());
        std::vector<JointMatrix4x3> joints(mesh.jointCount);
        buildJointMatrices(character.skins[mesh.skin], world, joints);
        Aabb refBox;
        for (const glm::vec3& p : ref.positions)
            refBox.extend(p);
        const float scale = std::max(1.0f, glm::length(refBox.size()));
        const bool normals = withNormals && !mesh.normals.empty();
        for (SkinningKernel kernel : availableKernels()) {
            std::vector<float> positions(3 * mesh.vertexCount(), NAN);
            std::vector<float> outNormals(normals ? 3 * mesh.vertexCount() : 0, NAN);
            const Aabb box = computeSkinnedVerticesWith(kernel, mesh, joints, positions, outNormals);
            Aabb ownBox;
            for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
                const glm::vec3 p(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
                ownBox.extend(p);
                const float error = glm::length(p - ref.positions[v]);
                if (!(error <= 2e-5f * scale))
                    QFAIL(qPrintable(QStringLiteral("%1 kernel, vertex %2: error %3 (scale %4)")
                                         .arg(QLatin1String(skinningKernelName(kernel)))
                                         .arg(v)
                                         .arg(error)
                                         .arg(scale)));
                if (normals) {
                    const glm::vec3 n(outNormals[3 * v], outNormals[3 * v + 1], outNormals[3 * v + 2]);
                    if (!(glm::length(n - ref.normals[v]) <= 1e-4f))
                        QFAIL(qPrintable(QStringLiteral("normal %1 differs").arg(v)));
                }
            }
            // The fused box is exactly the box of what was written.
            QCOMPARE(box.min, ownBox.min);
            QCOMPARE(box.max, ownBox.max);
        }
    }
}

} // namespace

class TestSkinningKernels : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void randomRigs_data()
    {
        QTest::addColumn<int>("seed");
        QTest::addColumn<int>("vertices");
        QTest::addColumn<int>("joints");
        QTest::addColumn<int>("primitives");
        QTest::addColumn<bool>("normals");
        QTest::newRow("one vertex") << 1 << 1 << 1 << 1 << true;
        QTest::newRow("two vertices") << 2 << 2 << 3 << 1 << true;
        QTest::newRow("odd count") << 3 << 7 << 5 << 2 << false;
        QTest::newRow("small") << 4 << 100 << 10 << 1 << true;
        QTest::newRow("many joints") << 5 << 3000 << 200 << 1 << true;
        QTest::newRow("three primitives") << 6 << 1001 << 40 << 3 << true;
        QTest::newRow("no normals") << 7 << 2500 << 30 << 1 << false;
        for (int seed = 10; seed < 30; ++seed)
            QTest::newRow(qPrintable(QStringLiteral("seed %1").arg(seed)))
                << seed << 200 + 37 * seed << 1 + seed << 1 + seed % 3 << (seed % 2 == 0);
    }
    void randomRigs()
    {
        QFETCH(int, seed);
        QFETCH(int, vertices);
        QFETCH(int, joints);
        QFETCH(int, primitives);
        QFETCH(bool, normals);
        test::RandomRigOptions options;
        options.seed = std::uint32_t(seed);
        options.vertexCount = vertices;
        options.jointCount = joints;
        options.primitiveCount = primitives;
        options.withNormals = normals;
        const Character character = test::makeRandomCharacter(options);
        compareWithReference(character, nullptr, 0.0f, normals);
        compareWithReference(character, &character.clips[0], 0.37f, normals);
        compareWithReference(character, &character.clips[0], 1.0f, normals);
    }

    void restPoseIsBindShape()
    {
        // With inverse bind matrices that invert the rest pose, skinning at rest gives back the positions.
        test::RandomRigOptions options;
        options.seed = 99;
        const Character character = test::makeRandomCharacter(options);
        const std::vector<glm::mat4> world = poseWorld(character, nullptr, 0.0f);
        const SkinnedMeshData mesh = buildSkinnedMeshData(character).at(0);
        std::vector<JointMatrix4x3> joints(mesh.jointCount);
        buildJointMatrices(character.skins[0], world, joints);
        std::vector<float> out(mesh.positions.size());
        computeSkinnedVertices(mesh, joints, out);
        for (std::size_t i = 0; i < out.size(); ++i)
            QVERIFY(std::abs(out[i] - mesh.positions[i]) < 1e-4f);
    }

    void vectorKernelsGiveTheSameBits_data()
    {
        QTest::addColumn<int>("seed");
        QTest::addColumn<int>("vertices");
        for (int vertices : {1, 3, 4, 5, 31, 32, 33, 127, 1000, 4099})
            QTest::newRow(qPrintable(QStringLiteral("%1 vertices").arg(vertices))) << 40 + vertices << vertices;
    }
    void vectorKernelsGiveTheSameBits()
    {
        // The AVX-512 kernel adds in the AVX2 kernel's order: a machine's instruction set never changes a
        // number (the GUI skins with normals, which takes the AVX2 path, and must show what the CLI prints).
        if (!skinningKernelAvailable(SkinningKernel::Avx512))
            QSKIP("this CPU has no AVX-512");
        QFETCH(int, seed);
        QFETCH(int, vertices);
        const PosedMesh posed = posedRandomMesh(seed, vertices, 0.61f);
        std::vector<float> avx2;
        verifySameBits(posed.mesh, posed.joints, avx2);
    }

    // Rigid blocks (weight 1 on one joint, as 87 % of Xbot's vertices) take the AVX-512 kernel's
    // sixteen-wide path: the same bits as the AVX2 kernel, which blends them, for any mix of rigid and
    // blended blocks and a short tail; the portable kernel agrees up to rounding.
    void rigidBlocksGiveTheSameBits_data() { vectorKernelsGiveTheSameBits_data(); }
    void rigidBlocksGiveTheSameBits()
    {
        QFETCH(int, seed);
        QFETCH(int, vertices);
        PosedMesh posed = posedRandomMesh(seed, vertices, 0.43f);
        SkinnedMeshData& mesh = posed.mesh;
        const std::vector<JointMatrix4x3>& joints = posed.joints;
        // Every other block becomes rigid, each on its own joint.
        for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
            const std::size_t block = v / kSkinBlock;
            if (block % 2 != 0)
                continue;
            const std::uint16_t joint = std::uint16_t(block % mesh.jointCount);
            for (int k = 0; k < 4; ++k) {
                mesh.joints[4 * v + std::size_t(k)] = joint;
                mesh.weights[4 * v + std::size_t(k)] = k == 0 ? 1.0f : 0.0f;
            }
        }
        updateBlockInfluences(mesh);
        const std::size_t rigid = std::size_t(std::count(mesh.blockRigid.begin(), mesh.blockRigid.end(), 1));
        QCOMPARE(rigid, mesh.vertexCount() / kSkinBlock / 2 + (mesh.vertexCount() / kSkinBlock) % 2);
        if (!skinningKernelAvailable(SkinningKernel::Avx512))
            QSKIP("this CPU has no AVX-512");
        std::vector<float> avx2;
        verifySameBits(mesh, joints, avx2);
        std::vector<float> portable(mesh.positions.size());
        const Aabb boxPortable = computeSkinnedVerticesWith(SkinningKernel::Portable, mesh, joints, portable);
        const Aabb box2 = computeAabb(avx2);
        const float scale = glm::length(box2.max - box2.min) + 1.0f;
        for (std::size_t i = 0; i < portable.size(); ++i)
            QVERIFY(std::abs(portable[i] - avx2[i]) <= 1e-5f * scale);
        QVERIFY(glm::length(boxPortable.min - box2.min) <= 1e-5f * scale);
        // A non-finite joint matrix poisons the box from a rigid block too.
        if (rigid > 0) {
            std::vector<JointMatrix4x3> bad = joints;
            bad[std::size_t(mesh.joints[0])].rows[0][3] = std::numeric_limits<float>::infinity();
            QVERIFY(!isFinite(computeSkinnedVerticesWith(SkinningKernel::Avx512, mesh, bad, avx2)));
        }
    }

    void emptyMesh()
    {
        SkinnedMeshData mesh;
        const std::vector<JointMatrix4x3> joints(1);
        std::vector<float> out;
        for (SkinningKernel kernel : availableKernels())
            QVERIFY(computeSkinnedVerticesWith(kernel, mesh, joints, out).isEmpty());
    }

    void sampleCharacter()
    {
        const QString path = test::samplePath();
        if (!QFileInfo::exists(path))
            QSKIP("the sample character is not generated yet");
        const Result<Character> character = loadCharacter(path.toStdString());
        QVERIFY2(character.ok(), character.ok() ? "" : character.error().toString().c_str());
        QVERIFY(!character->skinnedMeshNodes().empty());
        compareWithReference(*character, nullptr, 0.0f, true);
        for (const Clip& clip : character->clips)
            for (float t : {0.0f, clip.duration() * 0.31f, clip.duration()})
                compareWithReference(*character, &clip, t, true);
    }

    void realCharacters_data()
    {
        QTest::addColumn<QString>("file");
        for (const char* file : {"Soldier.glb", "Xbot.glb", "RobotExpressive.glb", "Fox.glb"})
            QTest::newRow(file) << QString::fromLatin1(file);
    }
    void realCharacters()
    {
        QFETCH(QString, file);
        const QString path = test::assetPath(file);
        if (path.isEmpty())
            QSKIP("real characters not available");
        const Result<Character> character = loadCharacter(path.toStdString());
        QVERIFY2(character.ok(), character.ok() ? "" : character.error().toString().c_str());
        const Clip& clip = character->clips.at(0);
        compareWithReference(*character, &clip, clip.duration() * 0.5f, true);
    }
};

QTEST_GUILESS_MAIN(TestSkinningKernels)
#include "test_skinning_kernels.moc"
