// The mapping workbench: conflicts shown before and named after an edit, findings recomputed after every
// edit (never stale), rule violations on absurd edits, import warnings in the findings, Revert to Auto and
// Mirror as undoable commands, the filter proxy keeping tree parents, the body diagram's clicks, the seed
// mapper's banner and namespace-free names. Models are wrapped in QAbstractItemModelTester.

#include "tests/support/test_support.h"
#include "tests/ui/ui_test_rig.h"
#include "ui/commands/assign_bone_type.h"
#include "ui/commands/mirror_bone_mapping.h"
#include "ui/commands/remap_bones.h"
#include "ui/commands/revert_bone_to_auto.h"
#include "ui/delegates/bone_type_delegate.h"
#include "ui/document/character_document.h"
#include "ui/models/bone_filter_model.h"
#include "ui/models/bone_mapping_model.h"
#include "ui/models/findings_model.h"
#include "ui/models/mapping_review.h"
#include "ui/panels/bone_mapping_panel.h"
#include "ui/widgets/body_diagram.h"

#include <QAbstractItemModelTester>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QRegularExpression>
#include <QTest>
#include <QTreeView>

#include <memory>

using namespace rigscope;
using namespace rigscope::ui;
using T = HumanoidBoneType;

namespace {

// A whole humanoid in the Unreal mannequin's naming (both sides, toes), Y up, facing +Z (so its left is
// +X), without a mesh: the smart mapper maps all 21 types on it. Node 0 is an unskinned "Armature"; joint
// j is node j + 1.
Character makeFullRig()
{
    const test::RigNodeSpec specs[] = {
        {"Armature", -1, {0, 0, 0}},
        {"pelvis", 0, {0, 1.0f, 0}},           // j0
        {"spine_01", 1, {0, 0.1f, 0}},         // j1
        {"spine_02", 2, {0, 0.15f, 0}},        // j2
        {"spine_03", 3, {0, 0.15f, 0}},        // j3
        {"neck_01", 4, {0, 0.2f, 0}},          // j4
        {"head", 5, {0, 0.1f, 0}},             // j5
        {"clavicle_l", 4, {0.05f, 0.15f, 0}},  // j6
        {"upperarm_l", 7, {0.15f, 0, 0}},      // j7
        {"lowerarm_l", 8, {0.28f, 0, 0}},      // j8
        {"hand_l", 9, {0.25f, 0, 0}},          // j9
        {"clavicle_r", 4, {-0.05f, 0.15f, 0}}, // j10
        {"upperarm_r", 11, {-0.15f, 0, 0}},    // j11
        {"lowerarm_r", 12, {-0.28f, 0, 0}},    // j12
        {"hand_r", 13, {-0.25f, 0, 0}},        // j13
        {"thigh_l", 1, {0.1f, -0.05f, 0}},     // j14
        {"calf_l", 15, {0, -0.45f, 0}},        // j15
        {"foot_l", 16, {0, -0.45f, 0}},        // j16
        {"ball_l", 17, {0, -0.08f, 0.12f}},    // j17
        {"thigh_r", 1, {-0.1f, -0.05f, 0}},    // j18
        {"calf_r", 19, {0, -0.45f, 0}},        // j19
        {"foot_r", 20, {0, -0.45f, 0}},        // j20
        {"ball_r", 21, {0, -0.08f, 0.12f}},    // j21
    };
    Character c;
    c.sourcePath = "full_rig.glb";
    test::addRigNodes(c, specs);
    c.sceneRoots = {0};
    Skin skin;
    for (int node = 1; node < int(c.nodes.size()); ++node) {
        skin.joints.push_back(node);
        skin.inverseBindMatrices.emplace_back(1.0f);
    }
    c.skins.push_back(skin);
    return c;
}

constexpr int kPelvis = 0, kHand = 9, kThigh = 14, kCalf = 15, kFoot = 16;

QStringList rows(const QAbstractItemModel& model)
{
    QStringList lines;
    for (int row = 0; row < model.rowCount(); ++row)
        lines << model.index(row, 0).data().toString();
    return lines;
}

// Joint names shown by a (proxy) tree model, depth first.
QStringList visibleJoints(const QAbstractItemModel& model, const QModelIndex& parent = {})
{
    QStringList names;
    for (int row = 0; row < model.rowCount(parent); ++row) {
        const QModelIndex index = model.index(row, 0, parent);
        names << index.data().toString();
        names << visibleJoints(model, index);
    }
    return names;
}

struct Workbench {
    CharacterDocument document;
    MappingReview review{document};
    BoneMappingModel model{document, review};
    FindingsModel findings{document, review};
    QAbstractItemModelTester modelTester{&model, QAbstractItemModelTester::FailureReportingMode::QtTest};
    QAbstractItemModelTester findingsTester{&findings, QAbstractItemModelTester::FailureReportingMode::QtTest};

