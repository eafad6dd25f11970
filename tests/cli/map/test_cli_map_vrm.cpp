// rigscope-cli writing over a VRM, as a program: `map --write-vrm` of the same version keeps every VRM block
// but the humanoid the mapping changes; of the other version it converts the humanoid and the meta, drops the old
// version's blocks and names what it does not carry over; --vrm-* override the file's meta only when given; a
// licence that forbids modification refuses map (--write-vrm, --write-extras) and optimize -o with exit 3 unless
// --force; optimize keeps the VRM blocks, and what it still refuses is invalid input (exit 3). Every pre-existing
// file is byte-identical afterwards.

#include <tiny_gltf.h>

#include "tests/core/profile/vrm_fixture.h"
#include "tests/support/test_support.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>

using namespace rigscope;
using namespace rigscope::test;

namespace {

QByteArray readAll(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

// The glTF JSON of a written file (GLB or .gltf).
QJsonObject gltfJson(const QString& path)
{
    const QByteArray bytes = readAll(path);
    if (bytes.startsWith("glTF"))
        return splitGlb(bytes).first;
    return QJsonDocument::fromJson(bytes).object();
}

QJsonObject extensionsOf(const QJsonObject& gltf)
{
    return gltf.value(QStringLiteral("extensions")).toObject();
}

QStringList findingsOf(const CliRun& run)
{
    QStringList out;
    for (const QJsonValue& finding :
         QJsonDocument::fromJson(run.out).object().value(QStringLiteral("findings")).toArray())
        out << finding.toString();
    return out;
}

bool anyContains(const QStringList& lines, const QString& words)
{
    return std::any_of(lines.begin(), lines.end(), [&](const QString& line) { return line.contains(words); });
}

QString vrmBlockName(bool vrm1)
{
    return vrm1 ? QStringLiteral("VRMC_vrm") : QStringLiteral("VRM");
}

void verifyOneErrorLine(const CliRun& run, const QString& mustContain)
{
    QVERIFY2(run.finished, "rigscope-cli crashed or timed out");
    const QString err = QString::fromUtf8(run.err);
    QVERIFY2(err.count(QLatin1Char('\n')) == 1 && err.endsWith(QLatin1Char('\n')), qPrintable(err));
    QVERIFY2(err.contains(mustContain), qPrintable(QStringLiteral("'%1' lacks '%2'").arg(err, mustContain)));
}

// Every VRM block, extension and extras of `in` is in `out` as it was; node indices still name the same nodes.
void verifyVrmBlocksKept(const QString& in, const QString& out)
{
    const QJsonObject source = gltfJson(in), written = gltfJson(out);
    QCOMPARE(extensionsOf(written), extensionsOf(source));
    for (const char* key : {"extensionsUsed", "extras", "materials"})
        QCOMPARE(written.value(QLatin1String(key)), source.value(QLatin1String(key)));
    const QJsonArray nodes = written.value(QStringLiteral("nodes")).toArray();
    const QJsonArray sourceNodes = source.value(QStringLiteral("nodes")).toArray();
    QCOMPARE(nodes.size(), sourceNodes.size());
    for (qsizetype n = 0; n < nodes.size(); ++n)
        for (const char* key : {"name", "extensions"})
            QCOMPARE(nodes[n].toObject().value(QLatin1String(key)),
                     sourceNodes[n].toObject().value(QLatin1String(key)));
}

// The Khronos validator finds no error in the file (when packaging/test.sh names the validator).
void verifyValidGltf(const QString& path)
{
    const QString validator = qEnvironmentVariable("RIGSCOPE_GLTF_VALIDATOR");
    if (validator.isEmpty())
        return;
    QProcess node;
    node.start(QStringLiteral("node"), {validator, path});
    QVERIFY(node.waitForFinished(120000));
    QVERIFY2(node.exitCode() == 0, node.readAllStandardOutput().constData());
}

} // namespace

class TestCliMapVrm : public QObject {
    Q_OBJECT

private:
    QTemporaryDir m_dir;

