// The seed's skeleton utilities: tree order, lookups by name with suggestions, the first skinned mesh's
// skeleton, and lookups by type through a lazily made, cached mapping.

#include "core/mapping/bone_lookup.h"
#include "tests/support/test_support.h"

using namespace rigscope;
using Type = HumanoidBoneType;

namespace {

// Appends a node named `name` under `parent` (-1: a new scene root) and returns its index.
int addNode(Character& character, const std::string& name, int parent)
{
    Node node;
    node.name = name;
    node.parent = parent;
    character.nodes.push_back(node);
    const int index = int(character.nodes.size()) - 1;
    if (parent >= 0)
        character.nodes[std::size_t(parent)].children.push_back(index);
    else
        character.sceneRoots.push_back(index);
    return index;
}

// Armature > Hips > (Spine > (LeftArm, RightArm), LeftUpLeg); a mesh node 'Body' skinned to those joints;
// and an unskinned 'Prop' listed before it.
struct Rig {
    Character character;
    int armature, hips, spine, leftArm, rightArm, leftUpLeg, prop, body;
};

Rig makeRig()
{
    Rig r;
    Character& c = r.character;
    r.prop = addNode(c, "Prop", -1);
    c.meshes.push_back(Mesh{"prop", {}});
    c.nodes[std::size_t(r.prop)].mesh = 0;
    r.armature = addNode(c, "Armature", -1);
    r.hips = addNode(c, "Hips", r.armature);
    r.spine = addNode(c, "Spine", r.hips);
    r.leftArm = addNode(c, "LeftArm", r.spine);
    r.rightArm = addNode(c, "RightArm", r.spine);
    r.leftUpLeg = addNode(c, "LeftUpLeg", r.hips);
    r.body = addNode(c, "Body", r.armature);
    c.meshes.push_back(Mesh{"body", {}});
    c.nodes[std::size_t(r.body)].mesh = 1;
    c.nodes[std::size_t(r.body)].skin = 0;
    Skin skin;
    skin.joints = {r.hips, r.spine, r.leftArm, r.rightArm, r.leftUpLeg};
    skin.inverseBindMatrices.assign(skin.joints.size(), glm::mat4(1.0f));
    c.skins.push_back(skin);
    return r;
}

} // namespace

