// File > Export Mapping As… / Import Mapping From… through the window: each of the six formats written from the
// bundled sample and read back gives the mapping it was written from (one undo step); a VRM refused because a
// required bone is unmapped, a malformed or unknown file and a cancelled VRM meta dialog are reported (or do
// nothing) without touching the mapping. VRM 0.x written over a VRM 0.x character keeps every block of the file
// (its own humanoid is the mapping); a VRM whose licence forbids modification is refused before the meta is
// asked. Questions are answered by FakeUserInteraction.

#include <tiny_gltf.h>

#include "tests/core/profile/vrm_fixture.h"
#include "tests/support/test_support.h"
#include "tests/ui/fake_user_interaction.h"
#include "ui/commands/assign_bone_type.h"
#include "ui/document/character_document.h"
#include "ui/document/mapping_transfer.h"
#include "ui/main_window.h"
#include "ui/panels/bone_mapping_panel.h"

#include <QAction>
#include <QFile>
#include <QFileInfo>
#include <QPushButton>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <memory>

using namespace rigscope;
using namespace rigscope::ui;

Q_DECLARE_METATYPE(rigscope::MappingFormat)

namespace {

struct SampleWindow {
    std::unique_ptr<MainWindow> window;
    test::FakeUserInteraction* asked = nullptr;
};

SampleWindow openWindow(const QString& path)
{
    auto fake = std::make_unique<test::FakeUserInteraction>();
    SampleWindow out{nullptr, fake.get()};
    out.window = std::make_unique<MainWindow>(std::move(fake));
    if (!out.window->openFileAndWait(path))
        out.window.reset();
    return out;
}

SampleWindow openSample()
{
    return openWindow(test::samplePath());
}

QJsonObject gltfJsonOf(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? test::splitGlb(file.readAll()).first : QJsonObject();
}

QString humanNames(const BoneMapping& mapping)
{
    QStringList names;
    for (const BoneAssignment& bone : mapping.bones) {
        const std::optional<HumanBone> human = bone.human();
        names << (human ? QString::fromLatin1(toString(*human).data(), qsizetype(toString(*human).size()))
                        : QStringLiteral("-"));
    }
    return names.join(QLatin1Char(' '));
}

} // namespace

class TestMappingTransfer : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void everyFormatRoundTrips_data();
    void everyFormatRoundTrips();
    void fileTypeOrSuffixNamesTheFormat();
    void oneImportAndOneExportAction();
    void vrmRefusalIsShown();
    void cancelledVrmMetaWritesNothing();
    void vrm0OverVrm0KeepsEveryBlock();
    void forbiddenLicenceIsShown();
    void malformedImportIsShown_data();
    void malformedImportIsShown();

private:
    QTemporaryDir m_dir;
};

void TestMappingTransfer::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QVERIFY(m_dir.isValid());
    QVERIFY2(QFileInfo::exists(test::samplePath()), "the bundled sample is missing");
}

void TestMappingTransfer::everyFormatRoundTrips_data()
{
    QTest::addColumn<MappingFormat>("format");
    QTest::addColumn<QString>("file");
    QTest::newRow("profile") << MappingFormat::Profile << QStringLiteral("out.mapping.json");
    QTest::newRow("vrm1") << MappingFormat::Vrm1 << QStringLiteral("out1.vrm");
    QTest::newRow("vrm0") << MappingFormat::Vrm0 << QStringLiteral("out0.vrm");
    QTest::newRow("unity") << MappingFormat::UnityHumanTemplate << QStringLiteral("out.ht");
    QTest::newRow("godot") << MappingFormat::GodotBoneMap << QStringLiteral("out.tres");
    QTest::newRow("extras") << MappingFormat::GltfExtras << QStringLiteral("out.mapped.glb");
}

void TestMappingTransfer::everyFormatRoundTrips()
{
    QFETCH(MappingFormat, format);
    QFETCH(QString, file);
    SampleWindow sample = openSample();
    QVERIFY(sample.window);
    CharacterDocument& document = sample.window->document();
    const BoneMapping written = document.mapping();
    const int hips = written.jointOf(HumanoidBoneType::Hips);
    QVERIFY(hips >= 0);

    sample.asked->saveAnswer = m_dir.filePath(file);
    sample.asked->saveTypeAnswer = MappingTransfer::filterOf(format);
    QVERIFY(sample.window->exportMappingAs());
    QVERIFY2(sample.asked->errors.isEmpty(), qPrintable(sample.asked->errors.join(QLatin1Char('\n'))));
    QVERIFY(QFileInfo::exists(sample.asked->saveAnswer));
    QCOMPARE(sample.asked->saveFilters.size(), 1);
    QVERIFY(sample.asked->saveFilters.front().contains(MappingTransfer::filterOf(format)));
    QCOMPARE(sample.asked->vrmMetaAsked, format == MappingFormat::Vrm1 || format == MappingFormat::Vrm0 ? 1 : 0);
    QVERIFY(!document.isDirty());

    // Lose the hips, then take them back from the file: one undo step gives the written mapping again.
    document.undoStack()->push(new AssignBoneType(document, hips, std::nullopt));
    QVERIFY(humanNames(document.mapping()) != humanNames(written));
    const int steps = document.undoStack()->count();
    sample.asked->openAnswer = sample.asked->saveAnswer;
    QVERIFY(sample.window->importMappingFrom());
    QVERIFY2(sample.asked->errors.isEmpty(), qPrintable(sample.asked->errors.join(QLatin1Char('\n'))));
    QCOMPARE(sample.asked->previews.size(), std::size_t(1));
    QCOMPARE(document.undoStack()->count(), steps + 1);
    QCOMPARE(humanNames(document.mapping()), humanNames(written));
    document.undoStack()->undo();
    QCOMPARE(document.mapping().bones[std::size_t(hips)].human(), std::optional<HumanBone>());
}