    QString writeFixture(const QString& name, bool vrm1, const QString& licence)
    {
        const QString path = QDir(m_dir.path()).filePath(name);
        if (!writeFile(path, buildVrmFixture(vrm1, licence).glb()))
            qFatal("cannot write %s", qPrintable(path));
        return path;
    }
    QString outPath(const QString& name) const { return QDir(m_dir.path()).filePath(name); }

private Q_SLOTS:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void sameVersionKeepsEveryBlock_data()
    {
        QTest::addColumn<bool>("vrm1");
        QTest::addColumn<QString>("licence");
        QTest::newRow("1.0") << true << "allowModification";
        QTest::newRow("0.x") << false << "CC_BY";
    }
    void sameVersionKeepsEveryBlock()
    {
        QFETCH(bool, vrm1);
        QFETCH(QString, licence);
        const QString in = writeFixture(QStringLiteral("same%1.vrm").arg(vrm1), vrm1, licence);
        const QByteArray before = readAll(in);
        const QString out = outPath(QStringLiteral("same%1.out.vrm").arg(vrm1));
        const CliRun run =
            runCli({QStringLiteral("map"), in, QStringLiteral("--write-vrm"), out, QStringLiteral("--vrm-version"),
                    vrm1 ? QStringLiteral("1") : QStringLiteral("0"), QStringLiteral("--json")});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        QCOMPARE(readAll(in), before);
        // The file's own humanoid is the mapping: every block, the humanoid included, is what the file held.
        verifyVrmBlocksKept(in, out);
        // Nothing took a default: the meta came from the file.
        const QStringList findings = findingsOf(run);
        QVERIFY2(!anyContains(findings, QStringLiteral("VRM meta:")), qPrintable(findings.join(QLatin1Char('\n'))));
        QVERIFY2(!anyContains(findings, QStringLiteral("not carried over")), qPrintable(findings.join('\n')));
        verifyValidGltf(out);
    }

    void humanoidFollowsTheMapping_data()
    {
        QTest::addColumn<bool>("vrm1");
        QTest::newRow("1.0") << true;
        QTest::newRow("0.x") << false;
    }
    void humanoidFollowsTheMapping()
    {
        // The left ring finger's last bone taken off its joint, the hair joint made the upper chest.
        QFETCH(bool, vrm1);
        const QString in =
            writeFixture(QStringLiteral("edit%1.vrm").arg(vrm1), vrm1,
                         vrm1 ? QStringLiteral("allowModificationRedistribution") : QStringLiteral("CC0"));
        const QString profile = outPath(QStringLiteral("edit%1.json").arg(vrm1));
        QVERIFY(writeFile(profile, R"({"format": "rigscope-mapping-profile", "version": 2,
            "rig": {"file": "other.glb", "jointCount": 2, "jointNamesHash": "0000000000000000"}, "algorithm": "smart",
            "bones": [{"name": "bone_leftRingDistal", "type": null, "setByHand": true},
                      {"name": "hair", "type": "upper-chest", "setByHand": true}]})"));
        const QString out = outPath(QStringLiteral("edit%1.out.vrm").arg(vrm1));
        const CliRun run = runCli({QStringLiteral("map"), in, QStringLiteral("--profile"), profile,
                                   QStringLiteral("--write-vrm"), out, QStringLiteral("--vrm-version"),
                                   vrm1 ? QStringLiteral("1") : QStringLiteral("0"), QStringLiteral("--json")});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        const VrmFixtureModel fixture = buildVrmFixture(vrm1, {});
        const QJsonObject source = extensionsOf(gltfJson(in)).value(vrmBlockName(vrm1)).toObject();
        const QJsonObject block = extensionsOf(gltfJson(out)).value(vrmBlockName(vrm1)).toObject();
        QJsonObject sourceRest = source, blockRest = block;
        sourceRest.remove(QStringLiteral("humanoid"));
        blockRest.remove(QStringLiteral("humanoid"));
        QCOMPARE(blockRest, sourceRest); // meta, expressions, first person ... as they were
        const QJsonObject humanoid = block.value(QStringLiteral("humanoid")).toObject();
        const QJsonObject sourceHumanoid = source.value(QStringLiteral("humanoid")).toObject();
        if (vrm1) {
            QJsonObject expected = sourceHumanoid.value(QStringLiteral("humanBones")).toObject();
            expected.remove(QStringLiteral("leftRingDistal"));
            expected.insert(QStringLiteral("upperChest"), QJsonObject{{QStringLiteral("node"), fixture.hairNode}});
            QCOMPARE(humanoid.value(QStringLiteral("humanBones")).toObject(), expected); // jaw, off the skin, kept
        } else {
            QJsonArray expected;
            for (const QJsonValue& entry : sourceHumanoid.value(QStringLiteral("humanBones")).toArray())
                if (entry.toObject().value(QStringLiteral("bone")).toString() != QLatin1String("leftRingDistal"))
                    expected.append(entry); // in the file's order, limits and all
            expected.append(QJsonObject{{QStringLiteral("bone"), QStringLiteral("upperChest")},
                                        {QStringLiteral("node"), fixture.hairNode},
                                        {QStringLiteral("useDefaultValues"), true}});
            QCOMPARE(humanoid.value(QStringLiteral("humanBones")).toArray(), expected);
            QCOMPARE(expected.size(), qsizetype(45));
            QJsonObject settings = humanoid, sourceSettings = sourceHumanoid;
            settings.remove(QStringLiteral("humanBones"));
            sourceSettings.remove(QStringLiteral("humanBones"));
            QCOMPARE(settings, sourceSettings); // armStretch, hasTranslationDoF ...
        }
    }

