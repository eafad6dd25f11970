// What `map` states must be one truth (issue 18): the "missing:" line and the "missing types:" finding
// both describe the mapping as printed, also after a profile changed it; and a profile path that is not a
// regular file is refused at once (a FIFO used to block the run forever).
#include <tiny_gltf.h>

#include "tests/core/profile/skinned_fixture.h"
#include "tests/support/test_support.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <sys/stat.h>

using namespace rigscope;
using namespace rigscope::test;

namespace {

QString writeRig(const QString& path)
{
    FixtureBuilder builder;
    buildSkinnedFixture(builder, humanoidJoints("mixamorig:"));
    if (!builder.writeGlb(path))
        qFatal("cannot write %s", qPrintable(path));
    return path;
}

// The types after "missing:" and after "finding: missing types:" in a map table.
QStringList missingLine(const QString& out)
{
    const QRegularExpressionMatch m =
        QRegularExpression(QStringLiteral("^missing: (.*)$"), QRegularExpression::MultilineOption).match(out);
    const QString list = m.captured(1);
    return list == QLatin1String("none") ? QStringList{} : list.split(QStringLiteral(", "));
}

QStringList missingFinding(const QString& out)
{
    const QRegularExpressionMatch m =
        QRegularExpression(QStringLiteral("^finding: missing types: (.*)$"), QRegularExpression::MultilineOption)
            .match(out);
    return m.hasMatch() ? m.captured(1).split(QLatin1Char(' ')) : QStringList{};
}

} // namespace

class TestCliMapFindings : public QObject {
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_rig;

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_rig = writeRig(m_dir.filePath(QStringLiteral("rig.glb")));
    }

    // A profile that clears two bones the mapper found and assigns one it did not see: the table's
    // "missing:" and the finding list the same types, in text and in JSON.
    void missingTypesAgreeAfterAProfile_data()
    {
        QTest::addColumn<QStringList>("cleared");  // joint names whose type the profile sets to none
        QTest::addColumn<QStringList>("expected"); // the types missing afterwards
        QTest::newRow("hips and a foot cleared")
            << QStringList{QStringLiteral("mixamorig:Hips"), QStringLiteral("mixamorig:LeftFoot")}
            << QStringList{QStringLiteral("hips"), QStringLiteral("foot-left")};
        QTest::newRow("nothing cleared") << QStringList{} << QStringList{};
    }

    void missingTypesAgreeAfterAProfile()
    {
        QFETCH(QStringList, cleared);
        QFETCH(QStringList, expected);
        const QString profilePath = m_dir.filePath(QStringLiteral("profile.json"));
        QFile::remove(profilePath);
        const CliRun exported = runCli({QStringLiteral("map"), m_rig, QStringLiteral("--export-profile"), profilePath});
        QVERIFY2(exported.exitCode == 0, exported.err.constData());
        QFile file(profilePath);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QJsonObject profile = QJsonDocument::fromJson(file.readAll()).object();
        file.close();
        QJsonArray bones = profile.value(QStringLiteral("bones")).toArray();
        for (qsizetype i = 0; i < bones.size(); ++i) {
            QJsonObject bone = bones[i].toObject();
            if (cleared.contains(bone.value(QStringLiteral("name")).toString())) {
                bone.insert(QStringLiteral("type"), QJsonValue());
                bone.insert(QStringLiteral("setByHand"), true);
                bones[i] = bone;
            }
        }
        profile.insert(QStringLiteral("bones"), bones);
        QVERIFY(writeFile(profilePath, QJsonDocument(profile).toJson()));

        const CliRun text = runCli({QStringLiteral("map"), m_rig, QStringLiteral("--profile"), profilePath});
        QVERIFY2(text.exitCode == 0, text.err.constData());
        const QString out = QString::fromUtf8(text.out);
        QCOMPARE(missingLine(out), expected);
        QCOMPARE(missingFinding(out), expected);

        const CliRun json =
            runCli({QStringLiteral("map"), m_rig, QStringLiteral("--profile"), profilePath, QStringLiteral("--json")});
        QVERIFY2(json.exitCode == 0, json.err.constData());
        const QJsonObject root = QJsonDocument::fromJson(json.out).object();
        QStringList missing;
        for (const QJsonValue& type : root.value(QStringLiteral("missing")).toArray())
            missing << type.toString();
        QCOMPARE(missing, expected);
        QStringList stated;
        for (const QJsonValue& finding : root.value(QStringLiteral("findings")).toArray())
            if (finding.toString().startsWith(QLatin1String("missing types: ")))
                stated << finding.toString().mid(15).split(QLatin1Char(' '));
        QCOMPARE(stated, expected);
    }

    // Refused before opening: opening a FIFO for reading waits for a writer, so the run would hang.
    void profileThatIsNotARegularFileIsRefused_data()
    {
        QTest::addColumn<QString>("kind");
        QTest::addColumn<QString>("words");
        QTest::newRow("FIFO") << "fifo"
                              << "is a FIFO, not a regular file";
        QTest::newRow("directory") << "directory"
                                   << "is a directory, not a file";
        QTest::newRow("device") << "device"
                                << "is a device or other special file, not a regular file";
    }

    void profileThatIsNotARegularFileIsRefused()
    {
        QFETCH(QString, kind);
        QFETCH(QString, words);
        QString profile = m_dir.filePath(QStringLiteral("special-") + kind);
        if (kind == QLatin1String("fifo"))
            QCOMPARE(::mkfifo(profile.toLocal8Bit().constData(), 0600), 0);
        else if (kind == QLatin1String("directory"))
            QVERIFY(QDir(m_dir.path()).mkdir(QFileInfo(profile).fileName()));
        else
            profile = QStringLiteral("/dev/zero");
        QList<QStringList> runs{{QStringLiteral("map"), samplePath(), QStringLiteral("--profile"), profile}};
        if (kind != QLatin1String("directory")) // a folder given as FILE is a batch
            runs.append({QStringLiteral("info"), profile});
        for (const QStringList& arguments : runs) {
            const CliRun run = runCli(arguments, 10000);
            QVERIFY2(run.finished, "rigscope-cli hung or crashed");
            QCOMPARE(run.exitCode, 3);
            QCOMPARE(QString::fromUtf8(run.err),
                     QStringLiteral("rigscope-cli: ") + profile + QStringLiteral(": ") + words + QLatin1Char('\n'));
            QVERIFY(run.out.isEmpty());
        }
    }
};

QTEST_GUILESS_MAIN(TestCliMapFindings)
#include "test_cli_map_findings.moc"