void TestMappingTransfer::fileTypeOrSuffixNamesTheFormat()
{
    QCOMPARE(MappingTransfer::formatOf(MappingTransfer::filterOf(MappingFormat::Vrm0), QStringLiteral("a.vrm")),
             std::optional(MappingFormat::Vrm0));
    QCOMPARE(MappingTransfer::formatOf(QString(), QStringLiteral("a.vrm")), std::optional(MappingFormat::Vrm1));
    QCOMPARE(MappingTransfer::formatOf(QString(), QStringLiteral("a.TRES")),
             std::optional(MappingFormat::GodotBoneMap));
    QCOMPARE(MappingTransfer::formatOf(QString(), QStringLiteral("a.gltf")), std::optional(MappingFormat::GltfExtras));
    QCOMPARE(MappingTransfer::formatOf(QString(), QStringLiteral("a.txt")), std::optional<MappingFormat>());
    QCOMPARE(MappingTransfer::exportFilter().split(QStringLiteral(";;")).size(), kMappingFormatCount);
}

// The pair replaces the profile import/export and extras actions; the panel's buttons trigger it.
void TestMappingTransfer::oneImportAndOneExportAction()
{
    SampleWindow sample = openSample();
    QVERIFY(sample.window);
    QStringList texts;
    QAction* exportAs = nullptr;
    for (QAction* action : sample.window->findChildren<QAction*>()) {
        const QString text = action->text().remove(QLatin1Char('&'));
        texts << text;
        if (text == QStringLiteral("Export Mapping As…"))
            exportAs = action;
    }
    QVERIFY(exportAs);
    QCOMPARE(exportAs->shortcut(), QKeySequence(QKeySequence::Save));
    QCOMPARE(texts.count(QStringLiteral("Import Mapping From…")), 1);
    for (const char* gone : {"Export Mapping Profile…", "Import Mapping Profile…", "Write Mapping as glTF Extras…"})
        QVERIFY2(!texts.contains(QString::fromUtf8(gone)), gone);
    QPushButton* button = nullptr;
    for (QPushButton* candidate : sample.window->boneMappingPanel()->findChildren<QPushButton*>())
        if (candidate->text() == QStringLiteral("Export…"))
            button = candidate;
    QVERIFY(button);
    QVERIFY(button->isEnabled());
    sample.asked->saveAnswer.clear(); // the dialog is cancelled: asked once, nothing written
    button->click();
    QCOMPARE(sample.asked->saveFilters.size(), 1);
    QCOMPARE(sample.asked->saveFilters.front(), MappingTransfer::exportFilter());
}

void TestMappingTransfer::vrmRefusalIsShown()
{
    SampleWindow sample = openSample();
    QVERIFY(sample.window);
    CharacterDocument& document = sample.window->document();
    const int hips = document.mapping().jointOf(HumanoidBoneType::Hips);
    QVERIFY(hips >= 0);
    document.undoStack()->push(new AssignBoneType(document, hips, std::nullopt));
    const QString before = humanNames(document.mapping());
    sample.asked->saveAnswer = m_dir.filePath(QStringLiteral("refused.vrm"));
    sample.asked->saveTypeAnswer = MappingTransfer::filterOf(MappingFormat::Vrm1);
    QVERIFY(!sample.window->exportMappingAs());
    QCOMPARE(sample.asked->errors.size(), 1);
    const QString message = sample.asked->errors.front();
    QVERIFY2(message.contains(QFileInfo(test::samplePath()).fileName()), qPrintable(message));
    QVERIFY2(message.contains(QLatin1String("hips")), qPrintable(message));
    QVERIFY(!QFileInfo::exists(sample.asked->saveAnswer));
    QVERIFY(document.isDirty()); // nothing was saved
    QCOMPARE(humanNames(document.mapping()), before);
}

void TestMappingTransfer::cancelledVrmMetaWritesNothing()
{
    SampleWindow sample = openSample();
    QVERIFY(sample.window);
    sample.asked->saveAnswer = m_dir.filePath(QStringLiteral("cancelled.vrm"));
    sample.asked->saveTypeAnswer = MappingTransfer::filterOf(MappingFormat::Vrm0);
    sample.asked->vrmMetaAnswer = std::nullopt;
    QVERIFY(!sample.window->exportMappingAs());
    QCOMPARE(sample.asked->vrmMetaAsked, 1);
    QVERIFY(sample.asked->errors.isEmpty());
    QVERIFY(!QFileInfo::exists(sample.asked->saveAnswer));
}

