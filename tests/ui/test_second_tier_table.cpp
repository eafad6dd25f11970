// The second tier in the mapping table: the type combo offers the seed's 21 exactly as before, then the 34
// second-tier bones after a separator; assigning index-proximal-left by hand is one undoable edit that the table,
// the collapsible second-tier coverage and the findings all show; a second-tier bone moved to another joint
// leaves the first one (undo gives it back).

#include "tests/ui/ui_test_rig.h"
#include "ui/delegates/bone_type_delegate.h"
#include "ui/document/character_document.h"
#include "ui/models/bone_mapping_model.h"
#include "ui/models/findings_model.h"
#include "ui/models/mapping_review.h"
#include "ui/panels/bone_mapping_panel.h"
#include "ui/widgets/second_tier_coverage.h"

#include <QAbstractItemModelTester>
#include <QComboBox>
#include <QLabel>
#include <QStyleOptionViewItem>
#include <QTest>
#include <QToolButton>
#include <QUndoStack>

#include <memory>

using namespace rigscope;
using namespace rigscope::ui;

namespace {

constexpr int kIndexBase = 12;   // joint of the first finger bone added below hand_l
constexpr int kIndexMiddle = 13; // its child

// The UI test rig with a two-bone index finger under hand_l (node 9).
Character rigWithFinger()
{
    Character c = test::makeUiTestRig();
    for (const auto& [name, parent, x] : {std::tuple{"index_01_l", 9, 0.08f}, std::tuple{"index_02_l", -1, 0.03f}}) {
        Node node;
        node.name = name;
        node.parent = parent < 0 ? int(c.nodes.size()) - 1 : parent;
        node.rest.translation = glm::vec3(x, 0.0f, 0.0f);
        c.nodes.push_back(node);
        c.nodes[std::size_t(node.parent)].children.push_back(int(c.nodes.size()) - 1);
        c.skins[0].joints.push_back(int(c.nodes.size()) - 1);
        c.skins[0].inverseBindMatrices.emplace_back(1.0f);
    }
    return c;
}

QString findingsText(const FindingsModel& findings)
{
    QStringList lines;
    for (int row = 0; row < findings.rowCount(); ++row)
        lines << findings.index(row).data().toString();
    return lines.join(QLatin1Char('\n'));
}

} // namespace

class TestSecondTierTable : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void comboOffersBothTiers();
    void assigningAFingerIsOneUndoableEdit();
    void movingAFingerDisplacesTheOtherJoint();
};

void TestSecondTierTable::comboOffersBothTiers()
{
    CharacterDocument document;
    document.setCharacter(rigWithFinger(), QStringLiteral("rig.glb"));
    MappingReview review(document);
    BoneMappingModel model(document, review);
    BoneTypeDelegate delegate(document);
    QWidget parent;
    std::unique_ptr<QWidget> editor(delegate.createEditor(
        &parent, QStyleOptionViewItem(), model.indexOfJoint(kIndexBase, BoneMappingModel::TypeColumn)));
    auto* combo = qobject_cast<QComboBox*>(editor.get());
    QVERIFY(combo);
    QCOMPARE(combo->count(), 1 + kHumanoidBoneTypeCount + 1 + kSecondTierBoneCount); // none, 21, separator, 34
    QCOMPARE(combo->itemData(0).toInt(), -1);
    // The seed's 21, in their order, with their indices (other bones' types say "taken by").
    for (HumanoidBoneType type : allHumanoidBoneTypes()) {
        const int item = 1 + toIndex(type);
        QCOMPARE(combo->itemData(item).toInt(), toIndex(type));
        QVERIFY(combo->itemText(item).startsWith(QString::fromLatin1(toString(type).data())));
    }
    QVERIFY(!combo->itemData(1 + kHumanoidBoneTypeCount).isValid()); // the separator
    const int first = 2 + kHumanoidBoneTypeCount;
    QCOMPARE(combo->itemText(first), QStringLiteral("upper-chest"));
    QCOMPARE(combo->itemData(first).toInt(), toIndex(HumanBone::UpperChest));
    QCOMPARE(combo->itemText(combo->count() - 1), QStringLiteral("little-distal-right"));
}

