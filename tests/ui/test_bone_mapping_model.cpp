// BoneMappingModel / FindingsModel / ClipListModel / OptimizeStatsModel under QAbstractItemModelTester:
// the joint tree skips non-joint nodes, the type column edits through undo commands, bad edits are refused.

#include "tests/support/test_support.h"
#include "tests/ui/ui_test_rig.h"
#include "ui/document/character_document.h"
#include "ui/models/bone_mapping_model.h"
#include "ui/models/clip_list_model.h"
#include "ui/models/findings_model.h"
#include "ui/models/mapping_review.h"
#include "ui/models/optimize_stats_model.h"

#include <QAbstractItemModelTester>
#include <QSignalSpy>
#include <QtTest>

using namespace rigscope;
using namespace rigscope::ui;

class TestBoneMappingModel : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void emptyDocument();
    void treeFollowsJointHierarchy();
    void columnsShowTheMapping();
    void setDataPushesAnUndoCommand();
    void setDataRefusesBadEdits_data();
    void setDataRefusesBadEdits();
    void modelsSurviveCharacterReplacement();
    void findingsModel();
    void clipListModel();
    void optimizeStatsModel();
};

void TestBoneMappingModel::emptyDocument()
{
    CharacterDocument document;
    MappingReview review(document);
    BoneMappingModel model(document, review);
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QCOMPARE(model.rowCount(), 0);
    QVERIFY(!model.index(0, 0).isValid());
    QVERIFY(!model.indexOfJoint(0).isValid());
    QCOMPARE(BoneMappingModel::jointOfIndex(QModelIndex()), -1);
}

void TestBoneMappingModel::treeFollowsJointHierarchy()
{
    CharacterDocument document;
    MappingReview review(document);
    BoneMappingModel model(document, review);
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    document.setCharacter(test::makeUiTestRig(), QStringLiteral("rig.glb"));

    // "Armature" is not a joint: the pelvis is the only root.
    QCOMPARE(model.rowCount(), 1);
    const QModelIndex pelvis = model.index(0, 0);
    QCOMPARE(pelvis.data().toString(), QStringLiteral("pelvis"));
    QCOMPARE(BoneMappingModel::jointOfIndex(pelvis), 0);
    // pelvis -> spine_01, thigh_l (skin order)
    QCOMPARE(model.rowCount(pelvis), 2);
    QCOMPARE(model.index(0, 0, pelvis).data().toString(), QStringLiteral("spine_01"));
    QCOMPARE(model.index(1, 0, pelvis).data().toString(), QStringLiteral("thigh_l"));
    // spine_02 has neck_01 and clavicle_l
    const QModelIndex spine02 = model.indexOfJoint(2);
    QCOMPARE(spine02.data().toString(), QStringLiteral("spine_02"));
    QCOMPARE(model.rowCount(spine02), 2);
    QCOMPARE(model.parent(spine02), model.indexOfJoint(1));
    // Every joint is reachable and indexOfJoint agrees with index/parent.
    for (int joint = 0; joint < document.jointCount(); ++joint) {
        const QModelIndex index = model.indexOfJoint(joint, BoneMappingModel::TypeColumn);
        QVERIFY(index.isValid());
        QCOMPARE(model.index(index.row(), index.column(), model.parent(index)), index);
        QCOMPARE(index.data(BoneMappingModel::JointRole).toInt(), joint);
    }
    QVERIFY(!model.indexOfJoint(document.jointCount()).isValid());
    QVERIFY(!model.indexOfJoint(0, BoneMappingModel::ColumnCount).isValid());
    // Only the first column has children.
    QCOMPARE(model.rowCount(model.index(0, 1)), 0);
}

void TestBoneMappingModel::columnsShowTheMapping()
{
    CharacterDocument document;
    document.setCharacter(test::makeUiTestRig(), QStringLiteral("rig.glb"));
    MappingReview review(document);
    BoneMappingModel model(document, review);
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    for (int joint = 0; joint < document.jointCount(); ++joint) {
        const BoneAssignment& bone = document.mapping().bones[std::size_t(joint)];
        const QModelIndex type = model.indexOfJoint(joint, BoneMappingModel::TypeColumn);
        const QString expected = bone.type ? QString::fromLatin1(toString(*bone.type).data()) : QStringLiteral("none");
        QCOMPARE(type.data().toString(), expected);
        QCOMPARE(type.data(Qt::EditRole).toInt(), bone.type ? toIndex(*bone.type) : -1);
        QCOMPARE(type.data(BoneMappingModel::ConfidenceRole).toFloat(), bone.confidence);
        const QModelIndex byHand = model.indexOfJoint(joint, BoneMappingModel::ByHandColumn);
        QCOMPARE(byHand.data().toString(), QString());
        QVERIFY(!byHand.data(BoneMappingModel::ByHandRole).toBool());
        // Not a checkbox: it cannot be toggled, so it must not look like one.
        QVERIFY(!byHand.data(Qt::CheckStateRole).isValid());
        QVERIFY(!(model.flags(byHand) & Qt::ItemIsUserCheckable));
        QVERIFY(model.flags(type) & Qt::ItemIsEditable);
        QVERIFY(!(model.flags(model.indexOfJoint(joint)) & Qt::ItemIsEditable));
    }
    QCOMPARE(model.headerData(BoneMappingModel::TypeColumn, Qt::Horizontal).toString(), QStringLiteral("Type"));
}

