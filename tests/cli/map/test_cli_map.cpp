// rigscope-cli map as a program: usage errors, unreadable inputs, unwritable outputs, the JSON shape,
// profiles (apply, export, round trip) and node extras. Checks that depend on what the mapper chooses are
// avoided: profile entries decide the types where exact values are compared.

#include <tiny_gltf.h>

#include "core/io/gltf_document.h"
#include "core/profile/mapping_extras.h"
#include "core/profile/vrm_humanoid.h"
#include "core/profile/profile_json.h"
#include "tests/core/profile/skinned_fixture.h"
#include "tests/support/test_support.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSet>
#include <QTemporaryDir>

#include <functional>

using namespace rigscope;
using namespace rigscope::test;

namespace {

const QString kPrefix = QStringLiteral("mixamorig:");

QString writeRig(const QString& folder, const QString& fileName,
                 const std::function<void(tinygltf::Model&, const SkinnedFixture&)>& edit = {})
{
    FixtureBuilder builder;
    const SkinnedFixture fixture = buildSkinnedFixture(builder, humanoidJoints(kPrefix.toStdString()));
    if (edit)
        edit(builder.model(), fixture);
    const QString path = QDir(folder).filePath(fileName);
    if (!builder.writeGlb(path))
        qFatal("cannot write %s", qPrintable(path));
    return path;
}

QString writeText(const QString& folder, const QString& fileName, const QByteArray& text)
{
    const QString path = QDir(folder).filePath(fileName);
    if (!writeFile(path, text))
        qFatal("cannot write %s", qPrintable(path));
    return path;
}

QJsonObject parseJson(const CliRun& run)
{
    QJsonParseError error;
    const QJsonDocument document = QJsonDocument::fromJson(run.out, &error);
    if (error.error != QJsonParseError::NoError || !document.isObject())
        return {};
    return document.object();
}

QStringList typesOf(const QJsonObject& root)
{
    QStringList types;
    for (const QJsonValue& bone : root.value(QStringLiteral("bones")).toArray())
        types << (bone.toObject().value(QStringLiteral("type")).isNull()
                      ? QString()
                      : bone.toObject().value(QStringLiteral("type")).toString());
    return types;
}

QJsonObject boneNamed(const QJsonObject& root, const QString& name)
{
    for (const QJsonValue& bone : root.value(QStringLiteral("bones")).toArray()) {
        if (bone.toObject().value(QStringLiteral("name")).toString() == name)
            return bone.toObject();
    }
    return {};
}

// A profile for the fixture rig under another namespace, written by hand.
QByteArray handProfile(const QString& bonesJson)
{
    return QByteArray(R"({"format": "rigscope-mapping-profile", "version": 1,
        "rig": {"file": "other.glb", "jointCount": 3, "jointNamesHash": "0000000000000000"},
        "algorithm": "smart", "bones": [)") +
           bonesJson.toUtf8() + "]}";
}

void verifyOneErrorLine(const CliRun& run, const QString& mustContain)
{
    QVERIFY2(run.finished, "rigscope-cli crashed or timed out");
    const QString err = QString::fromUtf8(run.err);
    QVERIFY2(err.startsWith(QStringLiteral("rigscope-cli: ")), qPrintable(err));
    QVERIFY2(err.count(QLatin1Char('\n')) == 1 && err.endsWith(QLatin1Char('\n')), qPrintable(err));
    QVERIFY2(err.contains(mustContain), qPrintable(QStringLiteral("'%1' lacks '%2'").arg(err, mustContain)));
    QVERIFY2(run.out.isEmpty(), run.out.constData());
}

} // namespace

class TestCliMap : public QObject {
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_rig;

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_rig = writeRig(m_dir.path(), QStringLiteral("rig.glb"));
    }

    void help()
    {
        const CliRun run = runCli({QStringLiteral("map"), QStringLiteral("--help")});
        QCOMPARE(run.exitCode, 0);
        for (const char* option : {"--algorithm", "--profile", "--export-profile", "--write-extras", "--json"})
            QVERIFY2(run.out.contains(option), option);
    }