    void otherVersionConverts_data()
    {
        QTest::addColumn<bool>("fromVrm1");
        QTest::addColumn<QString>("licence");
        QTest::addColumn<QStringList>("notCarried");
        QTest::newRow("1.0 to 0.x") << true << "allowModification"
                                    << QStringList{"expressions (VRMC_vrm.expressions)",
                                                   "first person (VRMC_vrm.firstPerson)",
                                                   "look-at (VRMC_vrm.lookAt)",
                                                   "spring bones (VRMC_springBone)",
                                                   "node constraints (VRMC_node_constraint)",
                                                   "MToon materials (VRMC_materials_mtoon)",
                                                   "extension 'VRMC_vrm' dropped",
                                                   "VRM meta: not carried over from VRM 1.0"};
        QTest::newRow("0.x to 1.0") << false << "CC_BY_SA" << QStringList{"expressions (VRM.blendShapeMaster)",
                                                                          "first person and look-at (VRM.firstPerson)",
                                                                          "spring bones (VRM.secondaryAnimation)",
                                                                          "MToon materials (VRM.materialProperties)",
                                                                          "the humanoid's bone settings (VRM.humanoid)",
                                                                          "extension 'VRM' dropped",
                                                                          "VRM meta: not carried over from VRM 0.x"};
    }
    void otherVersionConverts()
    {
        QFETCH(bool, fromVrm1);
        QFETCH(QString, licence);
        QFETCH(QStringList, notCarried);
        const QString in = writeFixture(QStringLiteral("convert%1.vrm").arg(fromVrm1), fromVrm1, licence);
        const QByteArray before = readAll(in);
        const QString out = outPath(QStringLiteral("convert%1.out.vrm").arg(fromVrm1));
        const CliRun run =
            runCli({QStringLiteral("map"), in, QStringLiteral("--write-vrm"), out, QStringLiteral("--vrm-version"),
                    fromVrm1 ? QStringLiteral("0") : QStringLiteral("1"), QStringLiteral("--json")});
        QVERIFY2(run.exitCode == 0, run.err.constData()); // a change of version is no longer refused
        QCOMPARE(readAll(in), before);
        const QStringList findings = findingsOf(run);
        for (const QString& words : notCarried)
            QVERIFY2(anyContains(findings, words), qPrintable(words + " not in:\n" + findings.join('\n')));
        QVERIFY2(!anyContains(findings, QStringLiteral("no author")), qPrintable(findings.join('\n')));

        const QJsonObject written = gltfJson(out);
        const QJsonObject extensions = extensionsOf(written);
        QCOMPARE(extensions.keys(), QStringList{vrmBlockName(!fromVrm1)}); // one version, nothing of the other
        QCOMPARE(written.value(QStringLiteral("extensionsUsed")).toArray(), QJsonArray{vrmBlockName(!fromVrm1)});
        for (const QJsonValue& node : written.value(QStringLiteral("nodes")).toArray())
            QVERIFY(!node.toObject().contains(QStringLiteral("extensions")));
        QVERIFY(
            !written.value(QStringLiteral("materials")).toArray()[0].toObject().contains(QStringLiteral("extensions")));
        QCOMPARE(written.value(QStringLiteral("extras")), gltfJson(in).value(QStringLiteral("extras")));

        const QJsonObject block = extensions.value(vrmBlockName(!fromVrm1)).toObject();
        const QJsonObject meta = block.value(QStringLiteral("meta")).toObject();
        const QJsonObject sourceMeta = extensionsOf(gltfJson(in))
                                           .value(vrmBlockName(fromVrm1))
                                           .toObject()
                                           .value(QStringLiteral("meta"))
                                           .toObject();
        const VrmFixtureModel fixture = buildVrmFixture(fromVrm1, licence);
        if (fromVrm1) {
            QCOMPARE(meta.value(QStringLiteral("title")).toString(), QStringLiteral("Fixture Girl"));
            QCOMPARE(meta.value(QStringLiteral("author")).toString(), QStringLiteral("Ann Artist, Bob Rigger"));
            QCOMPARE(meta.value(QStringLiteral("version")).toString(), QStringLiteral("2.1"));
            QCOMPARE(meta.value(QStringLiteral("allowedUserName")).toString(), QStringLiteral("Everyone"));
            QCOMPARE(meta.value(QStringLiteral("commercialUssageName")).toString(), QStringLiteral("Disallow"));
            QCOMPARE(meta.value(QStringLiteral("licenseName")).toString(), QStringLiteral("Other"));
            QCOMPARE(meta.value(QStringLiteral("otherLicenseUrl")).toString(),
                     sourceMeta.value(QStringLiteral("licenseUrl")).toString());
            const QJsonArray humanBones =
                block.value(QStringLiteral("humanoid")).toObject().value(QStringLiteral("humanBones")).toArray();
            QCOMPARE(humanBones.size(), qsizetype(46)); // the 45 joints and the jaw off the skin
            for (const QJsonValue& entry : humanBones) {
                const std::optional<HumanBone> bone = parseHumanBone(
                    entry.toObject().value(QStringLiteral("bone")).toString().toStdString(), HumanBoneNaming::Vrm0);
                QVERIFY(bone);
                QCOMPARE(entry.toObject().value(QStringLiteral("node")).toInt(),
                         fixture.nodeOf[std::size_t(toIndex(*bone))]);
            }
        } else {
            QCOMPARE(meta.value(QStringLiteral("name")).toString(), QStringLiteral("Fixture Boy"));
            QCOMPARE(meta.value(QStringLiteral("authors")).toArray(), QJsonArray{QStringLiteral("Carla Modeller")});
            QCOMPARE(meta.value(QStringLiteral("references")).toArray(),
                     QJsonArray{QStringLiteral("https://example.org/ref")});
            QCOMPARE(meta.value(QStringLiteral("avatarPermission")).toString(), QStringLiteral("everyone"));
            QCOMPARE(meta.value(QStringLiteral("commercialUsage")).toString(), QStringLiteral("personalProfit"));
            QCOMPARE(meta.value(QStringLiteral("modification")).toString(),
                     QStringLiteral("allowModificationRedistribution"));
            QCOMPARE(meta.value(QStringLiteral("licenseUrl")).toString(),
                     QStringLiteral("https://vrm.dev/licenses/1.0/"));
            QCOMPARE(block.value(QStringLiteral("specVersion")).toString(), QStringLiteral("1.0"));
            const QJsonObject humanBones =
                block.value(QStringLiteral("humanoid")).toObject().value(QStringLiteral("humanBones")).toObject();
            QCOMPARE(humanBones.size(), qsizetype(45));
            for (const QString& key : humanBones.keys()) {
                const std::optional<HumanBone> bone = parseHumanBone(key.toStdString(), HumanBoneNaming::Vrm1);
                QVERIFY(bone);
                QCOMPARE(humanBones.value(key).toObject(),
                         (QJsonObject{{QStringLiteral("node"), fixture.nodeOf[std::size_t(toIndex(*bone))]}}));
            }
        }
        verifyValidGltf(out);
    }