    explicit Workbench(Character character = makeFullRig())
    {
        document.setCharacter(std::move(character), QStringLiteral("rig.glb"));
    }
    std::optional<T> typeOf(int joint) const { return document.mapping().bones[std::size_t(joint)].type; }
};

} // namespace

class TestMappingWorkbench : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void rigIsMappedAsExpected();
    void takenTypesAreMarkedInTheCombo();
    void conflictUndoTextNamesBothBones();
    void staleFindingsAreRecomputed();
    void absurdEditIsFlagged();
    void importWarningsAreFindings();
    void revertToAutoUndoRedo();
    void revertToAutoRespectsHandEdits();
    void mirrorIsOneUndoStep();
    void mirrorOfNothingIsNoStep();
    void filterKeepsTreeParents();
    void filterByStatus();
    void namespacesHiddenByDefault_data();
    void namespacesHiddenByDefault();
    void namespaceToggle();
    void bodyDiagramClickSelects();
    void bodyDiagramOffersCandidatesForAMissingType();
    void bodyDiagramStatus();
    void seedMapperBanner();
    void panelContextEditsAreUndoable();
    void boneColumnGetsTheRoom();
};

void TestMappingWorkbench::rigIsMappedAsExpected()
{
    // The tests below rely on the smart mapper's answer on the rig; say so if it changes.
    Workbench w;
    QCOMPARE(w.typeOf(kPelvis), std::optional(T::Hips));
    QCOMPARE(w.typeOf(kHand), std::optional(T::HandLeft));
    QCOMPARE(w.typeOf(kThigh), std::optional(T::ThighLeft));
    QCOMPARE(w.typeOf(kCalf), std::optional(T::ShinLeft));
    QCOMPARE(w.typeOf(kFoot), std::optional(T::FootLeft));
    QVERIFY(w.review.violations().empty());
}

void TestMappingWorkbench::takenTypesAreMarkedInTheCombo()
{
    Workbench w;
    const BoneTypeDelegate delegate(w.document);
    QCOMPARE(delegate.itemText(toIndex(T::FootLeft), kCalf), QStringLiteral("foot-left — taken by foot_l"));
    QCOMPARE(delegate.itemText(toIndex(T::FootLeft), kFoot), QStringLiteral("foot-left")); // its own type
    w.document.setAssignment(13, BoneAssignment{});                                        // hand_r gives hand-right up
    QCOMPARE(delegate.itemText(toIndex(T::HandRight), kCalf), QStringLiteral("hand-right"));
    QCOMPARE(delegate.itemText(-1, kCalf), QStringLiteral("none"));
}

void TestMappingWorkbench::conflictUndoTextNamesBothBones()
{
    Workbench w;
    QVERIFY(w.model.setData(w.model.indexOfJoint(kCalf, BoneMappingModel::TypeColumn), toIndex(T::FootLeft)));
    QCOMPARE(w.document.undoStack()->count(), 1);
    QCOMPARE(w.document.undoStack()->undoText(), QStringLiteral("Move foot-left from foot_l to calf_l"));
    QCOMPARE(w.typeOf(kCalf), std::optional(T::FootLeft));
    QCOMPARE(w.typeOf(kFoot), std::nullopt);
    w.document.undoStack()->undo();
    QCOMPARE(w.typeOf(kCalf), std::optional(T::ShinLeft));
    QCOMPARE(w.typeOf(kFoot), std::optional(T::FootLeft));
    // A free type names one bone.
    QVERIFY(w.model.setData(w.model.indexOfJoint(kFoot, BoneMappingModel::TypeColumn), -1));
    QCOMPARE(w.document.undoStack()->undoText(), QStringLiteral("Set foot_l to none"));
}

