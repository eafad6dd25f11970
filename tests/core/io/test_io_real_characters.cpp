// The real third-party characters (when ../shared/assets is present) and the bundled sample, checked
// against what the files really contain.
#include "tests/support/test_support.h"

#include "core/io/character_import.h"

#include <QFileInfo>
#include <QtTest>

#include <set>

using namespace rigscope;
using namespace rigscope::test;

namespace {

std::vector<std::string> clipNames(const Character& c)
{
    std::vector<std::string> names;
    for (const Clip& clip : c.clips)
        names.push_back(clip.name);
    return names;
}

// Every weight row sums to 1 and every joint index is inside the skin.
void checkSkinning(const Character& c)
{
    for (int node : c.skinnedMeshNodes()) {
        const std::size_t joints = c.skins[std::size_t(c.nodes[std::size_t(node)].skin)].joints.size();
        for (const Primitive& p : c.meshes[std::size_t(c.nodes[std::size_t(node)].mesh)].primitives) {
            for (std::size_t v = 0; v < p.joints.size(); ++v) {
                const glm::vec4& w = p.weights[v];
                QVERIFY(std::abs(w.x + w.y + w.z + w.w - 1.0f) < 1e-4f);
                for (int k = 0; k < 4; ++k)
                    QVERIFY(p.joints[v][k] < joints);
            }
        }
    }
}

Character load(const QString& path)
{
    Result<Character> loaded = loadCharacter(path.toStdString());
    if (!loaded.ok())
        qFatal("%s", loaded.error().toString().c_str());
    return std::move(loaded).value();
}

} // namespace

class TestIoRealCharacters : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void soldier()
    {
        RIGSCOPE_REQUIRE_ASSET(path, "Soldier.glb");
        const Character c = load(path);
        QCOMPARE(c.nodes.size(), std::size_t(68));
        QCOMPARE(c.skins.size(), std::size_t(1));
        QCOMPARE(c.skins[0].joints.size(), std::size_t(49));
        QCOMPARE(c.skins[0].name, std::string("Character"));
        QCOMPARE(c.nodes[std::size_t(c.skins[0].joints[0])].name.rfind("mixamorig:", 0), std::size_t(0));
        QCOMPARE(clipNames(c), (std::vector<std::string>{"Idle", "Run", "TPose", "Walk"}));
        for (const Clip& clip : c.clips)
            QCOMPARE(clip.channels.size(), std::size_t(156));
        QCOMPARE(c.meshes.size(), std::size_t(2));
        QCOMPARE(c.meshes[0].name, std::string("vanguard_Mesh"));
        QCOMPARE(c.meshes[0].primitives[0].vertexCount(), std::size_t(7325));
        QCOMPARE(c.meshes[1].primitives[0].vertexCount(), std::size_t(109));
        QCOMPARE(c.meshes[0].primitives[0].influences, 4);
        checkSkinning(c);
    }

    void xbot()
    {
        RIGSCOPE_REQUIRE_ASSET(path, "Xbot.glb");
        const Character c = load(path);
        QCOMPARE(c.skins.size(), std::size_t(1));
        QCOMPARE(c.skins[0].joints.size(), std::size_t(65));
        QCOMPARE(c.clips.size(), std::size_t(1));
        QCOMPARE(c.clips[0].channels.size(), std::size_t(195));
        QCOMPARE(c.meshes.size(), std::size_t(2));
        QCOMPARE(c.meshes[0].primitives[0].vertexCount(), std::size_t(12473));
        QCOMPARE(c.meshes[1].primitives[0].vertexCount(), std::size_t(15901));
        checkSkinning(c);
    }

    void robotExpressive()
    {
        RIGSCOPE_REQUIRE_ASSET(path, "RobotExpressive.glb");
        const Character c = load(path);
        QCOMPARE(c.nodes.size(), std::size_t(74));
        QCOMPARE(c.skins.size(), std::size_t(2));
        QCOMPARE(c.skins[0].joints.size(), std::size_t(43));
        QCOMPARE(c.skins[1].joints.size(), std::size_t(43));
        QCOMPARE(c.meshes.size(), std::size_t(14));
        QCOMPARE(clipNames(c),
                 (std::vector<std::string>{"Dance", "Death", "Idle", "Jump", "No", "Punch", "Running", "Sitting",
                                           "Standing", "ThumbsUp", "Walking", "WalkJump", "Wave", "Yes"}));
        std::set<int> skinnedMeshes;
        for (int node : c.skinnedMeshNodes())
            skinnedMeshes.insert(c.nodes[std::size_t(node)].mesh);
        QVERIFY(skinnedMeshes.size() >= 2);
        checkSkinning(c);
    }

    void fox()
    {
        RIGSCOPE_REQUIRE_ASSET(path, "Fox.glb");
        const Character c = load(path);
        QCOMPARE(c.nodes.size(), std::size_t(29));
        QCOMPARE(c.skins.size(), std::size_t(1));
        QCOMPARE(c.skins[0].joints.size(), std::size_t(23));
        QCOMPARE(c.clips.size(), std::size_t(1));
        QCOMPARE(c.clips[0].channels.size(), std::size_t(69));
        QCOMPARE(c.meshes.size(), std::size_t(5));
        QCOMPARE(c.meshes[0].primitives[0].vertexCount(), std::size_t(1728));
        checkSkinning(c);
    }

    void bundledSample()
    {
        const QString path = samplePath();
        if (!QFileInfo::exists(path))
            QSKIP("the bundled sample is not generated yet");
        const Character c = load(path);
        QVERIFY(!c.skins.empty());
        QVERIFY(c.skins[0].joints.size() >= 20);
        QVERIFY(c.clips.size() >= 2);
        std::size_t vertices = 0;
        for (int node : c.skinnedMeshNodes())
            for (const Primitive& p : c.meshes[std::size_t(c.nodes[std::size_t(node)].mesh)].primitives)
                vertices += p.vertexCount();
        QVERIFY(vertices >= 1000);
        checkSkinning(c);
    }
};

QTEST_GUILESS_MAIN(TestIoRealCharacters)
#include "test_io_real_characters.moc"