    void metaOverridesOnlyWhenGiven_data()
    {
        QTest::addColumn<bool>("vrm1");
        QTest::addColumn<QString>("option");
        QTest::addColumn<QString>("field");
        QTest::addColumn<QJsonValue>("expected");
        QTest::newRow("1.0 author") << true << "--vrm-author"
                                    << "authors" << QJsonValue(QJsonArray{QStringLiteral("Dana New")});
        QTest::newRow("1.0 name") << true << "--vrm-name"
                                  << "name" << QJsonValue(QStringLiteral("Dana New"));
        QTest::newRow("0.x author") << false << "--vrm-author"
                                    << "author" << QJsonValue(QStringLiteral("Dana New"));
        QTest::newRow("0.x name") << false << "--vrm-name"
                                  << "title" << QJsonValue(QStringLiteral("Dana New"));
    }
    void metaOverridesOnlyWhenGiven()
    {
        QFETCH(bool, vrm1);
        QFETCH(QString, option);
        QFETCH(QString, field);
        QFETCH(QJsonValue, expected);
        const QString in = writeFixture(QStringLiteral("meta%1.vrm").arg(vrm1), vrm1,
                                        vrm1 ? QStringLiteral("allowModification") : QStringLiteral("CC_BY"));
        const QString out = outPath(QStringLiteral("meta%1.out.vrm").arg(vrm1));
        const CliRun run = runCli({QStringLiteral("map"), in, QStringLiteral("--write-vrm"), out,
                                   QStringLiteral("--vrm-version"), vrm1 ? QStringLiteral("1") : QStringLiteral("0"),
                                   option, QStringLiteral("Dana New"), QStringLiteral("--json")});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        QVERIFY(!anyContains(findingsOf(run), QStringLiteral("VRM meta:")));
        QJsonObject meta = extensionsOf(gltfJson(out)).value(vrmBlockName(vrm1)).toObject().value("meta").toObject();
        QJsonObject sourceMeta =
            extensionsOf(gltfJson(in)).value(vrmBlockName(vrm1)).toObject().value("meta").toObject();
        QCOMPARE(meta.value(field), expected);
        meta.remove(field);
        sourceMeta.remove(field);
        QCOMPARE(meta, sourceMeta); // every other field as the file had it
    }