void TestMappingWorkbench::staleFindingsAreRecomputed()
{
    Workbench w;
    auto missingLine = [&w] {
        for (const QString& line : rows(w.findings))
            if (line.startsWith(QLatin1String("missing types:")))
                return line;
        return QString();
    };
    QVERIFY(!missingLine().contains(QLatin1String("foot-left")));
    w.document.undoStack()->push(new AssignBoneType(w.document, kFoot, std::nullopt));
    QVERIFY(missingLine().contains(QLatin1String(" foot-left")));
    // Giving the type back removes it from the list at once: no stale "missing foot-left".
    w.document.undoStack()->push(new AssignBoneType(w.document, kFoot, T::FootLeft));
    QVERIFY(!missingLine().contains(QLatin1String("foot-left")));
    w.document.undoStack()->undo();
    QVERIFY(missingLine().contains(QLatin1String(" foot-left")));
    w.document.undoStack()->undo();
    QVERIFY(!missingLine().contains(QLatin1String("foot-left")));
    // The mapper's findings and the second tier's coverage line, nothing stale.
    QCOMPARE(rows(w.findings).size(), int(w.document.mapping().findings.size()) + 1);
    QVERIFY(rows(w.findings).back().startsWith(QLatin1String("second tier: ")));
}

void TestMappingWorkbench::absurdEditIsFlagged()
{
    Workbench w;
    QVERIFY(!w.model.indexOfJoint(kHand).data(BoneMappingModel::ViolationRole).toBool());
    w.document.undoStack()->push(new AssignBoneType(w.document, kHand, T::ThighRight));
    QVERIFY(w.model.indexOfJoint(kHand).data(BoneMappingModel::ViolationRole).toBool());
    QVERIFY(w.model.indexOfJoint(kHand)
                .data(Qt::ToolTipRole)
                .toString()
                .contains(QLatin1String("side: 'hand_l' is named left but mapped to thigh-right")));
    QVERIFY(!w.model.indexOfJoint(kHand).data(Qt::DecorationRole).isNull());
    bool listed = false;
    for (int row = 0; row < w.findings.rowCount(); ++row) {
        const QModelIndex index = w.findings.index(row);
        if (index.data().toString() == QLatin1String("side: 'hand_l' is named left but mapped to thigh-right")) {
            listed = true;
            QCOMPARE(index.data(FindingsModel::KindRole).toInt(), int(FindingsModel::Kind::Violation));
        }
    }
    QVERIFY(listed);
    w.document.undoStack()->undo();
    QVERIFY(w.review.violations().empty());
    QVERIFY(!w.model.indexOfJoint(kHand).data(BoneMappingModel::ViolationRole).toBool());
}

void TestMappingWorkbench::importWarningsAreFindings()
{
    Character rig = test::makeUiTestRig(); // one arm and one leg: the mapper has notes to show too
    rig.warnings = {"meshes[0].primitives[0]: 12 vertices had weights not summing to 1; renormalised"};
    Workbench w(rig);
    QVERIFY(w.findings.rowCount() >= 2);
    const QModelIndex first = w.findings.index(0);
    QCOMPARE(first.data().toString(),
             QStringLiteral("import: meshes[0].primitives[0]: 12 vertices had weights not summing to 1; renormalised"));
    QCOMPARE(first.data(FindingsModel::KindRole).toInt(), int(FindingsModel::Kind::ImportWarning));
    QVERIFY(!first.data(Qt::DecorationRole).isNull());
    QCOMPARE(w.findings.index(1).data(FindingsModel::KindRole).toInt(), int(FindingsModel::Kind::Note));
}