void TestBoneMappingModel::setDataPushesAnUndoCommand()
{
    CharacterDocument document;
    document.setCharacter(test::makeUiTestRig(), QStringLiteral("rig.glb"));
    MappingReview review(document);
    BoneMappingModel model(document, review);
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QSignalSpy changed(&model, &QAbstractItemModel::dataChanged);

    const int joint = 9; // thigh_l
    const QModelIndex type = model.indexOfJoint(joint, BoneMappingModel::TypeColumn);
    const BoneAssignment before = document.mapping().bones[joint];
    QVERIFY(model.setData(type, toIndex(HumanoidBoneType::ShinRight)));
    QCOMPARE(document.undoStack()->count(), 1);
    QVERIFY(document.isDirty());
    QCOMPARE(type.data().toString(), QStringLiteral("shin-right"));
    QCOMPARE(model.indexOfJoint(joint, BoneMappingModel::ByHandColumn).data().toString(), QStringLiteral("hand"));
    QVERIFY(model.indexOfJoint(joint, BoneMappingModel::ByHandColumn).data(BoneMappingModel::ByHandRole).toBool());
    QVERIFY(changed.count() >= 1);

    // The same value again is not a new undo step.
    QVERIFY(model.setData(type, toIndex(HumanoidBoneType::ShinRight)));
    QCOMPARE(document.undoStack()->count(), 1);

    document.undoStack()->undo();
    QCOMPARE(document.mapping().bones[joint].type, before.type);
    QCOMPARE(document.mapping().bones[joint].setByHand, before.setByHand);
    QVERIFY(!document.isDirty());

    // -1 clears the type.
    QVERIFY(model.setData(type, -1));
    QCOMPARE(type.data().toString(), QStringLiteral("none"));
    QCOMPARE(type.data(Qt::EditRole).toInt(), -1);
}

void TestBoneMappingModel::setDataRefusesBadEdits_data()
{
    QTest::addColumn<int>("column");
    QTest::addColumn<int>("role");
    QTest::addColumn<QVariant>("value");
    QTest::newRow("name column") << int(BoneMappingModel::NameColumn) << int(Qt::EditRole) << QVariant(0);
    QTest::newRow("confidence column") << int(BoneMappingModel::ConfidenceColumn) << int(Qt::EditRole) << QVariant(0);
    QTest::newRow("display role") << int(BoneMappingModel::TypeColumn) << int(Qt::DisplayRole) << QVariant(0);
    QTest::newRow("below -1") << int(BoneMappingModel::TypeColumn) << int(Qt::EditRole) << QVariant(-2);
    QTest::newRow("past the last type") << int(BoneMappingModel::TypeColumn) << int(Qt::EditRole)
                                        << QVariant(kHumanBoneCount);
    QTest::newRow("not a number") << int(BoneMappingModel::TypeColumn) << int(Qt::EditRole)
                                  << QVariant(QStringLiteral("hips"));
    QTest::newRow("null") << int(BoneMappingModel::TypeColumn) << int(Qt::EditRole) << QVariant();
}

void TestBoneMappingModel::setDataRefusesBadEdits()
{
    QFETCH(int, column);
    QFETCH(int, role);
    QFETCH(QVariant, value);
    CharacterDocument document;
    document.setCharacter(test::makeUiTestRig(), QStringLiteral("rig.glb"));
    MappingReview review(document);
    BoneMappingModel model(document, review);
    const BoneMapping before = document.mapping();
    QVERIFY(!model.setData(model.indexOfJoint(3, column), value, role));
    QVERIFY(!model.setData(QModelIndex(), 0, Qt::EditRole)); // invalid index
    QCOMPARE(document.undoStack()->count(), 0);
    for (std::size_t i = 0; i < before.bones.size(); ++i)
        QCOMPARE(document.mapping().bones[i].type, before.bones[i].type);
}