    void forbiddenModificationIsRefused_data()
    {
        QTest::addColumn<bool>("vrm1");
        QTest::addColumn<QString>("licence");
        QTest::addColumn<QStringList>("arguments"); // @IN@ and @OUT@ are replaced
        QTest::addColumn<QString>("words");
        const QStringList vrm{"map", "@IN@", "--write-vrm", "@OUT@", "--json"};
        const QStringList vrm0{"map", "@IN@", "--write-vrm", "@OUT@", "--vrm-version", "0", "--json"};
        const QStringList extras{"map", "@IN@", "--write-extras", "@OUT@", "--json"};
        const QStringList optimize{"optimize", "@IN@", "-o", "@OUT@"};
        QTest::newRow("1.0 prohibited, --write-vrm") << true << "prohibited" << vrm << "(modification 'prohibited')";
        QTest::newRow("1.0 absent, --write-vrm")
            << true << "" << vrm << "(modification absent, which VRM 1.0 reads as 'prohibited')";
        QTest::newRow("1.0 prohibited, to 0.x") << true << "prohibited" << vrm0 << "'prohibited'";
        QTest::newRow("1.0 prohibited, --write-extras") << true << "prohibited" << extras << "'prohibited'";
        QTest::newRow("1.0 prohibited, optimize") << true << "prohibited" << optimize << "'prohibited'";
        QTest::newRow("0.x CC_BY_ND, --write-vrm")
            << false << "CC_BY_ND" << vrm0 << "(licenseName 'CC_BY_ND' (no derivatives))";
        QTest::newRow("0.x CC_BY_NC_ND, --write-extras") << false << "CC_BY_NC_ND" << extras << "'CC_BY_NC_ND'";
        QTest::newRow("0.x CC_BY_ND, optimize") << false << "CC_BY_ND" << optimize << "'CC_BY_ND'";
    }
    void forbiddenModificationIsRefused()
    {
        QFETCH(bool, vrm1);
        QFETCH(QString, licence);
        QFETCH(QStringList, arguments);
        QFETCH(QString, words);
        const QString folder =
            outPath(QString::fromLatin1(QTest::currentDataTag()).replace(QRegularExpression("\\W"), "_"));
        QVERIFY(QDir().mkpath(folder));
        const QString in = QDir(folder).filePath(QStringLiteral("licensed.vrm"));
        QVERIFY(writeFile(in, buildVrmFixture(vrm1, licence).glb()));
        const QByteArray before = readAll(in);
        const QString out = QDir(folder).filePath(QStringLiteral("copy.glb"));
        arguments.replaceInStrings(QStringLiteral("@IN@"), in);
        arguments.replaceInStrings(QStringLiteral("@OUT@"), out);

        const CliRun refused = runCli(arguments);
        QCOMPARE(refused.exitCode, 3);
        verifyOneErrorLine(refused, QStringLiteral("licensed.vrm"));
        verifyOneErrorLine(refused, QStringLiteral("the model's VRM licence forbids modifying it"));
        verifyOneErrorLine(refused, words);
        verifyOneErrorLine(refused, QStringLiteral("(--force writes it anyway)"));
        QVERIFY(refused.out.isEmpty());
        QCOMPARE(readAll(in), before);
        QCOMPARE(QDir(folder).entryList(QDir::Files | QDir::Hidden), QStringList{QStringLiteral("licensed.vrm")});

        const CliRun forced = runCli(arguments << QStringLiteral("--force"));
        QVERIFY2(forced.exitCode == 0, forced.err.constData());
        QCOMPARE(readAll(in), before);
        QVERIFY(QFile::exists(out));
        const QString said =
            arguments.front() == QLatin1String("map") ? findingsOf(forced).join('\n') : QString::fromUtf8(forced.err);
        QVERIFY2(said.contains(QStringLiteral("forbids modifying it")) && said.contains(words) &&
                     said.contains(QStringLiteral("written anyway (--force)")),
                 qPrintable(said));
        QCOMPARE(said.count(QStringLiteral("written anyway")), 1);
    }

