// Hand edits carried to a new version of a character by joint name: kept where the joint still exists
// (even at another index), dropped and named where it does not; the mapper's bone with the same type
// loses it; bones not set by hand are not edits.

#include "core/mapping/hand_edit_transfer.h"

#include <QTest>

using namespace rigscope;

namespace {

Character namedSkin(const std::vector<std::string>& names)
{
    Character c;
    Skin skin;
    for (const std::string& name : names) {
        Node node;
        node.name = name;
        c.nodes.push_back(node);
        skin.joints.push_back(int(c.nodes.size()) - 1);
    }
    c.skins.push_back(skin);
    return c;
}

BoneMapping emptyMapping(const Character& c)
{
    BoneMapping mapping;
    mapping.bones.resize(c.skins[0].joints.size());
    return mapping;
}

} // namespace

class TestHandEditTransfer : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void collectsOnlyHandEdits()
    {
        const Character c = namedSkin({"Hips", "Spine", "Chest"});
        BoneMapping mapping = emptyMapping(c);
        mapping.bones[0] = {HumanoidBoneType::Hips, 0.9f, false};
        mapping.bones[2] = {HumanoidBoneType::Spine, 1.0f, true};
        const std::vector<HandEdit> edits = collectHandEdits(c, mapping);
        QCOMPARE(edits.size(), std::size_t(1));
        QCOMPARE(edits[0].joint, std::string("Chest"));
        QVERIFY(edits[0].assignment.type == HumanoidBoneType::Spine);
        // Against the mapper's answer, a bone that differs from it is an edit too (a profile's entry).
        BoneMapping automatic = emptyMapping(c);
        automatic.bones[0] = {HumanoidBoneType::Hips, 0.9f, false};
        automatic.bones[1] = {HumanoidBoneType::Spine, 0.8f, false};
        const std::vector<HandEdit> all = collectHandEdits(c, mapping, &automatic);
        QCOMPARE(all.size(), std::size_t(2));
        QCOMPARE(all[0].joint, std::string("Spine")); // the mapper said spine, the mapping says nothing
        QCOMPARE(all[1].joint, std::string("Chest"));
    }

    void keepsByNameAndDropsTheMissing()
    {
        const Character before = namedSkin({"Hips", "Spine", "Chest", "Tail"});
        BoneMapping old = emptyMapping(before);
        old.bones[2] = {HumanoidBoneType::Spine, 1.0f, true};
        old.bones[3] = {HumanoidBoneType::Neck, 1.0f, true};
        const std::vector<HandEdit> edits = collectHandEdits(before, old);

        // Re-exported: a bone added in front (indices shift), "Tail" renamed to "Tail_01".
        const Character after = namedSkin({"Root", "Hips", "Spine", "Chest", "Tail_01"});
        BoneMapping fresh = emptyMapping(after);
        fresh.bones[1] = {HumanoidBoneType::Hips, 0.9f, false};
        fresh.bones[2] = {HumanoidBoneType::Spine, 0.8f, false}; // the mapper's spine: displaced by the edit
        const HandEditTransfer transfer = applyHandEdits(after, fresh, edits);
        QCOMPARE(transfer.kept, std::vector<std::string>({"Chest"}));
        QCOMPARE(transfer.dropped, std::vector<std::string>({"Tail"}));
        QVERIFY(fresh.bones[3].type == HumanoidBoneType::Spine && fresh.bones[3].setByHand);
        QVERIFY(!fresh.bones[2].type);
        QVERIFY(fresh.bones[1].type == HumanoidBoneType::Hips);
        QVERIFY(!fresh.bones[4].type); // the renamed bone did not inherit the edit
    }

    void clearedTypeIsAnEditToo()
    {
        // The artist cleared a bone's type by hand: after reload it stays cleared.
        const Character c = namedSkin({"Hips", "Prop"});
        BoneMapping old = emptyMapping(c);
        old.bones[1] = {std::nullopt, 0.0f, true};
        BoneMapping fresh = emptyMapping(c);
        fresh.bones[1] = {HumanoidBoneType::Head, 0.4f, false};
        const HandEditTransfer transfer = applyHandEdits(c, fresh, collectHandEdits(c, old));
        QCOMPARE(transfer.kept.size(), std::size_t(1));
        QVERIFY(!fresh.bones[1].type && fresh.bones[1].setByHand);
    }

    void noSkinDropsEverything()
    {
        const Character c = namedSkin({"Hips"});
        BoneMapping old = emptyMapping(c);
        old.bones[0] = {HumanoidBoneType::Hips, 1.0f, true};
        const std::vector<HandEdit> edits = collectHandEdits(c, old);
        Character none;
        BoneMapping empty;
        const HandEditTransfer transfer = applyHandEdits(none, empty, edits);
        QVERIFY(transfer.kept.empty());
        QCOMPARE(transfer.dropped, std::vector<std::string>({"Hips"}));
        QVERIFY(collectHandEdits(none, empty).empty());
    }
};

QTEST_APPLESS_MAIN(TestHandEditTransfer)
#include "test_hand_edit_transfer.moc"