void TestBoneMappingModel::modelsSurviveCharacterReplacement()
{
    CharacterDocument document;
    MappingReview review(document);
    BoneMappingModel model(document, review);
    FindingsModel findings(document, review);
    ClipListModel clips(document);
    QAbstractItemModelTester t1(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QAbstractItemModelTester t2(&findings, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QAbstractItemModelTester t3(&clips, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QSignalSpy reset(&model, &QAbstractItemModel::modelReset);
    document.setCharacter(test::makeUiTestRig(), QStringLiteral("a.glb"));
    Character noSkin;
    noSkin.nodes.push_back(Node{});
    document.setCharacter(noSkin, QStringLiteral("b.glb"));
    QCOMPARE(reset.count(), 2);
    QCOMPARE(model.rowCount(), 0);
    QCOMPARE(clips.rowCount(), 0);
    document.setCharacter(test::makeUiTestRig(), QStringLiteral("c.glb"));
    QCOMPARE(model.rowCount(), 1);
    QCOMPARE(clips.rowCount(), 1);
}

void TestBoneMappingModel::findingsModel()
{
    CharacterDocument document;
    MappingReview review(document);
    FindingsModel model(document, review);
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QCOMPARE(model.rowCount(), 0);
    document.setCharacter(test::makeUiTestRig(), QStringLiteral("rig.glb"));
    const auto& findings = document.mapping().findings;
    // The mapper's findings, then the second tier's coverage (the rig breaks no rule: no violation lines).
    QCOMPARE(model.rowCount(), int(findings.size()) + 1);
    // The rig has one arm and one leg: the mapper must say something is missing.
    QVERIFY(!findings.empty());
    for (int row = 0; row + 1 < model.rowCount(); ++row)
        QCOMPARE(model.index(row).data().toString(), QString::fromStdString(findings[std::size_t(row)]));
    QCOMPARE(model.index(model.rowCount() - 1).data().toString(),
             QStringLiteral("second tier: none mapped (fingers, eyes, jaw, upper chest)"));
    QVERIFY(!model.index(model.rowCount()).data().isValid());
}

void TestBoneMappingModel::clipListModel()
{
    CharacterDocument document;
    ClipListModel model(document);
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    document.setCharacter(test::makeUiTestRig(), QStringLiteral("rig.glb"));
    QCOMPARE(model.rowCount(), 1);
    QCOMPARE(model.index(0, ClipListModel::NameColumn).data().toString(), QStringLiteral("bend"));
    QCOMPARE(model.index(0, ClipListModel::DurationColumn).data().toString(), QStringLiteral("1.00"));
    QCOMPARE(model.index(0, ClipListModel::ChannelsColumn).data().toInt(), 1);
    QCOMPARE(model.index(0, ClipListModel::KeysColumn).data().toInt(), 2);
}

void TestBoneMappingModel::optimizeStatsModel()
{
    OptimizeStatsModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    FileStats stats;
    ClipStats clip;
    clip.name = "walk";
    TrackStats track;
    track.node = 3;
    track.nodeName = "spine";
    track.path = AnimationPath::Rotation;
    track.keysBefore = 10;
    track.keysAfter = 4;
    track.fileKeysAfter = 4;
    track.removedConstant = 6;
    track.bytesBefore = 200;
    track.bytesAfter = 80;
    clip.tracks = {track, track};
    clip.tracks[1].nodeName.clear();
    clip.tracks[1].fileKeysAfter = 10; // the file keeps the source's keys (a shared time array is cheaper)
    for (const TrackStats& t : clip.tracks)
        clip.totals.add(t);
    stats.clips = {clip, ClipStats{}};
    stats.totals.add(clip.totals);
    model.setStats(stats);
    QCOMPARE(model.rowCount(), 2);
    const QModelIndex walk = model.index(0, 0);
    QCOMPARE(walk.data().toString(), QStringLiteral("walk"));
    QCOMPARE(model.rowCount(walk), 2);
    QCOMPARE(model.index(0, OptimizeStatsModel::KeysBeforeColumn).data().toULongLong(), 20ull);
    QCOMPARE(model.index(0, OptimizeStatsModel::SavedColumn).data().toString(), QStringLiteral("60.0"));
    const QModelIndex first = model.index(0, OptimizeStatsModel::NameColumn, walk);
    QCOMPARE(first.data().toString(), QStringLiteral("spine"));
    QCOMPARE(model.index(1, OptimizeStatsModel::NameColumn, walk).data().toString(), QStringLiteral("node 3"));
    QCOMPARE(model.index(0, OptimizeStatsModel::PathColumn, walk).data().toString(), QStringLiteral("rotation"));
    // Keys in the file are shown where they differ from the rule's result, on the track and on the clip.
    QCOMPARE(model.index(0, OptimizeStatsModel::KeysAfterColumn, walk).data().toULongLong(), 4ull);
    QCOMPARE(model.index(0, OptimizeStatsModel::FileKeysAfterColumn, walk).data().toString(), QString());
    QCOMPARE(model.index(1, OptimizeStatsModel::KeysAfterColumn, walk).data().toULongLong(), 4ull);
    QCOMPARE(model.index(1, OptimizeStatsModel::FileKeysAfterColumn, walk).data().toULongLong(), 10ull);
    QCOMPARE(model.index(0, OptimizeStatsModel::KeysAfterColumn).data().toULongLong(), 8ull);
    QCOMPARE(model.index(0, OptimizeStatsModel::FileKeysAfterColumn).data().toULongLong(), 14ull);
    QCOMPARE(model.parent(first), walk);
    QCOMPARE(model.rowCount(first), 0);
    QCOMPARE(model.rowCount(model.index(1, 0)), 0);
    model.setStats({});
    QCOMPARE(model.rowCount(), 0);
}

QTEST_MAIN(TestBoneMappingModel)
#include "test_bone_mapping_model.moc"
