// Names from the file reach the GUI's tables escaped (issue 18, item 8): a joint, clip or warning holding
// ESC, CR, NUL, a newline or U+202E shows the escaped form in the models' DisplayRole and tooltips, and the
// undo text of an edit quotes it escaped; the raw name stays the document's identity (FullNameRole).
#include "core/common/printable_text.h"
#include "tests/ui/ui_test_rig.h"
#include "ui/document/character_document.h"
#include "ui/models/bone_mapping_model.h"
#include "ui/models/clip_list_model.h"
#include "ui/models/findings_model.h"
#include "ui/models/mapping_review.h"

#include <QAbstractItemModelTester>
#include <QTest>
#include <QUndoStack>

using namespace rigscope;
using namespace rigscope::ui;

namespace {

using namespace std::string_literals;

const std::string kJoint = "pel\x1bvis\r\n\0\u202e"s;
const std::string kClip = "bend\x07\u2066"s;
const std::string kWarning = "warning with\nnewline\x1b[2J"s;

bool hasRawControl(const QString& text)
{
    for (QChar c : text) {
        const char16_t u = c.unicode();
        if (u < 0x20 || u == 0x7f || (u >= 0x80 && u <= 0x9f) || (u >= 0x202a && u <= 0x202e) ||
            (u >= 0x2066 && u <= 0x2069))
            return true;
    }
    return false;
}

Character hostileRig()
{
    Character c = test::makeUiTestRig();
    c.nodes[1].name = kJoint; // joint 0
    c.clips[0].name = kClip;
    c.warnings.push_back(kWarning);
    return c;
}

} // namespace

class TestPrintableNames : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void modelsShowEscapedNames()
    {
        CharacterDocument document;
        MappingReview review(document);
        BoneMappingModel bones(document, review);
        ClipListModel clips(document);
        FindingsModel findings(document, review);
        QAbstractItemModelTester boneTester(&bones, QAbstractItemModelTester::FailureReportingMode::QtTest);
        QAbstractItemModelTester clipTester(&clips, QAbstractItemModelTester::FailureReportingMode::QtTest);
        QAbstractItemModelTester findingTester(&findings, QAbstractItemModelTester::FailureReportingMode::QtTest);
        document.setCharacter(hostileRig(), QStringLiteral("rig.glb"));

        const QModelIndex joint = bones.indexOfJoint(0);
        const QString shown = joint.data(Qt::DisplayRole).toString();
        QCOMPARE(shown, QStringLiteral("pel\\x1bvis\\x0d\\x0a\\x00\\u202e"));
        QVERIFY(!hasRawControl(joint.data(Qt::ToolTipRole).toString()));
        QCOMPARE(joint.data(BoneMappingModel::FullNameRole).toString(), QString::fromStdString(kJoint));

        const QString clip = clips.index(0, ClipListModel::NameColumn).data(Qt::DisplayRole).toString();
        QCOMPARE(clip, QStringLiteral("bend\\x07\\u2066"));

        bool warningShown = false;
        for (int row = 0; row < findings.rowCount(); ++row) {
            const QString text = findings.index(row, 0).data(Qt::DisplayRole).toString();
            QVERIFY2(!hasRawControl(text), qPrintable(text.toUtf8().toPercentEncoding()));
            warningShown = warningShown || text == QStringLiteral("import: warning with\\x0anewline\\x1b[2J");
        }
        QVERIFY(warningShown);
    }

    void undoTextQuotesTheEscapedName()
    {
        CharacterDocument document;
        MappingReview review(document);
        BoneMappingModel bones(document, review);
        document.setCharacter(hostileRig(), QStringLiteral("rig.glb"));
        const QModelIndex type = bones.indexOfJoint(0, BoneMappingModel::TypeColumn);
        QVERIFY(bones.setData(type, -1, Qt::EditRole));
        const QString text = document.undoStack()->undoText();
        QVERIFY2(text.contains(QStringLiteral("pel\\x1bvis\\x0d\\x0a\\x00\\u202e")), qPrintable(text));
        QVERIFY(!hasRawControl(text));
    }
};

QTEST_MAIN(TestPrintableNames)
#include "test_printable_names.moc"