void TestMappingWorkbench::revertToAutoUndoRedo()
{
    Workbench w;
    QUndoStack& stack = *w.document.undoStack();
    stack.push(new AssignBoneType(w.document, kFoot, T::ToeLeft));
    QVERIFY(w.document.mapping().bones[kFoot].setByHand);
    auto* revert = new RevertBoneToAuto(w.document, kFoot);
    QCOMPARE(revert->text(), QStringLiteral("Revert foot_l to auto (foot-left)"));
    stack.push(revert);
    QCOMPARE(w.typeOf(kFoot), std::optional(T::FootLeft));
    QVERIFY(!w.document.mapping().bones[kFoot].setByHand);
    QCOMPARE(w.model.indexOfJoint(kFoot, BoneMappingModel::ByHandColumn).data().toString(), QString());
    QCOMPARE(w.model.indexOfJoint(kFoot, BoneMappingModel::ConfidenceColumn).data().toString(),
             QString::number(double(w.document.mapping().bones[kFoot].confidence), 'f', 2));
    stack.undo();
    QCOMPARE(w.model.indexOfJoint(kFoot, BoneMappingModel::ConfidenceColumn).data().toString(), QStringLiteral("hand"));
    stack.redo();
    stack.undo();
    QCOMPARE(w.typeOf(kFoot), std::optional(T::ToeLeft));
    QVERIFY(w.document.mapping().bones[kFoot].setByHand);
    stack.redo();
    QCOMPARE(w.typeOf(kFoot), std::optional(T::FootLeft));
    QCOMPARE(stack.count(), 2);
}

void TestMappingWorkbench::revertToAutoRespectsHandEdits()
{
    Workbench w;
    QUndoStack& stack = *w.document.undoStack();
    stack.push(new AssignBoneType(w.document, kCalf, T::FootLeft)); // foot_l loses foot-left
    // foot-left is now the artist's choice for calf_l: reverting foot_l does not take it away.
    auto* foot = new RevertBoneToAuto(w.document, kFoot);
    QCOMPARE(foot->displacedJoint(), -1);
    stack.push(foot);
    QCOMPARE(w.typeOf(kFoot), std::nullopt);
    QCOMPARE(w.typeOf(kCalf), std::optional(T::FootLeft));
    // Reverting calf_l gives it the mapper's shin-left back; then foot_l can take foot-left again.
    stack.push(new RevertBoneToAuto(w.document, kCalf));
    QCOMPARE(w.typeOf(kCalf), std::optional(T::ShinLeft));
    stack.push(new RevertBoneToAuto(w.document, kFoot));
    QCOMPARE(w.typeOf(kFoot), std::optional(T::FootLeft));
    // A mapper's bone holding the type is displaced, and gets it back on undo.
    stack.push(new AssignBoneType(w.document, kThigh, std::nullopt));
    w.document.setAssignment(kCalf, BoneAssignment{T::ThighLeft, 0.8f, false}); // as a mapper would
    w.document.setAssignment(kThigh, BoneAssignment{T::ShinLeft, 1.0f, true});
    auto* thigh = new RevertBoneToAuto(w.document, kThigh);
    QCOMPARE(thigh->displacedJoint(), kCalf);
    stack.push(thigh);
    QCOMPARE(w.typeOf(kThigh), std::optional(T::ThighLeft));
    QCOMPARE(w.typeOf(kCalf), std::nullopt);
    stack.undo();
    QCOMPARE(w.typeOf(kCalf), std::optional(T::ThighLeft));
    QCOMPARE(w.typeOf(kThigh), std::optional(T::ShinLeft));
}

void TestMappingWorkbench::mirrorIsOneUndoStep()
{
    Workbench w;
    const BoneMapping before = w.document.mapping();
    int sided = 0;
    for (const BoneAssignment& bone : before.bones)
        sided += bone.human() && sideOf(*bone.human()) != BodySide::Center ? 1 : 0;
    QVERIFY(sided >= 6);
    w.document.undoStack()->push(new MirrorBoneMapping(w.document));
    QCOMPARE(w.document.undoStack()->count(), 1);
    QCOMPARE(w.document.undoStack()->undoText(), QStringLiteral("Mirror left/right (%1 bones)").arg(sided));
    QCOMPARE(w.typeOf(kHand), std::optional(T::HandRight));
    QCOMPARE(w.typeOf(kFoot), std::optional(T::FootRight));
    QCOMPARE(w.typeOf(kPelvis), std::optional(T::Hips));
    QVERIFY(w.document.mapping().bones[kHand].setByHand);
    // The rig's bones are named _l: every mirrored bone now breaks the side rule, and the review says so.
    int sideViolations = 0;
    for (const MappingViolation& violation : w.review.violations())
        sideViolations += violation.rule == MappingRule::Side ? 1 : 0;
    QCOMPARE(sideViolations, sided);
    w.document.undoStack()->undo();
    for (std::size_t i = 0; i < before.bones.size(); ++i) {
        QCOMPARE(w.document.mapping().bones[i].human(), before.bones[i].human());
        QCOMPARE(w.document.mapping().bones[i].setByHand, before.bones[i].setByHand);
    }
    QVERIFY(w.review.violations().empty());
    w.document.undoStack()->redo();
    QCOMPARE(w.typeOf(kThigh), std::optional(T::ThighRight));
}