class TestBoneLookup : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void treeOrderIsDepthFirstInFileOrder()
    {
        const Rig r = makeRig();
        QCOMPARE(nodesInTreeOrder(r.character, r.character.sceneRoots),
                 (std::vector<int>{r.prop, r.armature, r.hips, r.spine, r.leftArm, r.rightArm, r.leftUpLeg, r.body}));
        QCOMPARE(nodesInTreeOrder(r.character, {r.spine}), (std::vector<int>{r.spine, r.leftArm, r.rightArm}));
    }

    void treeOrderSurvivesMalformedTrees()
    {
        Rig r = makeRig();
        r.character.nodes[std::size_t(r.leftArm)].children = {r.hips, 99, -4}; // a cycle and bad indices
        const std::vector<int> order = nodesInTreeOrder(r.character, {r.armature, 1000});
        QCOMPARE(order, (std::vector<int>{r.armature, r.hips, r.spine, r.leftArm, r.rightArm, r.leftUpLeg, r.body}));
    }

    void deepChainNeedsNoRecursion()
    {
        // Deep enough to overflow a recursive walk's stack; iterative walks do not care.
        Character c;
        int parent = -1;
        for (int i = 0; i < 200000; ++i) {
            // Appended rather than `"n" + std::to_string(i)`: GCC 12 at -O3 warns falsely (-Wrestrict) on that.
            std::string name = std::to_string(i);
            name.insert(name.begin(), 'n');
            parent = addNode(c, name, parent);
        }
        QCOMPARE(findNodeByName(c, "n199999"), 199999);
        const Result<int> missing = findBoneByName(c, "n199999x");
        QVERIFY(!missing.ok());
        QCOMPARE(missing.error().message, std::string("bone 'n199999x' not found, did you mean 'n199999'?"));
    }

    void findByExactName_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<int>("root");      // -1: all scene roots, else an index of the rig's nodes (see below)
        QTest::addColumn<QString>("found"); // the expected node's name, empty for none
        QTest::newRow("a joint") << "LeftArm" << -1 << "LeftArm";
        QTest::newRow("the mesh node") << "Body" << -1 << "Body";
        QTest::newRow("case matters") << "leftarm" << -1 << "";
        QTest::newRow("no partial match") << "Left" << -1 << "";
        QTest::newRow("inside a subtree") << "RightArm" << 3 << "RightArm"; // 3 = Spine
        QTest::newRow("outside the subtree") << "LeftUpLeg" << 3 << "";
        QTest::newRow("empty name") << "" << -1 << "";
    }
    void findByExactName()
    {
        QFETCH(QString, name);
        QFETCH(int, root);
        QFETCH(QString, found);
        const Rig r = makeRig();
        const int node = findNodeByName(r.character, name.toStdString(), root);
        if (found.isEmpty())
            QCOMPARE(node, -1);
        else
            QCOMPARE(QString::fromStdString(r.character.nodes[std::size_t(node)].name), found);
    }

    void firstMatchInTreeOrderWins()
    {
        Character c;
        const int a = addNode(c, "A", -1);
        const int dupInside = addNode(c, "Dup", a);
        addNode(c, "Dup", -1); // a later root: after the whole first tree
        QCOMPARE(findNodeByName(c, "Dup"), dupInside);
    }

    void notFoundSuggestsTheClosestName_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QString>("message");
        QTest::newRow("one extra letter") << "LeftArmm"
                                          << "bone 'LeftArmm' not found, did you mean 'LeftArm'?";
        QTest::newRow("one letter off") << "RightArn"
                                        << "bone 'RightArn' not found, did you mean 'RightArm'?";
        QTest::newRow("case only") << "leftuplEG"
                                   << "bone 'leftuplEG' not found, did you mean 'LeftUpLeg'?";
        QTest::newRow("case only, short name") << "hips"
                                               << "bone 'hips' not found, did you mean 'Hips'?";
        QTest::newRow("namespace missing") << "Spin"
                                           << "bone 'Spin' not found, did you mean 'Spine'?";
        QTest::newRow("nothing close") << "Tentacle"
                                       << "bone 'Tentacle' not found";
        QTest::newRow("empty") << ""
                               << "bone '' not found";
    }
    void notFoundSuggestsTheClosestName()
    {
        QFETCH(QString, name);
        QFETCH(QString, message);
        const Rig r = makeRig();
        const Result<int> result = findBoneByName(r.character, name.toStdString());
        QVERIFY(!result.ok());
        QCOMPARE(QString::fromStdString(result.error().message), message);
        QVERIFY(result.error().file.empty() && result.error().place.empty());
    }

    void closestName_data()
    {
        QTest::addColumn<QStringList>("candidates");
        QTest::addColumn<QString>("name");
        QTest::addColumn<QString>("closest"); // empty: none
        const QStringList arms{"LeftArm", "RightArm", "LeftForeArm"};
        QTest::newRow("smallest distance") << arms << "LeftFreArm"
                                           << "LeftForeArm";
        QTest::newRow("exact spelling breaks a folded tie") << QStringList{"LEFTARM", "LeftArm"} << "LeftArmm"
                                                            << "LeftArm";
        QTest::newRow("tie goes to the first") << QStringList{"ab", "ba"} << "aa"
                                               << "ab";
        QTest::newRow("too far for a short name") << arms << "Leg"
                                                  << "";
        QTest::newRow("limit grows with length") << QStringList{"mixamorig:LeftForeArm"} << "mixamorig:LftFrArmm"
                                                 << "mixamorig:LeftForeArm";
        QTest::newRow("non-ASCII counts characters") << QStringList{"左腕", "右腕"} << "左脚"
                                                     << "左腕";
        QTest::newRow("no candidates") << QStringList{} << "Hips"
                                       << "";
    }
    void closestName()
    {
        QFETCH(QStringList, candidates);
        QFETCH(QString, name);
        QFETCH(QString, closest);
        std::vector<std::string> list;
        for (const QString& c : candidates)
            list.push_back(c.toStdString());
        const std::optional<std::string> found = rigscope::closestName(name.toStdString(), list);
        QCOMPARE(found.has_value(), !closest.isEmpty());
        if (found)
            QCOMPARE(QString::fromStdString(*found), closest);
    }

    void firstSkinnedSkeletonFromTheLowestCommonAncestor()
    {
        const Rig r = makeRig();
        const std::optional<SkinnedSkeleton> skeleton = findFirstSkinnedSkeleton(r.character);
        QVERIFY(skeleton.has_value());
        QCOMPARE(skeleton->meshNode, r.body); // the unskinned Prop comes first but has no skin
        QCOMPARE(skeleton->skin, 0);
        QCOMPARE(skeleton->root, r.hips); // every joint descends from Hips (or is Hips)
    }

    void firstSkinnedSkeletonUsesTheSkinsSkeletonNode()
    {
        Rig r = makeRig();
        r.character.skins[0].skeleton = r.armature;
        QCOMPARE(findFirstSkinnedSkeleton(r.character)->root, r.armature);
    }

    void firstSkinnedSkeletonInSceneOrderNotIndexOrder()
    {
        Rig r = makeRig();
        // A second skinned mesh, earlier in scene order (under Hips, before Body) but later in the node list.
        Skin second;
        second.joints = {r.leftArm, r.rightArm};
        r.character.skins.push_back(second);
        const int early = addNode(r.character, "Early", r.hips);
        r.character.nodes[std::size_t(early)].mesh = 1;
        r.character.nodes[std::size_t(early)].skin = 1;
        const std::optional<SkinnedSkeleton> skeleton = findFirstSkinnedSkeleton(r.character);
        QVERIFY(skeleton.has_value());
        QCOMPARE(skeleton->meshNode, early);
        QCOMPARE(skeleton->skin, 1);
        QCOMPARE(skeleton->root, r.spine);
        // Restricted to a subtree that only holds Body.
        const std::optional<SkinnedSkeleton> inBody = findFirstSkinnedSkeleton(r.character, r.body);
        QVERIFY(inBody.has_value());
        QCOMPARE(inBody->skin, 0);
    }

    void skeletonWithoutACommonAncestor()
    {
        Rig r = makeRig();
        const int stray = addNode(r.character, "Stray", -1);
        r.character.skins[0].joints.push_back(stray);
        const std::optional<SkinnedSkeleton> skeleton = findFirstSkinnedSkeleton(r.character);
        QVERIFY(skeleton.has_value());
        QCOMPARE(skeleton->root, -1);
    }

    void noSkinnedMesh_data()
    {
        QTest::addColumn<int>("variant");
        QTest::newRow("skin without mesh") << 0;
        QTest::newRow("mesh outside the scene") << 1;
        QTest::newRow("broken skin index") << 2;
        QTest::newRow("empty character") << 3;
    }
    void noSkinnedMesh()
    {
        QFETCH(int, variant);
        Rig r = makeRig();
        Node& body = r.character.nodes[std::size_t(r.body)];
        if (variant == 0)
            body.mesh = -1;
        else if (variant == 1)
            r.character.nodes[std::size_t(r.armature)].children.pop_back(); // Body no longer reachable
        else if (variant == 2)
            body.skin = 7;
        else
            r.character = Character{};
        QVERIFY(!findFirstSkinnedSkeleton(r.character).has_value());
    }

    void lookupByTypeUsesTheGivenMapping()
    {
        const Rig r = makeRig();
        SkeletonLookup lookup(r.character);
        QCOMPARE(lookup.skin(), 0);
        QVERIFY(!lookup.hasMapping());
        BoneMapping mapping;
        mapping.bones.resize(5);
        mapping.bones[0].type = Type::Hips;
        mapping.bones[3].type = Type::UpperArmRight;
        lookup.setMapping(mapping);
        QCOMPARE(lookup.boneOfType(Type::Hips), r.hips);
        QCOMPARE(lookup.boneOfType(Type::UpperArmRight), r.rightArm);
        QCOMPARE(lookup.boneOfType(Type::Head), -1);
    }

    void lookupByTypeMapsLazilyAndCaches()
    {
        const Rig r = makeRig();
        SkeletonLookup lookup(r.character, 0, MappingAlgorithm::Meep);
        QVERIFY(!lookup.hasMapping());
        const int hips = lookup.boneOfType(Type::Hips);
        QVERIFY(lookup.hasMapping());
        const BoneMapping* first = &lookup.mapping();
        QCOMPARE(first->bones.size(), std::size_t(5));
        QCOMPARE(first->algorithm, MappingAlgorithm::Meep);
        // The seed's distance puts 'hips' on 'Hips' (distance 1, the smallest of any pair).
        QCOMPARE(hips, r.hips);
        lookup.boneOfType(Type::Spine);
        QCOMPARE(&lookup.mapping(), first); // not mapped again
        lookup.reset();
        QVERIFY(!lookup.hasMapping());
        QCOMPARE(lookup.boneOfType(Type::Hips), r.hips);
    }

    void lookupWithoutSkins()
    {
        Character c;
        addNode(c, "Lonely", -1);
        SkeletonLookup lookup(c);
        QCOMPARE(lookup.skin(), -1);
        QCOMPARE(lookup.boneOfType(Type::Hips), -1);
        QVERIFY(lookup.mapping().bones.empty());
        const Result<int> joint = lookup.findJoint("Lonely"); // a node, but not a joint
        QVERIFY(!joint.ok());
        QCOMPARE(joint.error().message, std::string("bone 'Lonely' not found"));
    }

    void findJointSearchesTheSkinOnly()
    {
        const Rig r = makeRig();
        const SkeletonLookup lookup(r.character);
        const Result<int> arm = lookup.findJoint("LeftArm");
        QVERIFY(arm.ok());
        QCOMPARE(*arm, r.leftArm);
        const Result<int> armature = lookup.findJoint("Armature"); // a node but not a joint
        QVERIFY(!armature.ok());
        const Result<int> typo = lookup.findJoint("LeftUpLg");
        QVERIFY(!typo.ok());
        QCOMPARE(typo.error().message, std::string("bone 'LeftUpLg' not found, did you mean 'LeftUpLeg'?"));
    }
};

QTEST_GUILESS_MAIN(TestBoneLookup)
#include "test_bone_lookup.moc"
