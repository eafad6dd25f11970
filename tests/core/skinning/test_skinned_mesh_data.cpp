// buildSkinnedMeshData (flattening, influence order, rigid primitives, normals) and buildJointMatrices
// (layout of the 4x3 rows).

#include "core/skinning/skinning.h"
#include "tests/core/skinning/random_rig.h"

#include <QtTest>

#include <glm/gtc/matrix_transform.hpp>

using namespace rigscope;

class TestSkinnedMeshData : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void influencesSortedAndPadded()
    {
        test::RandomRigOptions options;
        options.vertexCount = 500;
        options.jointCount = 9;
        const Character character = test::makeRandomCharacter(options);
        const std::vector<SkinnedMeshData> meshes = buildSkinnedMeshData(character);
        QCOMPARE(meshes.size(), std::size_t(1));
        const SkinnedMeshData& mesh = meshes[0];
        const Primitive& primitive = character.meshes[0].primitives[0];
        QCOMPARE(mesh.vertexCount(), primitive.vertexCount());
        QCOMPARE(int(mesh.jointCount), 9);
        QCOMPARE(mesh.node, character.skinnedMeshNodes()[0]);
        QCOMPARE(mesh.mesh, 0);
        QCOMPARE(mesh.skin, 0);
        for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
            const float* w = &mesh.weights[4 * v];
            const std::uint16_t* j = &mesh.joints[4 * v];
            QVERIFY(w[0] > 0.0f);
            for (int k = 1; k < 4; ++k) {
                QVERIFY(w[k] <= w[k - 1]);
                if (w[k] == 0.0f)
                    QCOMPARE(j[k], j[0]);
            }
            // The same multiset of (joint, weight) pairs with non-zero weight as in the primitive.
            float sum = 0.0f;
            for (int k = 0; k < 4; ++k) {
                sum += w[k];
                if (w[k] == 0.0f)
                    continue;
                bool found = false;
                for (int q = 0; q < 4; ++q)
                    found = found || (primitive.joints[v][q] == j[k] && primitive.weights[v][q] == w[k]);
                QVERIFY(found);
            }
            QVERIFY(std::abs(sum - 1.0f) < 1e-5f);
        }
        // Every block records the largest influence count of its vertices.
        QCOMPARE(mesh.blockInfluences.size(), (mesh.vertexCount() + kSkinBlock - 1) / kSkinBlock);
        for (std::size_t b = 0; b < mesh.blockInfluences.size(); ++b) {
            int most = 1;
            for (std::size_t v = b * kSkinBlock; v < std::min(mesh.vertexCount(), (b + 1) * kSkinBlock); ++v)
                for (int k = 0; k < 4; ++k)
                    if (mesh.weights[4 * v + k] != 0.0f)
                        most = std::max(most, k + 1);
            QCOMPARE(int(mesh.blockInfluences[b]), most);
        }
    }

    void blockInfluencesOfRigidRuns()
    {
        // One block of single-influence vertices, then one with a three-influence vertex.
        SkinnedMeshData mesh;
        for (std::size_t v = 0; v < 2 * kSkinBlock; ++v) {
            mesh.positions.insert(mesh.positions.end(), {0.0f, 0.0f, 0.0f});
            mesh.joints.insert(mesh.joints.end(), {0, 0, 0, 0});
            const bool three = v == kSkinBlock + 5;
            mesh.weights.insert(mesh.weights.end(),
                                {three ? 0.5f : 1.0f, three ? 0.3f : 0.0f, three ? 0.2f : 0.0f, 0.0f});
        }
        updateBlockInfluences(mesh);
        QCOMPARE(mesh.blockInfluences, (std::vector<std::uint8_t>{1, 3}));
        // The first block is rigid (weight 1 on joint 0 throughout); the second is not.
        QCOMPARE(mesh.blockRigid, (std::vector<std::uint8_t>{1, 0}));
        // A single vertex on another joint, or a weight just under 1, makes a block not rigid; so does
        // being the short last block.
        mesh.joints[4 * 7] = 1;
        updateBlockInfluences(mesh);
        QCOMPARE(mesh.blockRigid, (std::vector<std::uint8_t>{0, 0}));
        mesh.joints[4 * 7] = 0;
        mesh.weights[4 * 9] = std::nextafter(1.0f, 0.0f);
        updateBlockInfluences(mesh);
        QCOMPARE(mesh.blockRigid, (std::vector<std::uint8_t>{0, 0}));
        mesh.weights[4 * 9] = 1.0f;
        for (int k = 0; k < 3; ++k)
            mesh.positions.push_back(0.0f);
        mesh.joints.insert(mesh.joints.end(), {0, 0, 0, 0});
        mesh.weights.insert(mesh.weights.end(), {1.0f, 0.0f, 0.0f, 0.0f});
        updateBlockInfluences(mesh);
        QCOMPARE(mesh.blockRigid, (std::vector<std::uint8_t>{1, 0, 0}));
    }

    void primitivesConcatenated()
    {
        test::RandomRigOptions options;
        options.vertexCount = 10;
        options.primitiveCount = 3;
        Character character = test::makeRandomCharacter(options);
        // A rigid primitive inside the skinned mesh is left out.
        Primitive rigid;
        rigid.positions = {glm::vec3(1.0f), glm::vec3(2.0f), glm::vec3(3.0f)};
        rigid.indices = {0, 1, 2};
        character.meshes[0].primitives.insert(character.meshes[0].primitives.begin() + 1, std::move(rigid));
        const SkinnedMeshData mesh = buildSkinnedMeshData(character).at(0);
        QCOMPARE(mesh.vertexCount(), std::size_t(30));
        QCOMPARE(mesh.normals.size(), std::size_t(90));
        QCOMPARE(mesh.indices.size(), std::size_t(27));
        QCOMPARE(mesh.indices[9], 10u); // first index of the second skinned primitive, offset by 10
        const glm::vec3 first = character.meshes[0].primitives[2].positions[0];
        QCOMPARE(mesh.positions[30], first.x);
        QCOMPARE(mesh.positions[32], first.z);
    }

    void normalsDroppedWhenOnePrimitiveLacksThem()
    {
        test::RandomRigOptions options;
        options.vertexCount = 4;
        options.primitiveCount = 2;
        Character character = test::makeRandomCharacter(options);
        character.meshes[0].primitives[1].normals.clear();
        QVERIFY(buildSkinnedMeshData(character).at(0).normals.empty());
    }

    void noSkinnedMesh()
    {
        test::RandomRigOptions options;
        Character character = test::makeRandomCharacter(options);
        for (Node& node : character.nodes)
            node.skin = -1;
        QVERIFY(buildSkinnedMeshData(character).empty());
    }

    void severalMeshNodes()
    {
        test::RandomRigOptions options;
        options.meshCount = 3;
        options.vertexCount = 5;
        const Character character = test::makeRandomCharacter(options);
        const std::vector<SkinnedMeshData> meshes = buildSkinnedMeshData(character);
        QCOMPARE(meshes.size(), std::size_t(3));
        for (int i = 0; i < 3; ++i) {
            QCOMPARE(meshes[i].mesh, i);
            QCOMPARE(meshes[i].node, character.skinnedMeshNodes()[i]);
        }
    }

    void jointMatrixLayout()
    {
        Skin skin;
        skin.joints = {1, 0};
        const glm::mat4 a = glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3)) *
                            glm::rotate(glm::mat4(1.0f), 0.7f, glm::vec3(0, 1, 0));
        const glm::mat4 b = glm::scale(glm::mat4(1.0f), glm::vec3(2, 3, 4));
        skin.inverseBindMatrices = {b, glm::mat4(1.0f)};
        const std::vector<glm::mat4> world = {glm::mat4(1.0f), a};
        std::vector<JointMatrix4x3> out(2);
        buildJointMatrices(skin, world, out);
        const glm::mat4 expected = a * b;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c) {
                QCOMPARE(out[0].rows[r][c], expected[c][r]);
                QCOMPARE(out[1].rows[r][c], r == c ? 1.0f : 0.0f);
            }
    }
};

QTEST_GUILESS_MAIN(TestSkinnedMeshData)
#include "test_skinned_mesh_data.moc"