void TestMappingWorkbench::mirrorOfNothingIsNoStep()
{
    Workbench w;
    for (int joint = 0; joint < w.document.jointCount(); ++joint)
        w.document.setAssignment(joint, BoneAssignment{});
    w.document.undoStack()->push(new MirrorBoneMapping(w.document));
    QCOMPARE(w.document.undoStack()->count(), 0);
}

void TestMappingWorkbench::filterKeepsTreeParents()
{
    Workbench w;
    BoneFilterModel filter;
    QAbstractItemModelTester tester(&filter, QAbstractItemModelTester::FailureReportingMode::QtTest);
    filter.setSourceModel(&w.model);
    filter.setText(QStringLiteral("HAND_L")); // case-insensitive
    QCOMPARE(visibleJoints(filter),
             (QStringList{QStringLiteral("pelvis"), QStringLiteral("spine_01"), QStringLiteral("spine_02"),
                          QStringLiteral("spine_03"), QStringLiteral("clavicle_l"), QStringLiteral("upperarm_l"),
                          QStringLiteral("lowerarm_l"), QStringLiteral("hand_l")}));
    // Types match too.
    filter.setText(QStringLiteral("shin-left"));
    QCOMPARE(visibleJoints(filter),
             (QStringList{QStringLiteral("pelvis"), QStringLiteral("thigh_l"), QStringLiteral("calf_l")}));
    filter.setText(QStringLiteral("no such bone"));
    QCOMPARE(filter.rowCount(), 0);
    filter.setText(QString());
    QCOMPARE(visibleJoints(filter).size(), w.document.jointCount());
}

void TestMappingWorkbench::filterByStatus()
{
    Workbench w;
    BoneFilterModel filter;
    QAbstractItemModelTester tester(&filter, QAbstractItemModelTester::FailureReportingMode::QtTest);
    filter.setSourceModel(&w.model);
    w.document.undoStack()->push(new AssignBoneType(w.document, 17, std::nullopt)); // ball_l, a leaf
    filter.setStatus(BoneFilterModel::Status::Unmapped);
    QVERIFY(visibleJoints(filter).contains(QStringLiteral("ball_l")));
    QVERIFY(visibleJoints(filter).contains(QStringLiteral("foot_l")));   // its parent, kept
    QVERIFY(visibleJoints(filter).contains(QStringLiteral("spine_02"))); // unmapped by the mapper
    QVERIFY(!visibleJoints(filter).contains(QStringLiteral("hand_l")));
    filter.setStatus(BoneFilterModel::Status::Mapped);
    QVERIFY(!visibleJoints(filter).contains(QStringLiteral("ball_l")));
    QVERIFY(visibleJoints(filter).contains(QStringLiteral("foot_l")));
    // The filter follows edits.
    w.document.undoStack()->undo();
    QVERIFY(visibleJoints(filter).contains(QStringLiteral("ball_l")));
    filter.setStatus(BoneFilterModel::Status::LowConfidence);
    QVERIFY(!visibleJoints(filter).contains(QStringLiteral("foot_l")));
    w.document.setAssignment(kFoot, BoneAssignment{T::FootLeft, 0.2f, false});
    QVERIFY(visibleJoints(filter).contains(QStringLiteral("foot_l")));
    filter.setStatus(BoneFilterModel::Status::Violation);
    QCOMPARE(filter.rowCount(), 0);
    w.document.undoStack()->push(new AssignBoneType(w.document, kHand, T::ThighRight));
    // hand_l breaks the side rule, and calf_r (shin-right) is no longer below thigh-right.
    QCOMPARE(visibleJoints(filter).filter(QRegularExpression(QStringLiteral("^(hand_l|calf_r)$"))),
             (QStringList{QStringLiteral("hand_l"), QStringLiteral("calf_r")}));
    QVERIFY(!visibleJoints(filter).contains(QStringLiteral("hand_r")));
    filter.setStatus(BoneFilterModel::Status::All);
    QCOMPARE(visibleJoints(filter).size(), w.document.jointCount());
}

