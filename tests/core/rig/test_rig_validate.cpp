// validate(Character): a valid hand-built character passes; each row breaks one thing and the error
// must name the place.
#include "tests/support/test_support.h"

#include "core/rig/validate.h"

#include <QtTest>

#include <cmath>
#include <functional>

using namespace rigscope;

using CharacterEdit = std::function<void(Character&)>;
Q_DECLARE_METATYPE(CharacterEdit)

namespace {

// 0 root -> 1 hips -> 2 spine; 3 body (mesh 0, skin 0) under root. Skin joints {1, 2}.
Character makeCharacter()
{
    Character c;
    c.nodes.resize(4);
    c.nodes[0].name = "root";
    c.nodes[0].children = {1, 3};
    c.nodes[1].name = "hips";
    c.nodes[1].parent = 0;
    c.nodes[1].children = {2};
    c.nodes[2].name = "spine";
    c.nodes[2].parent = 1;
    c.nodes[3].name = "body";
    c.nodes[3].parent = 0;
    c.nodes[3].mesh = 0;
    c.nodes[3].skin = 0;
    c.sceneRoots = {0};
    Skin skin;
    skin.joints = {1, 2};
    skin.inverseBindMatrices.assign(2, glm::mat4(1.0f));
    skin.skeleton = 1;
    c.skins.push_back(skin);
    Primitive p;
    p.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    p.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    p.joints = {{0, 0, 0, 0}, {0, 1, 0, 0}, {1, 0, 0, 0}};
    p.weights = {{1, 0, 0, 0}, {0.5f, 0.5f, 0, 0}, {1, 0, 0, 0}};
    p.indices = {0, 1, 2};
    p.influences = 4;
    Mesh mesh;
    mesh.primitives.push_back(p);
    c.meshes.push_back(mesh);
    Clip clip;
    clip.name = "idle";
    Channel ch;
    ch.targetNode = 1;
    ch.path = AnimationPath::Translation;
    ch.components = 3;
    ch.times = {0.0f, 1.0f};
    ch.values = {0, 0, 0, 0, 1, 0};
    clip.channels.push_back(ch);
    Channel cubic = ch;
    cubic.path = AnimationPath::Rotation;
    cubic.components = 4;
    cubic.interpolation = Interpolation::CubicSpline;
    cubic.values.assign(2 * 3 * 4, 0.0f);
    clip.channels.push_back(cubic);
    c.clips.push_back(clip);
    return c;
}

} // namespace

class TestRigValidate : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void validCharacterPasses()
    {
        const Result<void> r = validate(makeCharacter());
        QVERIFY2(r.ok(), r.ok() ? "" : r.error().toString().c_str());
        QVERIFY(validate(Character{}).ok());
    }

    void refused_data()
    {
        QTest::addColumn<CharacterEdit>("edit");
        QTest::addColumn<QString>("place");
        QTest::addColumn<QString>("message");
        const auto row = [](const char* name, CharacterEdit e, const char* place, const char* message) {
            QTest::newRow(name) << e << QString::fromLatin1(place) << QString::fromLatin1(message);
        };
        row(
            "parent out of range", [](Character& c) { c.nodes[0].parent = 9; }, "nodes[0]", "parent 9");
        row(
            "parent does not list the child", [](Character& c) { c.nodes[1].children.clear(); }, "nodes[", "parent");
        row(
            "child does not name the parent", [](Character& c) { c.nodes[2].children = {3}; }, "nodes[2]", "child 3");
        row(
            "node cycle",
            [](Character& c) {
                c.nodes[0].parent = 2;
                c.nodes[2].children = {0};
                c.sceneRoots.clear();
            },
            "nodes[", "node cycle");
        row(
            "mesh out of range", [](Character& c) { c.nodes[3].mesh = 5; }, "nodes[3]", "mesh 5");
        row(
            "skin out of range", [](Character& c) { c.nodes[3].skin = 5; }, "nodes[3]", "skin 5");
        row(
            "scene root with a parent", [](Character& c) { c.sceneRoots = {2}; }, "scene", "not a root");
        row(
            "joint node out of range", [](Character& c) { c.skins[0].joints[1] = 40; }, "skins[0].joints[1]",
            "node 40");
        row(
            "inverse bind matrix count", [](Character& c) { c.skins[0].inverseBindMatrices.pop_back(); }, "skins[0]",
            "1 inverse bind matrices for 2 joints");
        row(
            "skeleton out of range", [](Character& c) { c.skins[0].skeleton = 17; }, "skins[0]", "skeleton 17");
        row(
            "normal count", [](Character& c) { c.meshes[0].primitives[0].normals.pop_back(); },
            "meshes[0].primitives[0]", "normal count");
        row(
            "weights count", [](Character& c) { c.meshes[0].primitives[0].weights.pop_back(); },
            "meshes[0].primitives[0]", "joint/weight counts");
        row(
            "joint index >= joint count", [](Character& c) { c.meshes[0].primitives[0].joints.mutableData()[2].y = 2; },
            "meshes[0].primitives[0]", "joint index 2 at vertex 2");
        row(
            "triangle index >= vertex count", [](Character& c) { c.meshes[0].primitives[0].indices.set(1, 3); },
            "meshes[0].primitives[0]", "index 3 at position 1");
        row(
            "channel target out of range", [](Character& c) { c.clips[0].channels[0].targetNode = 8; },
            "animations[0].channels[0]", "target node 8");
        row(
            "no components", [](Character& c) { c.clips[0].channels[0].components = 0; }, "animations[0].channels[0]",
            "no components");
        row(
            "key times not increasing", [](Character& c) { c.clips[0].channels[0].times.set(1, 0.0f); },
            "animations[0].channels[0]", "not strictly increasing at key 1");
        row(
            "key time infinite", [](Character& c) { c.clips[0].channels[0].times.set(1, INFINITY); },
            "animations[0].channels[0]", "not finite");
        row(
            "value count", [](Character& c) { c.clips[0].channels[0].values.pop_back(); }, "animations[0].channels[0]",
            "5 values for 2 keys, expected 6");
        row(
            "CUBICSPLINE value count", [](Character& c) { c.clips[0].channels[1].values.resize(8); },
            "animations[0].channels[1]", "expected 24");
    }

    void refused()
    {
        QFETCH(CharacterEdit, edit);
        QFETCH(QString, place);
        QFETCH(QString, message);
        Character c = makeCharacter();
        edit(c);
        const Result<void> r = validate(c);
        QVERIFY2(!r.ok(), "the broken character was accepted");
        const QString text = QString::fromStdString(r.error().toString());
        QVERIFY2(QString::fromStdString(r.error().place).startsWith(place), qPrintable(text));
        QVERIFY2(text.contains(message), qPrintable(text));
    }
};

QTEST_GUILESS_MAIN(TestRigValidate)
#include "test_rig_validate.moc"