    void usageErrors_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QString>("message");
        const QString rig = QStringLiteral("@RIG@");
        QTest::newRow("no file") << QStringList{} << "map: expected exactly one FILE, got 0";
        QTest::newRow("unknown algorithm")
            << QStringList{rig, "--algorithm", "neural"} << "map: unknown algorithm 'neural' (expected smart or meep)";
        QTest::newRow("algorithm wrong case")
            << QStringList{rig, "--algorithm", "Smart"} << "unknown algorithm 'Smart'";
        QTest::newRow("unknown option") << QStringList{rig, "--bogus"} << "bogus";
        QTest::newRow("option without value") << QStringList{rig, "--profile"} << "profile";
        QTest::newRow("empty export name")
            << QStringList{rig, "--export-profile="} << "map: --export-profile needs a file name";
        QTest::newRow("empty extras name")
            << QStringList{rig, "--write-extras="} << "map: --write-extras needs a file name";
        QTest::newRow("profile onto the input")
            << QStringList{rig, "--export-profile", rig} << "@RIG@: refusing to write: it is the input '@RIG@'";
        QTest::newRow("extras onto the input")
            << QStringList{rig, "--write-extras", rig} << "@RIG@: refusing to write: it is the input '@RIG@'";
        QTest::newRow("extras onto the input, spelled otherwise")
            << QStringList{rig, "--write-extras", "@DIR@/sub/../rig.glb"} << "refusing to write: it is the input";
        QTest::newRow("both outputs the same")
            << QStringList{rig, "--export-profile", "@DIR@/x", "--write-extras", "@DIR@/x"}
            << "map: two outputs name the same file";
    }
    void usageErrors()
    {
        QFETCH(QStringList, arguments);
        QFETCH(QString, message);
        QVERIFY(QDir(m_dir.path()).mkpath(QStringLiteral("sub")));
        QStringList args{QStringLiteral("map")};
        for (QString a : arguments)
            args << a.replace(QStringLiteral("@RIG@"), m_rig).replace(QStringLiteral("@DIR@"), m_dir.path());
        message.replace(QStringLiteral("@RIG@"), m_rig);
        const CliRun run = runCli(args);
        QCOMPARE(run.exitCode, 2);
        verifyOneErrorLine(run, message);
        QVERIFY(!QFileInfo::exists(QDir(m_dir.path()).filePath(QStringLiteral("x"))));
    }

    void unreadableInputs_data()
    {
        QTest::addColumn<QString>("model");         // file name in the temp folder, or @RIG@
        QTest::addColumn<QByteArray>("modelBytes"); // written when not empty
        QTest::addColumn<QString>("profile");       // file name, or empty for none
        QTest::addColumn<QByteArray>("profileBytes");
        QTest::addColumn<QString>("message"); // besides the file's name
        QTest::newRow("missing model") << "missing.glb" << QByteArray() << "" << QByteArray() << "missing.glb";
        QTest::newRow("model not glTF") << "text.glb" << QByteArray("hello, world") << "" << QByteArray() << "text.glb";
        QTest::newRow("model truncated GLB")
            << "cut.glb" << QByteArray("glTF\x02\x00\x00\x00", 8) << "" << QByteArray() << "cut.glb";
        QTest::newRow("missing profile") << "@RIG@" << QByteArray() << "nope.json" << QByteArray()
                                         << "nope.json: cannot read";
        QTest::newRow("profile not JSON")
            << "@RIG@" << QByteArray() << "bad.json" << QByteArray("{\"format\": ") << "bad.json: offset ";
        QTest::newRow("profile of a newer version")
            << "@RIG@" << QByteArray() << "v9.json"
            << QByteArray(R"({"format": "rigscope-mapping-profile", "version": 9})")
            << "v9.json: version: version 9 is newer than this build reads";
        QTest::newRow("profile with an unknown type")
            << "@RIG@" << QByteArray() << "type.json"
            << handProfile(R"({"name": "Hips", "type": "pelvis", "setByHand": false})")
            << "type.json: bones[0].type: unknown bone type 'pelvis'";
        QTest::newRow("profile is the model") << "@RIG@" << QByteArray() << "@RIG@" << QByteArray() << "rig.glb";
    }
    void unreadableInputs()
    {
        QFETCH(QString, model);
        QFETCH(QByteArray, modelBytes);
        QFETCH(QString, profile);
        QFETCH(QByteArray, profileBytes);
        QFETCH(QString, message);
        const QString modelPath = model == QStringLiteral("@RIG@") ? m_rig : QDir(m_dir.path()).filePath(model);
        if (!modelBytes.isEmpty())
            writeText(m_dir.path(), model, modelBytes);
        QStringList args{QStringLiteral("map"), modelPath};
        if (!profile.isEmpty()) {
            const QString profilePath =
                profile == QStringLiteral("@RIG@") ? m_rig : QDir(m_dir.path()).filePath(profile);
            if (!profileBytes.isEmpty())
                writeText(m_dir.path(), profile, profileBytes);
            args << QStringLiteral("--profile") << profilePath;
        }
        const CliRun run = runCli(args);
        QCOMPARE(run.exitCode, 3);
        verifyOneErrorLine(run, message);
    }

    void extrasOnAModelThatCannotTakeThem_data()
    {
        QTest::addColumn<int>("variant");
        QTest::addColumn<QString>("message");
        QTest::newRow("joint extras not an object") << 0 << "nodes[0].extras: is a string, not an object";
        QTest::newRow("no skin") << 1 << "no skin to write a mapping onto";
    }
    void extrasOnAModelThatCannotTakeThem()
    {
        QFETCH(int, variant);
        QFETCH(QString, message);
        QString path;
        if (variant == 0) {
            path = writeRig(m_dir.path(), QStringLiteral("stringextras.glb"),
                            [](tinygltf::Model& model, const SkinnedFixture& fixture) {
                                model.nodes[std::size_t(fixture.jointNodes[0])].extras =
                                    tinygltf::Value(std::string("keep me"));
                            });
        } else {
            FixtureBuilder builder;
            builder.addNode("just a node");
            builder.addFloats({0.0f}, TINYGLTF_TYPE_SCALAR); // a GLB needs a non-empty BIN chunk
            path = QDir(m_dir.path()).filePath(QStringLiteral("noskin.glb"));
            QVERIFY(builder.writeGlb(path));
        }
        const QString out = QDir(m_dir.path()).filePath(QStringLiteral("never.glb"));
        // The profile makes sure the joint with string extras gets a type, whatever the mapper thinks.
        const QString profile =
            writeText(m_dir.path(), QStringLiteral("hips.json"),
                      handProfile(R"({"name": "mixamorig:Hips", "type": "hips", "setByHand": true})"));
        const CliRun run = runCli(
            {QStringLiteral("map"), path, QStringLiteral("--profile"), profile, QStringLiteral("--write-extras"), out});
        QCOMPARE(run.exitCode, 3);
        verifyOneErrorLine(run, message);
        QVERIFY(run.err.contains(QFileInfo(path).fileName().toUtf8()));
        QVERIFY(!QFileInfo::exists(out));
    }

    void unwritableOutputs_data()
    {
        QTest::addColumn<QString>("option");
        QTest::newRow("profile") << "--export-profile";
        QTest::newRow("extras") << "--write-extras";
    }
    void unwritableOutputs()
    {
        QFETCH(QString, option);
        const QString out = QDir(m_dir.path()).filePath(QStringLiteral("no/such/folder/out.glb"));
        const CliRun run = runCli({QStringLiteral("map"), m_rig, option, out, QStringLiteral("--json")});
        QCOMPARE(run.exitCode, 1);
        verifyOneErrorLine(run, out);
    }

    void jsonShape_data()
    {
        QTest::addColumn<QString>("algorithm");
        QTest::newRow("default") << "";
        QTest::newRow("smart") << "smart";
        QTest::newRow("meep") << "meep";
    }
    void jsonShape()
    {
        QFETCH(QString, algorithm);
        QStringList args{QStringLiteral("map"), m_rig, QStringLiteral("--json")};
        if (!algorithm.isEmpty())
            args << QStringLiteral("--algorithm") << algorithm;
        const CliRun run = runCli(args);
        QCOMPARE(run.exitCode, 0);
        QVERIFY2(run.err.isEmpty(), run.err.constData());
        const QJsonObject root = parseJson(run);
        QVERIFY2(!root.isEmpty(), run.out.constData());
        QCOMPARE(root.value(QStringLiteral("file")).toString(), m_rig);
        QCOMPARE(root.value(QStringLiteral("algorithm")).toString(),
                 algorithm.isEmpty() ? QStringLiteral("smart") : algorithm);
        QVERIFY(!root.contains(QStringLiteral("profile")));

        const std::vector<FixtureJoint> joints = humanoidJoints(kPrefix.toStdString());
        const QJsonArray bones = root.value(QStringLiteral("bones")).toArray();
        QCOMPARE(bones.size(), qsizetype(joints.size()));
        QSet<QString> typed;
        const QSet<QString> allTypes = [] {
            QSet<QString> all;
            for (HumanoidBoneType type : allHumanoidBoneTypes())
                all.insert(QString::fromUtf8(toString(type).data(), qsizetype(toString(type).size())));
            return all;
        }();
        for (qsizetype i = 0; i < bones.size(); ++i) {
            const QJsonObject bone = bones[i].toObject();
            QCOMPARE(bone.value(QStringLiteral("index")).toInt(-1), int(i));
            QCOMPARE(bone.value(QStringLiteral("name")).toString(),
                     QString::fromStdString(joints[std::size_t(i)].name));
            const QJsonValue type = bone.value(QStringLiteral("type"));
            QVERIFY(type.isString() || type.isNull());
            const QJsonValue confidence = bone.value(QStringLiteral("confidence"));
            QVERIFY(confidence.isDouble());
            QVERIFY(confidence.toDouble() >= 0.0 && confidence.toDouble() <= 1.0);
            if (type.isString()) {
                QVERIFY2(allTypes.contains(type.toString()), qPrintable(type.toString()));
                QVERIFY2(!typed.contains(type.toString()), "a type is given to two bones");
                typed.insert(type.toString());
            } else {
                QCOMPARE(confidence.toDouble(), 0.0);
            }
        }
        QSet<QString> missing;
        for (const QJsonValue& type : root.value(QStringLiteral("missing")).toArray()) {
            QVERIFY(allTypes.contains(type.toString()));
            missing.insert(type.toString());
        }
        QVERIFY(!missing.intersects(typed));
        QCOMPARE(missing.size() + typed.size(), qsizetype(allTypes.size()));
        QVERIFY(root.value(QStringLiteral("findings")).isArray());
        for (const QJsonValue& finding : root.value(QStringLiteral("findings")).toArray())
            QVERIFY(finding.isString() && !finding.toString().isEmpty());
    }

    void humanTable()
    {
        const CliRun run = runCli({QStringLiteral("map"), m_rig});
        QCOMPARE(run.exitCode, 0);
        const QString out = QString::fromUtf8(run.out);
        QVERIFY2(out.startsWith(m_rig + QStringLiteral(": skin 0, 24 joints, algorithm smart\n")), qPrintable(out));
        QVERIFY(out.contains(QStringLiteral("mixamorig:LeftForeArm")));
        QVERIFY(out.contains(QStringLiteral("\nmissing: ")));
        QCOMPARE(out.count(QLatin1Char('\n')) >= 24 + 3, true);
    }

    void modelWithoutSkins()
    {
        FixtureBuilder builder;
        builder.addNode("just a node");
        builder.addFloats({0.0f}, TINYGLTF_TYPE_SCALAR); // a GLB needs a non-empty BIN chunk
        const QString path = QDir(m_dir.path()).filePath(QStringLiteral("plain.glb"));
        QVERIFY(builder.writeGlb(path));
        const CliRun run = runCli({QStringLiteral("map"), path, QStringLiteral("--json")});
        QCOMPARE(run.exitCode, 0);
        const QJsonObject root = parseJson(run);
        QVERIFY(root.value(QStringLiteral("bones")).toArray().isEmpty());
        QCOMPARE(root.value(QStringLiteral("missing")).toArray().size(), qsizetype(kHumanoidBoneTypeCount));
        const CliRun table = runCli({QStringLiteral("map"), path});
        QCOMPARE(table.exitCode, 0);
        QVERIFY(table.out.contains("no skin, nothing to map"));
    }

    void profileFromAnotherNamespace()
    {
        const QString profile = writeText(m_dir.path(), QStringLiteral("other.json"), handProfile(QStringLiteral(R"(
            {"name": "other:Hips", "type": "hips", "setByHand": true},
            {"name": "other:LeftArm", "type": "upper-arm-left", "setByHand": false},
            {"name": "other:Spine", "type": null, "setByHand": true},
            {"name": "other:Wing", "type": "toe-left", "setByHand": false})")));
        const CliRun run =
            runCli({QStringLiteral("map"), m_rig, QStringLiteral("--profile"), profile, QStringLiteral("--json")});
        QCOMPARE(run.exitCode, 0);
        const QJsonObject root = parseJson(run);
        const QJsonObject report = root.value(QStringLiteral("profile")).toObject();
        QCOMPARE(report.value(QStringLiteral("file")).toString(), profile);
        QCOMPARE(report.value(QStringLiteral("applied")).toInt(), 3);
        QCOMPARE(report.value(QStringLiteral("unmatched")).toArray(), QJsonArray{QStringLiteral("other:Wing")});
        QCOMPARE(report.value(QStringLiteral("sameRig")).toBool(true), false);
        const QJsonObject hips = boneNamed(root, kPrefix + QStringLiteral("Hips"));
        QCOMPARE(hips.value(QStringLiteral("type")).toString(), QStringLiteral("hips"));
        QCOMPARE(hips.value(QStringLiteral("confidence")).toDouble(), 1.0);
        QCOMPARE(hips.value(QStringLiteral("setByHand")).toBool(), true);
        QCOMPARE(boneNamed(root, kPrefix + QStringLiteral("LeftArm")).value(QStringLiteral("type")).toString(),
                 QStringLiteral("upper-arm-left"));
        QVERIFY(boneNamed(root, kPrefix + QStringLiteral("Spine")).value(QStringLiteral("type")).isNull());
        // Every conflict the mapper could cause here is a type moved to the profile's bone.
        for (const QJsonValue& conflict : report.value(QStringLiteral("conflicts")).toArray())
            QVERIFY2(conflict.toString().startsWith(QStringLiteral("type '")), qPrintable(conflict.toString()));
        bool summarised = false;
        for (const QJsonValue& finding : root.value(QStringLiteral("findings")).toArray())
            summarised = summarised ||
                         finding.toString().startsWith(QStringLiteral("profile: 3 entries applied, 1 matched no bone"));
        QVERIFY(summarised);
        QVERIFY(!root.value(QStringLiteral("missing")).toArray().contains(QStringLiteral("hips")));
    }

    void profileConflictIsReported()
    {
        const QString profile = writeText(m_dir.path(), QStringLiteral("twice.json"), handProfile(QStringLiteral(R"(
            {"name": "a:Hips", "type": "hips", "setByHand": false},
            {"name": "b:Hips", "type": "spine", "setByHand": false})")));
        const CliRun run =
            runCli({QStringLiteral("map"), m_rig, QStringLiteral("--profile"), profile, QStringLiteral("--json")});
        QCOMPARE(run.exitCode, 0);
        const QJsonObject report = parseJson(run).value(QStringLiteral("profile")).toObject();
        QCOMPARE(report.value(QStringLiteral("applied")).toInt(), 0);
        const QJsonArray conflicts = report.value(QStringLiteral("conflicts")).toArray();
        QCOMPARE(conflicts.size(), 1);
        QVERIFY2(conflicts[0].toString().startsWith(QStringLiteral("bone 'mixamorig:Hips' is claimed by several")),
                 qPrintable(conflicts[0].toString()));
        // The table mentions it too.
        const CliRun table = runCli({QStringLiteral("map"), m_rig, QStringLiteral("--profile"), profile});
        QCOMPARE(table.exitCode, 0);
        QVERIFY(table.out.contains("finding: profile conflict: bone 'mixamorig:Hips'"));
    }

    void exportThenReapply()
    {
        const QString profile = QDir(m_dir.path()).filePath(QStringLiteral("exported.json"));
        const CliRun first = runCli(
            {QStringLiteral("map"), m_rig, QStringLiteral("--export-profile"), profile, QStringLiteral("--json")});
        QCOMPARE(first.exitCode, 0);
        const QJsonObject mapped = parseJson(first);

        const Result<MappingProfile> imported = importMappingProfile(profile.toStdString());
        QVERIFY2(imported.ok(), imported.ok() ? "" : imported.error().toString().c_str());
        const std::vector<FixtureJoint> joints = humanoidJoints(kPrefix.toStdString());
        std::vector<std::string> names;
        for (const FixtureJoint& joint : joints)
            names.push_back(joint.name);
        QCOMPARE(imported->rig.file, std::string("rig.glb"));
        QCOMPARE(imported->rig.jointCount, int(joints.size()));
        QCOMPARE(imported->rig.jointNamesHash, jointNamesHash(names));
        QCOMPARE(imported->algorithm, MappingAlgorithm::Smart);
        QCOMPARE(imported->bones.size(), joints.size());
        const QStringList types = typesOf(mapped);
        for (std::size_t i = 0; i < joints.size(); ++i) {
            QCOMPARE(imported->bones[i].name, names[i]);
            const std::optional<HumanoidBoneType> type = imported->bones[i].type;
            QCOMPARE(type ? QString::fromUtf8(toString(*type).data(), qsizetype(toString(*type).size())) : QString(),
                     types[qsizetype(i)]);
        }

        const CliRun again =
            runCli({QStringLiteral("map"), m_rig, QStringLiteral("--profile"), profile, QStringLiteral("--json")});
        QCOMPARE(again.exitCode, 0);
        const QJsonObject reapplied = parseJson(again);
        const QJsonObject report = reapplied.value(QStringLiteral("profile")).toObject();
        QCOMPARE(report.value(QStringLiteral("applied")).toInt(), int(joints.size()));
        QVERIFY(report.value(QStringLiteral("unmatched")).toArray().isEmpty());
        QVERIFY(report.value(QStringLiteral("conflicts")).toArray().isEmpty());
        QCOMPARE(report.value(QStringLiteral("sameRig")).toBool(), true);
        QCOMPARE(typesOf(reapplied), types);

        // Exporting over an existing profile replaces it.
        const CliRun meep = runCli({QStringLiteral("map"), m_rig, QStringLiteral("--algorithm"), QStringLiteral("meep"),
                                    QStringLiteral("--export-profile"), profile});
        QCOMPARE(meep.exitCode, 0);
        QCOMPARE(importMappingProfile(profile.toStdString())->algorithm, MappingAlgorithm::Meep);
    }

    void writeExtras_data()
    {
        QTest::addColumn<QString>("fileName");
        QTest::newRow("glb") << "extras.glb";
        QTest::newRow("gltf") << "extras.gltf";
    }
    void writeExtras()
    {
        QFETCH(QString, fileName);
        const QString out = QDir(m_dir.path()).filePath(fileName);
        const CliRun run =
            runCli({QStringLiteral("map"), m_rig, QStringLiteral("--write-extras"), out, QStringLiteral("--json")});
        QCOMPARE(run.exitCode, 0);
        const QStringList types = typesOf(parseJson(run));
        const Result<GltfDocument> document = readGltfDocument(out.toStdString());
        QVERIFY2(document.ok(), document.ok() ? "" : document.error().toString().c_str());
        const Result<std::vector<std::optional<HumanoidBoneType>>> extras = readMappingExtras(*document, 0);
        QVERIFY(extras.ok());
        QCOMPARE(qsizetype(extras->size()), types.size());
        for (std::size_t i = 0; i < extras->size(); ++i) {
            const std::optional<HumanoidBoneType> type = (*extras)[i];
            QCOMPARE(type ? QString::fromUtf8(toString(*type).data(), qsizetype(toString(*type).size())) : QString(),
                     types[qsizetype(i)]);
        }
        const Result<GltfDocument> original = readGltfDocument(m_rig.toStdString());
        QVERIFY(original.ok());
        QCOMPARE(document->model->nodes.size(), original->model->nodes.size());
        QCOMPARE(document->model->animations.size(), original->model->animations.size());
        QCOMPARE(document->model->meshes.size(), original->model->meshes.size());
    }

    // A copy with boneType extras is a mapping source for --profile; a glTF with neither a VRM humanoid nor extras
    // is refused in one line.
    void extrasCopyIsAProfile()
    {
        const QString out = QDir(m_dir.path()).filePath(QStringLiteral("as_profile.glb"));
        const CliRun written =
            runCli({QStringLiteral("map"), m_rig, QStringLiteral("--write-extras"), out, QStringLiteral("--json")});
        QCOMPARE(written.exitCode, 0);
        const CliRun mapped =
            runCli({QStringLiteral("map"), m_rig, QStringLiteral("--profile"), out, QStringLiteral("--json")});
        QCOMPARE(mapped.exitCode, 0);
        QCOMPARE(typesOf(parseJson(mapped)), typesOf(parseJson(written)));
        const CliRun refused = runCli({QStringLiteral("map"), m_rig, QStringLiteral("--profile"), m_rig});
        QCOMPARE(refused.exitCode, 3);
        verifyOneErrorLine(refused, QStringLiteral("without a VRM humanoid (VRMC_vrm or VRM) or boneType extras"));
    }

    void soldierProfileOntoXbot()
    {
        RIGSCOPE_REQUIRE_ASSET(soldier, "Soldier.glb");
        RIGSCOPE_REQUIRE_ASSET(xbot, "Xbot.glb");
        const QString profile = QDir(m_dir.path()).filePath(QStringLiteral("soldier.json"));
        const CliRun exported = runCli(
            {QStringLiteral("map"), soldier, QStringLiteral("--export-profile"), profile, QStringLiteral("--json")});
        QCOMPARE(exported.exitCode, 0);
        const QJsonObject soldierMap = parseJson(exported);
        const CliRun applied =
            runCli({QStringLiteral("map"), xbot, QStringLiteral("--profile"), profile, QStringLiteral("--json")});
        QCOMPARE(applied.exitCode, 0);
        const QJsonObject xbotMap = parseJson(applied);
        const QJsonObject report = xbotMap.value(QStringLiteral("profile")).toObject();
        // Every Soldier joint name exists in the X Bot (which has more fingers and end bones).
        QCOMPARE(report.value(QStringLiteral("applied")).toInt(), 49);
        QVERIFY(report.value(QStringLiteral("unmatched")).toArray().isEmpty());
        QCOMPARE(report.value(QStringLiteral("sameRig")).toBool(true), false);
        for (const QJsonValue& bone : soldierMap.value(QStringLiteral("bones")).toArray()) {
            const QString name = bone.toObject().value(QStringLiteral("name")).toString();
            QCOMPARE(boneNamed(xbotMap, name).value(QStringLiteral("type")),
                     bone.toObject().value(QStringLiteral("type")));
        }
    }

    void writeVrm_data()
    {
        QTest::addColumn<QString>("version");
        QTest::addColumn<int>("expected"); // VrmVersion
        QTest::newRow("1.0") << "1" << int(VrmVersion::V1);
        QTest::newRow("0.x") << "0" << int(VrmVersion::V0);
    }
    void writeVrm()
    {
        QFETCH(QString, version);
        QFETCH(int, expected);
        const QString out = QDir(m_dir.path()).filePath(QStringLiteral("rig%1.vrm").arg(version));
        const CliRun run =
            runCli({QStringLiteral("map"), m_rig, QStringLiteral("--write-vrm"), out, QStringLiteral("--vrm-version"),
                    version, QStringLiteral("--vrm-name"), QStringLiteral("Fixture"), QStringLiteral("--json")});
        QCOMPARE(run.exitCode, 0);
        const QJsonObject mapped = parseJson(run);
        // Only the licence URL took its default: the finding says so.
        const QJsonArray findings = mapped.value(QStringLiteral("findings")).toArray();
        QVERIFY(findings.contains(QStringLiteral("VRM meta: no author given; used 'unknown' (--vrm-author)")));
        QVERIFY(!findings.contains(QStringLiteral("VRM meta: no name given; used 'rig' (--vrm-name)")));
        QFile file(out);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QVERIFY(file.read(4) == "glTF"); // a .vrm is a binary glTF
        const Result<GltfDocument> document = readGltfDocument(out.toStdString());
        QVERIFY2(document.ok(), document.ok() ? "" : document.error().toString().c_str());
        const Result<std::optional<VrmHumanoid>> humanoid = readVrmHumanoid(*document);
        QVERIFY(humanoid.ok() && humanoid->has_value());
        QCOMPARE(int((*humanoid)->version), expected);
        // Every mapped bone is on the node of the joint we chose.
        int mappedBones = 0;
        for (const QJsonValue& value : mapped.value(QStringLiteral("bones")).toArray()) {
            const QJsonObject bone = value.toObject();
            if (bone.value(QStringLiteral("type")).isNull())
                continue;
            ++mappedBones;
            const std::optional<HumanBone> type =
                parseHumanBone(bone.value(QStringLiteral("type")).toString().toStdString());
            QVERIFY(type);
            const auto it = std::find_if((*humanoid)->bones.begin(), (*humanoid)->bones.end(),
                                         [&](const VrmHumanBoneEntry& e) { return e.bone == *type; });
            QVERIFY(it != (*humanoid)->bones.end());
            QCOMPARE(it->node, bone.value(QStringLiteral("node")).toInt());
        }
        QCOMPARE(qsizetype((*humanoid)->bones.size()), qsizetype(mappedBones));
        // The Khronos validator finds no error in it (when packaging/test.sh names the validator).
        if (const QString validator = qEnvironmentVariable("RIGSCOPE_GLTF_VALIDATOR"); !validator.isEmpty()) {
            QProcess node;
            node.start(QStringLiteral("node"), {validator, out});
            QVERIFY(node.waitForFinished(120000));
            QVERIFY2(node.exitCode() == 0, node.readAllStandardOutput().constData());
        }
        // Opened directly, the .vrm's humanoid is the mapping; as --profile it maps the rig by name.
        const CliRun reopened = runCli({QStringLiteral("map"), out, QStringLiteral("--json")});
        QCOMPARE(reopened.exitCode, 0);
        QVERIFY(QString::fromUtf8(reopened.out)
                    .contains(QStringLiteral("own VRM humanoid declares %1 bones").arg(mappedBones)));
        QVERIFY(QString::fromUtf8(reopened.out).contains(QStringLiteral("disagrees on 0")));
        QCOMPARE(typesOf(parseJson(reopened)), typesOf(mapped));
        const CliRun applied =
            runCli({QStringLiteral("map"), m_rig, QStringLiteral("--profile"), out, QStringLiteral("--json")});
        QCOMPARE(applied.exitCode, 0);
        QCOMPARE(
            parseJson(applied).value(QStringLiteral("profile")).toObject().value(QStringLiteral("applied")).toInt(),
            mappedBones);
        QCOMPARE(typesOf(parseJson(applied)), typesOf(mapped));
    }

    void vrmRefusesMissingRequiredBones()
    {
        // A profile saying the left foot is no humanoid bone: VRM requires one.
        const QString profile = QDir(m_dir.path()).filePath(QStringLiteral("nofoot.json"));
        writeFile(profile, handProfile(QStringLiteral("{ \"name\": \"mixamorig:LeftFoot\", \"type\": null, "
                                                      "\"setByHand\": true }")));
        for (const QString& version : {QStringLiteral("1"), QStringLiteral("0")}) {
            const QString out = QDir(m_dir.path()).filePath(QStringLiteral("nofoot.vrm"));
            const CliRun run = runCli({QStringLiteral("map"), m_rig, QStringLiteral("--profile"), profile,
                                       QStringLiteral("--write-vrm"), out, QStringLiteral("--vrm-version"), version});
            QCOMPARE(run.exitCode, 3);
            verifyOneErrorLine(run, QStringLiteral("requires bones that are not mapped: foot-left"));
            QVERIFY(!QFile::exists(out));
        }
    }

    void engineFormatsMatchGoldenFiles_data()
    {
        QTest::addColumn<QString>("option");
        QTest::addColumn<QString>("golden");
        QTest::newRow("unity") << "--export-unity"
                               << "golden_rig.ht";
        QTest::newRow("godot") << "--export-godot"
                               << "golden_rig.tres";
    }
    void engineFormatsMatchGoldenFiles()
    {
        QFETCH(QString, option);
        QFETCH(QString, golden);
        // The types come from a profile of every joint, so that the golden file does not depend on the mapper.
        const QString profile = QDir(m_dir.path()).filePath(QStringLiteral("all.json"));
        const CliRun exported = runCli({QStringLiteral("map"), m_rig, QStringLiteral("--export-profile"), profile});
        QCOMPARE(exported.exitCode, 0);
        const QString out = QDir(m_dir.path()).filePath(golden);
        const CliRun run = runCli({QStringLiteral("map"), m_rig, QStringLiteral("--profile"), profile, option, out});
        QCOMPARE(run.exitCode, 0);
        QFile actual(out), expected(QStringLiteral(RIGSCOPE_SOURCE_DIR "/tests/cli/map/") + golden);
        QVERIFY(actual.open(QIODevice::ReadOnly));
        const QByteArray bytes = actual.readAll();
        const QByteArray want = expected.open(QIODevice::ReadOnly) ? expected.readAll() : QByteArray();
        if (bytes != want) {
            // Beside the test's working directory in the build tree, never into the sources.
            const QString actualPath = QDir::current().absoluteFilePath(golden + QStringLiteral(".actual"));
            writeFile(actualPath, bytes);
            QFAIL(qPrintable(QStringLiteral("%1 differs from the golden file (see %2)").arg(golden, actualPath)));
        }
        // Read back by content: every type lands on the same joint.
        const CliRun applied = runCli({QStringLiteral("map"), m_rig, QStringLiteral("--ignore-extras"),
                                       QStringLiteral("--profile"), out, QStringLiteral("--json")});
        QCOMPARE(applied.exitCode, 0);
        const QJsonObject report = parseJson(applied).value(QStringLiteral("profile")).toObject();
        QVERIFY(report.value(QStringLiteral("unmatched")).toArray().isEmpty());
        QVERIFY(report.value(QStringLiteral("conflicts")).toArray().isEmpty());
        const CliRun reference =
            runCli({QStringLiteral("map"), m_rig, QStringLiteral("--profile"), profile, QStringLiteral("--json")});
        QCOMPARE(typesOf(parseJson(applied)), typesOf(parseJson(reference)));
    }

    void malformedMappingFiles_data()
    {
        QTest::addColumn<QByteArray>("content");
        QTest::addColumn<QString>("message");
        QTest::newRow("not a mapping") << QByteArray("hello\n") << "not a mapping file";
        QTest::newRow("unity unknown bone")
            << QByteArray("%YAML 1.1\n--- !u!1105 &110500000\nHumanTemplate:\n  m_Name: x\n  m_BoneTemplate:\n"
                          "    Hips: a\n    Left Tail: b\n")
            << "line 7: unknown Unity bone 'Left Tail'";
        QTest::newRow("unity bone twice")
            << QByteArray("%YAML 1.1\nHumanTemplate:\n  m_BoneTemplate:\n    Hips: a\n    Hips: b\n")
            << "line 5: bone 'hips' given twice";
        QTest::newRow("unity joint twice")
            << QByteArray("%YAML 1.1\nHumanTemplate:\n  m_BoneTemplate:\n    Hips: a\n    Spine: a\n")
            << "line 5: joint 'a' is both hips and spine";
        QTest::newRow("unity unterminated quote")
            << QByteArray("%YAML 1.1\nHumanTemplate:\n  m_BoneTemplate:\n    Hips: 'a\n") << "line 4: unterminated";
        QTest::newRow("unity without template")
            << QByteArray("%YAML 1.1\nHumanTemplate:\n  m_Name: x\n") << "without 'm_BoneTemplate:'";
        QTest::newRow("unity other asset")
            << QByteArray("%YAML 1.1\nAvatarMask:\n  m_Name: x\n") << "not a Unity HumanTemplate";
        QTest::newRow("godot other resource")
            << QByteArray("[gd_resource type=\"Animation\" format=3]\n") << "line 1: not a Godot BoneMap";
        QTest::newRow("godot unknown bone")
            << QByteArray("[gd_resource type=\"BoneMap\" format=3]\n\n[resource]\nbone_map/Tail = &\"t\"\n")
            << "line 4: unknown SkeletonProfileHumanoid bone 'Tail'";
        QTest::newRow("godot unquoted")
            << QByteArray("[gd_resource type=\"BoneMap\" format=3]\n[resource]\nbone_map/Hips = hips\n")
            << "line 3: expected a quoted bone name";
        QTest::newRow("gltf without vrm")
            << QByteArray("{\"asset\": {\"version\": \"2.0\"}}") << "without a VRM humanoid";
        QTest::newRow("vrm unknown bone")
            << QByteArray("{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [{}], \"extensionsUsed\": [\"VRMC_vrm\"], "
                          "\"extensions\": {\"VRMC_vrm\": {\"specVersion\": \"1.0\", \"humanoid\": {\"humanBones\": "
                          "{\"tail\": {\"node\": 0}}}}}}")
            << "extensions.VRMC_vrm.humanoid.humanBones.tail: unknown VRM 1.0 bone 'tail'";
        QTest::newRow("vrm node out of range")
            << QByteArray("{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [{}], \"extensions\": {\"VRMC_vrm\": "
                          "{\"humanoid\": {\"humanBones\": {\"hips\": {\"node\": 4}}}}}}")
            << "humanBones.hips.node: node 4 is not in the file (1 nodes)";
        QTest::newRow("vrm0 node twice")
            << QByteArray("{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [{}], \"extensions\": {\"VRM\": "
                          "{\"humanoid\": {\"humanBones\": [{\"bone\": \"hips\", \"node\": 0}, "
                          "{\"bone\": \"spine\", \"node\": 0}]}}}}")
            << "humanBones[1].node: node 0 is also hips";
        QTest::newRow("vrm0 not an array")
            << QByteArray("{\"asset\": {\"version\": \"2.0\"}, \"extensions\": {\"VRM\": {\"humanoid\": "
                          "{\"humanBones\": 5}}}}")
            << "expected an array of bones";
    }
    void malformedMappingFiles()
    {
        QFETCH(QByteArray, content);
        QFETCH(QString, message);
        const QString path = QDir(m_dir.path()).filePath(QStringLiteral("bad.mapping"));
        writeFile(path, content);
        const CliRun run = runCli({QStringLiteral("map"), m_rig, QStringLiteral("--profile"), path});
        QCOMPARE(run.exitCode, 3);
        verifyOneErrorLine(run, message);
    }

    void handWrittenMappingFiles_data()
    {
        QTest::addColumn<QByteArray>("content");
        QTest::addColumn<QString>("type"); // what mixamorig:LeftHandIndex1 becomes
        QTest::addColumn<QString>("format");
        QTest::newRow("unity, quoted and plain")
            << QByteArray("%YAML 1.1\n--- !u!1105 &1\nHumanTemplate:\n  m_Name: hand\n  m_BoneTemplate:\n"
                          "    Hips: \"mixamorig:Hips\"\n    Left Thumb Proximal: mixamorig:LeftHandIndex1\n"
                          "    Jaw: \n  m_Other: 1\n")
            << "thumb-metacarpal-left"
            << "Unity HumanTemplate";
        QTest::newRow("godot, Godot's spelling")
            << QByteArray("[gd_resource type=\"BoneMap\" load_steps=2 format=3]\n\n[sub_resource type=\"X\" id=\"1\"]\n"
                          "bone_map/Hips = &\"ignored outside [resource]\"\n\n[resource]\n"
                          "profile = SubResource(\"1\")\nbone_map/Root = &\"\"\n"
                          "bone_map/Hips = &\"mixamorig_Hips\"\n"
                          "bone_map/LeftIndexIntermediate = &\"mixamorig_LeftHandIndex1\"\n")
            << "index-intermediate-left"
            << "Godot BoneMap";
        QTest::newRow("vrm 1.0 glTF JSON")
            << QByteArray("{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [{\"name\": \"mixamorig:LeftHandIndex1\"}], "
                          "\"extensions\": {\"VRMC_vrm\": {\"specVersion\": \"1.0\", \"humanoid\": {\"humanBones\": "
                          "{\"leftIndexDistal\": {\"node\": 0}}}}}}")
            << "index-distal-left"
            << "VRM 1.0";
        QTest::newRow("vrm 0.x glTF JSON: 0.x thumb names")
            << QByteArray("{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [{\"name\": \"mixamorig:LeftHandIndex1\"}], "
                          "\"extensions\": {\"VRM\": {\"humanoid\": {\"humanBones\": [{\"bone\": "
                          "\"leftThumbIntermediate\", \"node\": 0}]}}}}")
            << "thumb-proximal-left"
            << "VRM 0.x";
    }
    void handWrittenMappingFiles()
    {
        QFETCH(QByteArray, content);
        QFETCH(QString, type);
        QFETCH(QString, format);
        Q_UNUSED(format);
        const QString path = QDir(m_dir.path()).filePath(QStringLiteral("hand.written"));
        writeFile(path, content);
        const CliRun run =
            runCli({QStringLiteral("map"), m_rig, QStringLiteral("--profile"), path, QStringLiteral("--json")});
        QCOMPARE(run.exitCode, 0);
        const QJsonObject root = parseJson(run);
        QCOMPARE(boneNamed(root, kPrefix + QStringLiteral("LeftHandIndex1")).value(QStringLiteral("type")).toString(),
                 type);
        QVERIFY(
            root.value(QStringLiteral("profile")).toObject().value(QStringLiteral("unmatched")).toArray().isEmpty());
    }

    void typesSeedAndTiers()
    {
        RIGSCOPE_REQUIRE_ASSET(xbot, "Xbot.glb");
        const CliRun all = runCli({QStringLiteral("map"), xbot, QStringLiteral("--json")});
        QCOMPARE(all.exitCode, 0);
        int tier2 = 0;
        for (const QJsonValue& value : parseJson(all).value(QStringLiteral("bones")).toArray()) {
            const QJsonObject bone = value.toObject();
            if (bone.value(QStringLiteral("type")).isNull()) {
                QVERIFY(bone.value(QStringLiteral("tier")).isNull());
                continue;
            }
            const std::optional<HumanBone> type =
                parseHumanBone(bone.value(QStringLiteral("type")).toString().toStdString());
            QVERIFY(type);
            QCOMPARE(bone.value(QStringLiteral("tier")).toInt(), tierOf(*type));
            tier2 += tierOf(*type) == 2 ? 1 : 0;
        }
        QCOMPARE(tier2, 30); // the X Bot's fingers
        const CliRun seed = runCli(
            {QStringLiteral("map"), xbot, QStringLiteral("--types"), QStringLiteral("seed"), QStringLiteral("--json")});
        QCOMPARE(seed.exitCode, 0);
        for (const QJsonValue& value : parseJson(seed).value(QStringLiteral("bones")).toArray())
            QVERIFY(value.toObject().value(QStringLiteral("tier")).toInt(1) == 1);
        QVERIFY(!parseJson(seed).contains(QStringLiteral("missingSecondTier")));
        const CliRun bad = runCli({QStringLiteral("map"), xbot, QStringLiteral("--types"), QStringLiteral("fingers")});
        QCOMPARE(bad.exitCode, 2);
    }

    void ownExtrasAreUsedUnlessIgnored()
    {
        // Extras written from a profile that types the index finger (which the mapper leaves alone on this rig):
        // read back, the file's own extras win.
        const QString profile = QDir(m_dir.path()).filePath(QStringLiteral("finger.json"));
        writeFile(profile, handProfile(QStringLiteral("{ \"name\": \"mixamorig:LeftHandIndex1\", \"type\": "
                                                      "\"index-proximal-left\", \"setByHand\": true }"))
                               .replace("\"version\": 1", "\"version\": 2"));
        const QString out = QDir(m_dir.path()).filePath(QStringLiteral("extras.glb"));
        const CliRun written = runCli({QStringLiteral("map"), m_rig, QStringLiteral("--profile"), profile,
                                       QStringLiteral("--write-extras"), out});
        QCOMPARE(written.exitCode, 0);
        const CliRun used = runCli({QStringLiteral("map"), out, QStringLiteral("--json")});
        QCOMPARE(used.exitCode, 0);
        QCOMPARE(boneNamed(parseJson(used), kPrefix + QStringLiteral("LeftHandIndex1"))
                     .value(QStringLiteral("type"))
                     .toString(),
                 QStringLiteral("index-proximal-left"));
        QVERIFY(QString::fromUtf8(used.out).contains(QStringLiteral("own boneType extras declares")));
        QCOMPARE(boneNamed(parseJson(used), kPrefix + QStringLiteral("LeftHandIndex1")).value(QStringLiteral("source")),
                 QJsonValue(QStringLiteral("file")));
        const CliRun ignored =
            runCli({QStringLiteral("map"), out, QStringLiteral("--ignore-extras"), QStringLiteral("--json")});
        QCOMPARE(ignored.exitCode, 0);
        QVERIFY(boneNamed(parseJson(ignored), kPrefix + QStringLiteral("LeftHandIndex1"))
                    .value(QStringLiteral("type"))
                    .isNull());
    }
};

QTEST_GUILESS_MAIN(TestCliMap)
#include "test_cli_map.moc"