void TestMappingWorkbench::namespacesHiddenByDefault_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<QString>("shown");
    QTest::newRow("mixamo") << QStringLiteral("mixamorig:LeftArm") << QStringLiteral("LeftArm");
    QTest::newRow("numbered namespace") << QStringLiteral("mixamorig1:Hips") << QStringLiteral("Hips");
    QTest::newRow("maya path") << QStringLiteral("grp|rig|pelvis") << QStringLiteral("pelvis");
    QTest::newRow("nested") << QStringLiteral("a:b:c") << QStringLiteral("c");
    QTest::newRow("plain") << QStringLiteral("Hips") << QStringLiteral("Hips");
    QTest::newRow("trailing separator kept") << QStringLiteral("odd:") << QStringLiteral("odd:");
    QTest::newRow("empty") << QString() << QString();
}

void TestMappingWorkbench::namespacesHiddenByDefault()
{
    QFETCH(QString, name);
    QFETCH(QString, shown);
    QCOMPARE(BoneMappingModel::withoutNamespace(name), shown);
}

void TestMappingWorkbench::namespaceToggle()
{
    Character rig = test::makeUiTestRig();
    rig.nodes[1].name = "mixamorig:pelvis";
    Workbench w(rig);
    const QModelIndex pelvis = w.model.indexOfJoint(kPelvis);
    QCOMPARE(pelvis.data().toString(), QStringLiteral("pelvis"));
    QCOMPARE(pelvis.data(Qt::ToolTipRole).toString(), QStringLiteral("mixamorig:pelvis"));
    w.model.setNamespacesShown(true);
    QCOMPARE(pelvis.data().toString(), QStringLiteral("mixamorig:pelvis"));
}

void TestMappingWorkbench::bodyDiagramClickSelects()
{
    Workbench w;
    BodyDiagram diagram(w.document, w.review);
    diagram.resize(220, 330);
    diagram.show();
    QVERIFY(QTest::qWaitForWindowExposed(&diagram));
    QCOMPARE(diagram.typeAt(diagram.dotCenter(T::FootLeft)), std::optional(T::FootLeft));
    QCOMPARE(diagram.typeAt(QPointF(1, 1)), std::nullopt);
    QTest::mouseClick(&diagram, Qt::LeftButton, {}, diagram.dotCenter(T::FootLeft).toPoint());
    QCOMPARE(w.document.selectedJoint(), kFoot);
    QTest::mouseClick(&diagram, Qt::LeftButton, {}, diagram.dotCenter(T::Hips).toPoint());
    QCOMPARE(w.document.selectedJoint(), kPelvis);
    // Every dot is its own target.
    for (T type : allHumanoidBoneTypes())
        QCOMPARE(diagram.typeAt(diagram.dotCenter(type)), std::optional(type));
}

void TestMappingWorkbench::bodyDiagramOffersCandidatesForAMissingType()
{
    Workbench w;
    w.document.undoStack()->push(new AssignBoneType(w.document, kFoot, std::nullopt));
    BodyDiagram diagram(w.document, w.review);
    std::unique_ptr<QMenu> menu(diagram.buildCandidateMenu(T::FootLeft));
    QList<QAction*> candidates;
    for (QAction* action : menu->actions())
        if (action->isEnabled() && action->data().isValid())
            candidates << action;
    QVERIFY(!candidates.isEmpty());
    QCOMPARE(candidates.first()->data().toInt(), kFoot);
    candidates.first()->trigger();
    QCOMPARE(w.typeOf(kFoot), std::optional(T::FootLeft));
    QCOMPARE(w.document.selectedJoint(), kFoot);
    QCOMPARE(w.document.undoStack()->count(), 2);
    // Nothing on the right side of this one-sided rig is named right: the menu still opens, with candidates
    // that are not named left.
    std::unique_ptr<QMenu> right(diagram.buildCandidateMenu(T::FootRight));
    for (QAction* action : right->actions())
        if (action->data().isValid())
            QVERIFY(!w.document.jointName(action->data().toInt()).endsWith(QLatin1String("_l")));
}