void TestMappingTransfer::vrm0OverVrm0KeepsEveryBlock()
{
    const QString in = m_dir.filePath(QStringLiteral("character0.vrm"));
    QVERIFY(test::writeFile(in, test::buildVrmFixture(false, QStringLiteral("CC_BY")).glb()));
    SampleWindow opened = openWindow(in);
    QVERIFY(opened.window);
    opened.asked->saveAnswer = m_dir.filePath(QStringLiteral("character0.out.vrm"));
    opened.asked->saveTypeAnswer = MappingTransfer::filterOf(MappingFormat::Vrm0);
    QVERIFY(opened.window->exportMappingAs());
    QVERIFY2(opened.asked->errors.isEmpty(), qPrintable(opened.asked->errors.join(QLatin1Char('\n'))));
    const QJsonObject source = gltfJsonOf(in), written = gltfJsonOf(opened.asked->saveAnswer);
    // The meta dialog's empty fields keep the file's meta; the humanoid is the file's own, all 45 bones of it.
    QCOMPARE(written.value(QStringLiteral("extensions")), source.value(QStringLiteral("extensions")));
    QCOMPARE(written.value(QStringLiteral("extensions"))
                 .toObject()
                 .value(QStringLiteral("VRM"))
                 .toObject()
                 .value(QStringLiteral("humanoid"))
                 .toObject()
                 .value(QStringLiteral("humanBones"))
                 .toArray()
                 .size(),
             qsizetype(45));
}

void TestMappingTransfer::forbiddenLicenceIsShown()
{
    const QString in = m_dir.filePath(QStringLiteral("prohibited.vrm"));
    QVERIFY(test::writeFile(in, test::buildVrmFixture(true, QStringLiteral("prohibited")).glb()));
    for (const MappingFormat format : {MappingFormat::Vrm1, MappingFormat::Vrm0, MappingFormat::GltfExtras}) {
        SampleWindow opened = openWindow(in);
        QVERIFY(opened.window);
        opened.asked->saveAnswer = m_dir.filePath(QStringLiteral("prohibited.out.glb"));
        opened.asked->saveTypeAnswer = MappingTransfer::filterOf(format);
        QVERIFY(!opened.window->exportMappingAs());
        QCOMPARE(opened.asked->errors.size(), 1);
        const QString message = opened.asked->errors.front();
        QVERIFY2(message.contains(QLatin1String("prohibited.vrm")) &&
                     message.contains(QLatin1String("forbids modifying it (modification 'prohibited')")),
                 qPrintable(message));
        QCOMPARE(opened.asked->vrmMetaAsked, 0); // refused before the meta is asked
        QVERIFY(!QFileInfo::exists(opened.asked->saveAnswer));
    }
}

void TestMappingTransfer::malformedImportIsShown_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<QString>("problem");
    QTest::newRow("godot unknown bone") << QStringLiteral("bad.tres")
                                        << QByteArray("[gd_resource type=\"BoneMap\" format=3]\n\n[resource]\n"
                                                      "bone_map/Tail = &\"x\"\n")
                                        << QStringLiteral("Tail");
    QTest::newRow("unity unterminated quote")
        << QStringLiteral("bad.ht") << QByteArray("HumanTemplate:\n  m_BoneTemplate:\n    Hips: 'pelvis\n")
        << QStringLiteral("quote");
    QTest::newRow("profile version") << QStringLiteral("bad.json")
                                     << QByteArray("{\"format\": \"rigscope-mapping-profile\", \"version\": 99}")
                                     << QStringLiteral("version");
    QTest::newRow("not a mapping") << QStringLiteral("notes.txt") << QByteArray("hello")
                                   << QStringLiteral("not a mapping file");
}

void TestMappingTransfer::malformedImportIsShown()
{
    QFETCH(QString, file);
    QFETCH(QByteArray, content);
    QFETCH(QString, problem);
    SampleWindow sample = openSample();
    QVERIFY(sample.window);
    const QString path = m_dir.filePath(file);
    QVERIFY(test::writeFile(path, content));
    const QString before = humanNames(sample.window->document().mapping());
    sample.asked->openAnswer = path;
    QVERIFY(!sample.window->importMappingFrom());
    QCOMPARE(sample.asked->errors.size(), 1);
    QVERIFY2(sample.asked->errors.front().contains(file), qPrintable(sample.asked->errors.front()));
    QVERIFY2(sample.asked->errors.front().contains(problem, Qt::CaseInsensitive),
             qPrintable(sample.asked->errors.front()));
    QVERIFY(sample.asked->previews.empty());
    QCOMPARE(sample.window->document().undoStack()->count(), 0);
    QCOMPARE(humanNames(sample.window->document().mapping()), before);
}

QTEST_MAIN(TestMappingTransfer)
#include "test_mapping_transfer.moc"