    void optimizeKeepsVrmBlocks_data()
    {
        QTest::addColumn<bool>("vrm1");
        QTest::addColumn<QString>("output");
        QTest::newRow("1.0 to .glb") << true << "opt1.glb";
        QTest::newRow("1.0 to .gltf") << true << "opt1.gltf";
        QTest::newRow("0.x to .glb") << false << "opt0.glb";
    }
    void optimizeKeepsVrmBlocks()
    {
        QFETCH(bool, vrm1);
        QFETCH(QString, output);
        const QString in = writeFixture(QStringLiteral("optimize%1.vrm").arg(vrm1), vrm1,
                                        vrm1 ? QStringLiteral("allowModification") : QStringLiteral("CC_BY"));
        const QByteArray before = readAll(in);
        const QString out = outPath(output);
        const CliRun run = runCli({QStringLiteral("optimize"), in, QStringLiteral("-o"), out});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        QVERIFY2(run.err.isEmpty(), run.err.constData());
        QCOMPARE(readAll(in), before);
        verifyVrmBlocksKept(in, out);
        verifyValidGltf(out);
    }

    void optimizeStillRefusedIsInvalidInput()
    {
        // An extension the writer's compaction cannot vouch for is still refused, as invalid input (1 is a write
        // failure).
        VrmFixtureModel fixture = buildVrmFixture(true, QStringLiteral("allowModification"));
        QJsonArray used = fixture.json.value(QStringLiteral("extensionsUsed")).toArray();
        used.append(QStringLiteral("VRMC_springBone_extended_collider"));
        fixture.json[QStringLiteral("extensionsUsed")] = used;
        const QString in = outPath(QStringLiteral("extended.vrm"));
        QVERIFY(writeFile(in, fixture.glb()));
        const QString out = outPath(QStringLiteral("extended.out.glb"));
        const CliRun run = runCli({QStringLiteral("optimize"), in, QStringLiteral("-o"), out});
        QCOMPARE(run.exitCode, 3);
        verifyOneErrorLine(run, QStringLiteral("extension VRMC_springBone_extended_collider"));
        QVERIFY(!QFile::exists(out));
    }
};

QTEST_GUILESS_MAIN(TestCliMapVrm)
#include "test_cli_map_vrm.moc"