void TestSecondTierTable::assigningAFingerIsOneUndoableEdit()
{
    CharacterDocument document;
    document.setCharacter(rigWithFinger(), QStringLiteral("rig.glb"));
    BoneMappingPanel panel(document);
    BoneMappingModel& model = *panel.model();
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    SecondTierCoverage& coverage = *panel.secondTierCoverage();
    QVERIFY(!coverage.isExpanded()); // collapsed until asked for
    QVERIFY(!coverage.details()->isVisibleTo(&panel));
    coverage.toggle()->click();
    QVERIFY(coverage.isExpanded());
    QVERIFY(coverage.details()->isVisibleTo(&panel));
    const QString before = coverage.details()->text();
    QVERIFY2(before.contains(QLatin1String("index-proximal-left: missing")), qPrintable(before));
    QVERIFY(!findingsText(*panel.findingsModel()).contains(QLatin1String("second tier: 1 of 34 mapped")));

    const QModelIndex type = model.indexOfJoint(kIndexBase, BoneMappingModel::TypeColumn);
    QVERIFY(model.setData(type, toIndex(HumanBone::IndexProximalLeft)));
    QCOMPARE(document.undoStack()->count(), 1);
    const BoneAssignment& bone = document.mapping().bones[std::size_t(kIndexBase)];
    QCOMPARE(bone.human(), std::optional(HumanBone::IndexProximalLeft));
    QVERIFY(!bone.type); // a second-tier bone, not one of the 21
    QVERIFY(bone.setByHand);
    QCOMPARE(type.data().toString(), QStringLiteral("index-proximal-left"));
    QCOMPARE(type.data(Qt::EditRole).toInt(), toIndex(HumanBone::IndexProximalLeft));
    QCOMPARE(type.data(BoneMappingModel::TypeRole).toInt(), toIndex(HumanBone::IndexProximalLeft));
    QVERIFY2(coverage.details()->text().contains(QLatin1String("index-proximal-left: index_01_l")),
             qPrintable(coverage.details()->text()));
    QVERIFY(findingsText(*panel.findingsModel()).contains(QLatin1String("second tier: 1 of 34 mapped")));
    QCOMPARE(document.undoStack()->undoText(), QStringLiteral("Set index_01_l to index-proximal-left"));

    // The same pick again is no new step; undo gives the table and the coverage back.
    QVERIFY(model.setData(type, toIndex(HumanBone::IndexProximalLeft)));
    QCOMPARE(document.undoStack()->count(), 1);
    document.undoStack()->undo();
    QCOMPARE(document.mapping().bones[std::size_t(kIndexBase)].human(), std::optional<HumanBone>());
    QCOMPARE(coverage.details()->text(), before);
    QVERIFY(!findingsText(*panel.findingsModel()).contains(QLatin1String("second tier: 1 of 34 mapped")));
}

void TestSecondTierTable::movingAFingerDisplacesTheOtherJoint()
{
    CharacterDocument document;
    document.setCharacter(rigWithFinger(), QStringLiteral("rig.glb"));
    MappingReview review(document);
    BoneMappingModel model(document, review);
    QVERIFY(model.setData(model.indexOfJoint(kIndexBase, BoneMappingModel::TypeColumn),
                          toIndex(HumanBone::IndexProximalLeft)));
    QVERIFY(model.setData(model.indexOfJoint(kIndexMiddle, BoneMappingModel::TypeColumn),
                          toIndex(HumanBone::IndexProximalLeft)));
    QCOMPARE(document.undoStack()->count(), 2);
    QCOMPARE(document.mapping().jointOf(HumanBone::IndexProximalLeft), kIndexMiddle);
    QCOMPARE(document.mapping().bones[std::size_t(kIndexBase)].human(), std::optional<HumanBone>());
    QVERIFY(document.undoStack()->undoText().startsWith(QLatin1String("Move index-proximal-left from index_01_l")));
    document.undoStack()->undo();
    QCOMPARE(document.mapping().jointOf(HumanBone::IndexProximalLeft), kIndexBase);
}

QTEST_MAIN(TestSecondTierTable)
#include "test_second_tier_table.moc"
