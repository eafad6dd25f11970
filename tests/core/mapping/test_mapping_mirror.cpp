// Mirror L/R (core/mapping/mapping_mirror.h) on both tiers: every sided bone, fingers and eyes included, swaps to its
// twin and counts as set by hand; centre bones stay; the result still has every bone once.

#include "core/mapping/mapping_mirror.h"

#include <QTest>

using namespace rigscope;

class TestMappingMirror : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void swapsBothTiers();
    void nothingSidedGivesNothing();
};

void TestMappingMirror::swapsBothTiers()
{
    const HumanBone bones[] = {HumanBone::Hips,
                               HumanBone::HandLeft,
                               HumanBone::HandRight,
                               HumanBone::Jaw,
                               HumanBone::EyeLeft,
                               HumanBone::IndexProximalLeft,
                               HumanBone::ThumbDistalRight,
                               HumanBone::LittleIntermediateLeft};
    BoneMapping mapping;
    mapping.bones.resize(std::size(bones) + 1); // the last joint has no bone
    for (std::size_t j = 0; j < std::size(bones); ++j) {
        mapping.bones[j].setHuman(bones[j]);
        mapping.bones[j].confidence = 0.25f + 0.05f * float(j);
    }
    const std::vector<MirroredBone> swapped = mirrorSides(mapping);
    QCOMPARE(swapped.size(), std::size_t(6)); // all but hips and jaw (and the unmapped joint)
    BoneMapping after = mapping;
    for (const MirroredBone& change : swapped) {
        QVERIFY(change.after.setByHand);
        QCOMPARE(change.after.confidence, mapping.bones[std::size_t(change.joint)].confidence);
        after.bones[std::size_t(change.joint)] = change.after;
    }
    QCOMPARE(after.bones[0].human(), std::optional(HumanBone::Hips));
    QCOMPARE(after.bones[1].human(), std::optional(HumanBone::HandRight));
    QCOMPARE(after.bones[2].human(), std::optional(HumanBone::HandLeft));
    QCOMPARE(after.bones[3].human(), std::optional(HumanBone::Jaw));
    QCOMPARE(after.bones[4].human(), std::optional(HumanBone::EyeRight));
    QCOMPARE(after.bones[5].human(), std::optional(HumanBone::IndexProximalRight));
    QCOMPARE(after.bones[6].human(), std::optional(HumanBone::ThumbDistalLeft));
    QCOMPARE(after.bones[7].human(), std::optional(HumanBone::LittleIntermediateRight));
    QCOMPARE(after.bones[8].human(), std::nullopt);
    for (const HumanBone bone : bones)
        QCOMPARE(int(std::count_if(after.bones.begin(), after.bones.end(),
                                   [&](const BoneAssignment& b) { return b.human() == mirrored(bone); })),
                 1);
}

void TestMappingMirror::nothingSidedGivesNothing()
{
    BoneMapping mapping;
    mapping.bones.resize(3);
    mapping.bones[0].setHuman(HumanBone::Spine);
    mapping.bones[1].setHuman(HumanBone::UpperChest);
    QVERIFY(mirrorSides(mapping).empty());
    QVERIFY(mirrorSides(BoneMapping{}).empty());
}

QTEST_GUILESS_MAIN(TestMappingMirror)
#include "test_mapping_mirror.moc"