void TestMappingWorkbench::bodyDiagramStatus()
{
    Workbench w;
    QCOMPARE(w.review.status(T::FootLeft), TypeStatus::Mapped);
    w.document.undoStack()->push(new AssignBoneType(w.document, 20, std::nullopt)); // foot_r
    QCOMPARE(w.review.status(T::FootRight), TypeStatus::Missing);
    w.document.undoStack()->push(new AssignBoneType(w.document, kHand, T::ThighRight));
    QCOMPARE(w.review.status(T::ThighRight), TypeStatus::Violation);
    w.document.setAssignment(kFoot, BoneAssignment{T::FootLeft, 0.1f, false});
    QCOMPARE(w.review.status(T::FootLeft), TypeStatus::LowConfidence);
}

void TestMappingWorkbench::seedMapperBanner()
{
    CharacterDocument document;
    BoneMappingPanel panel(document);
    document.setCharacter(makeFullRig(), QStringLiteral("rig.glb"));
    QVERIFY(!panel.seedBanner()->isVisibleTo(&panel));
    document.undoStack()->push(new RemapBones(document, MappingRequest{MappingAlgorithm::Meep}));
    QVERIFY(panel.seedBanner()->isVisibleTo(&panel));
    const QString text = panel.seedBanner()->text();
    QVERIFY(text.contains(QLatin1String("name-only")));
    QVERIFY(text.contains(QStringLiteral("%1 of its %2 answers break side or hierarchy rules")
                              .arg(panel.review().mapperViolationCount())
                              .arg(panel.review().mapperAnswerCount())));
    // The seed's name-only matching of the mannequin names (calf, ball, clavicle) must break some rules.
    QVERIFY(panel.review().mapperViolationCount() > 0);
    document.undoStack()->undo();
    QVERIFY(!panel.seedBanner()->isVisibleTo(&panel));
}

void TestMappingWorkbench::panelContextEditsAreUndoable()
{
    CharacterDocument document;
    BoneMappingPanel panel(document);
    document.setCharacter(makeFullRig(), QStringLiteral("rig.glb"));
    QUndoStack& stack = *document.undoStack();
    panel.revertJointToAuto(kFoot); // already the mapper's answer: no step
    QCOMPARE(stack.count(), 0);
    panel.clearJointType(kFoot);
    QCOMPARE(stack.count(), 1);
    panel.clearJointType(kFoot); // already cleared by hand: no step
    QCOMPARE(stack.count(), 1);
    panel.revertJointToAuto(kFoot);
    QCOMPARE(stack.count(), 2);
    QCOMPARE(document.mapping().bones[kFoot].type, std::optional(T::FootLeft));
    panel.mirrorMapping();
    QCOMPARE(stack.count(), 3);
    QCOMPARE(document.mapping().bones[kFoot].type, std::optional(T::FootRight));
    panel.revertJointToAuto(-1);
    panel.revertJointToAuto(999);
    panel.clearJointType(999);
    QCOMPARE(stack.count(), 3);
    // The filter box drives the proxy.
    panel.filterEdit()->setText(QStringLiteral("calf"));
    QCOMPARE(panel.filterModel()->text(), QStringLiteral("calf"));
}

void TestMappingWorkbench::boneColumnGetsTheRoom()
{
    // The issue: at the dock's default width the Bone column got ~155 px, the other three ~250.
    CharacterDocument document;
    BoneMappingPanel panel(document);
    document.setCharacter(makeFullRig(), QStringLiteral("rig.glb"));
    panel.resize(420, 700);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    const QHeaderView* header = panel.treeView()->header();
    QVERIFY(header->isSectionHidden(BoneMappingModel::ByHandColumn)); // Conf. says "hand" instead
    const int others =
        header->sectionSize(BoneMappingModel::TypeColumn) + header->sectionSize(BoneMappingModel::ConfidenceColumn);
    QVERIFY2(header->sectionSize(BoneMappingModel::NameColumn) > others,
             qPrintable(QStringLiteral("bone %1 px, others %2 px")
                            .arg(header->sectionSize(BoneMappingModel::NameColumn))
                            .arg(others)));
    // The type column still fits its longest type.
    QVERIFY(header->sectionSize(BoneMappingModel::TypeColumn) >=
            panel.treeView()->fontMetrics().horizontalAdvance(QStringLiteral("upper-arm-right")));
}

QTEST_MAIN(TestMappingWorkbench)
#include "test_mapping_workbench.moc"
