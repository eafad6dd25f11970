// Mapping profiles: the joint names hash, making a profile from a mapping, the JSON form (golden file),
// and export -> import round trips through files, including atomic failure behaviour.

#include "core/profile/mapping_profile.h"
#include "core/profile/profile_json.h"
#include "tests/core/profile/rig_fixture.h"
#include "tests/support/test_support.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

using namespace rigscope;
using rigscope::test::characterWithJoints;
using rigscope::test::mappingWithTypes;

namespace {

bool sameProfile(const MappingProfile& a, const MappingProfile& b)
{
    if (a.version != b.version || a.rig.file != b.rig.file || a.rig.jointCount != b.rig.jointCount ||
        a.rig.jointNamesHash != b.rig.jointNamesHash || a.algorithm != b.algorithm || a.bones.size() != b.bones.size())
        return false;
    for (std::size_t i = 0; i < a.bones.size(); ++i) {
        if (a.bones[i].name != b.bones[i].name || a.bones[i].type != b.bones[i].type ||
            a.bones[i].secondTier != b.bones[i].secondTier || a.bones[i].setByHand != b.bones[i].setByHand)
            return false;
    }
    return true;
}

// The profile of the golden file tests/core/profile/data/golden_v1.json.
MappingProfile goldenProfile()
{
    MappingProfile profile;
    profile.version = 1;
    profile.rig.file = "Soldier.glb";
    profile.rig.jointCount = 5;
    profile.rig.jointNamesHash = jointNamesHash(
        {"mixamorig:Hips", "mixamorig:Spine", "mixamorig:LeftArm", "mixamorig:LeftHandThumb1", "ünïcødé:名前"});
    profile.algorithm = MappingAlgorithm::Meep;
    profile.bones = {
        {"mixamorig:Hips", HumanoidBoneType::Hips, false},
        {"mixamorig:Spine", HumanoidBoneType::Spine, false},
        {"mixamorig:LeftArm", HumanoidBoneType::UpperArmLeft, true},
        {"mixamorig:LeftHandThumb1", std::nullopt, true},
        {"ünïcødé:名前", std::nullopt, false},
    };
    return profile;
}

QString dataPath(const QString& name)
{
    return QStringLiteral(RIGSCOPE_SOURCE_DIR "/tests/core/profile/data/") + name;
}

} // namespace

class TestProfileFormat : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void hashKnownValues_data()
    {
        QTest::addColumn<QStringList>("names");
        QTest::addColumn<QString>("hash");
        // FNV-1a 64 reference values of "", "a" and "foobar" (the bytes hashed are the names joined by '\n').
        QTest::newRow("no joints") << QStringList{} << QStringLiteral("cbf29ce484222325");
        QTest::newRow("one name 'a'") << QStringList{QStringLiteral("a")} << QStringLiteral("af63dc4c8601ec8c");
        QTest::newRow("'foobar'") << QStringList{QStringLiteral("foobar")} << QStringLiteral("85944171f73967e8");
        QTest::newRow("'foo' and 'bar' hash 'foo\\nbar'") << QStringList{QStringLiteral("foo"), QStringLiteral("bar")}
                                                          << QString::fromStdString(jointNamesHash({"foo\nbar"}));
    }
    void hashKnownValues()
    {
        QFETCH(QStringList, names);
        QFETCH(QString, hash);
        std::vector<std::string> list;
        for (const QString& name : names)
            list.push_back(name.toStdString());
        QCOMPARE(QString::fromStdString(jointNamesHash(list)), hash);
    }

    void hashDependsOnOrderAndSeparation()
    {
        QVERIFY(jointNamesHash({"a", "b"}) != jointNamesHash({"b", "a"}));
        QVERIFY(jointNamesHash({"ab", ""}) != jointNamesHash({"a", "b"}));
        QVERIFY(jointNamesHash({""}) == jointNamesHash({})); // documented: both hash the empty string
    }

    void makeProfileFromMapping()
    {
        const Character character = characterWithJoints({"rig:Hips", "rig:Spine", "", "rig:Spine", "rig:Head"});
        BoneMapping mapping = mappingWithTypes(
            {HumanoidBoneType::Hips, HumanoidBoneType::Spine, std::nullopt, std::nullopt, HumanoidBoneType::Head},
            MappingAlgorithm::Meep);
        mapping.bones[4].setByHand = true;
        std::vector<int> skipped;
        const MappingProfile profile = makeMappingProfile(character, mapping, "some/folder\\rig.glb", &skipped);
        QCOMPARE(profile.version, 1); // no second-tier types: the lowest version that holds it
        QCOMPARE(profile.rig.file, std::string("rig.glb"));
        QCOMPARE(profile.rig.jointCount, 5);
        QCOMPARE(profile.rig.jointNamesHash, jointNamesHash({"rig:Hips", "rig:Spine", "", "rig:Spine", "rig:Head"}));
        QCOMPARE(profile.algorithm, MappingAlgorithm::Meep);
        // Both 'rig:Spine' joints: an entry for the first would match the second too on import (issue 18).
        QCOMPARE(skipped, (std::vector<int>{1, 2, 3}));
        QCOMPARE(skippedJointsFinding(character, 0, skipped),
                 std::string("exported profile: 3 joints without a unique name were left out (names shared by "
                             "several joints: 'rig:Spine') (1 unnamed)"));
        QCOMPARE(profile.bones.size(), std::size_t(2));
        QCOMPARE(profile.bones[0].name, std::string("rig:Hips"));
        QCOMPARE(profile.bones[1].name, std::string("rig:Head"));
        QVERIFY(profile.bones[1].setByHand);
        QVERIFY(!profile.bones[0].setByHand);
        QVERIFY(validateMappingProfile(profile).ok());
    }

    void makeProfileWithoutSkins()
    {
        Character character;
        const MappingProfile profile = makeMappingProfile(character, BoneMapping{}, "empty.glb");
        QCOMPARE(profile.rig.jointCount, 0);
        QCOMPARE(profile.rig.jointNamesHash, jointNamesHash({}));
        QVERIFY(profile.bones.empty());
        QVERIFY(validateMappingProfile(profile).ok());
    }

    void serializedMatchesGoldenFile()
    {
        const QByteArray actual = serializeMappingProfile(goldenProfile());
        QFile golden(dataPath(QStringLiteral("golden_v1.json")));
        const QByteArray expected = golden.open(QIODevice::ReadOnly) ? golden.readAll() : QByteArray();
        if (actual != expected) {
            // Written beside the golden file so that the difference can be inspected.
            rigscope::test::writeFile(dataPath(QStringLiteral("golden_v1.json.actual")), actual);
            QFAIL("serialized profile differs from data/golden_v1.json (see golden_v1.json.actual)");
        }
    }

    // Version 2: the golden profile plus two second-tier entries.
    void serializedMatchesGoldenFileV2()
    {
        MappingProfile profile = goldenProfile();
        profile.version = 2;
        profile.bones[3].secondTier = HumanBone::ThumbMetacarpalLeft;
        profile.bones.push_back({"mixamorig:LeftEye", std::nullopt, false, HumanBone::EyeLeft});
        const QByteArray actual = serializeMappingProfile(profile);
        QFile golden(dataPath(QStringLiteral("golden_v2.json")));
        const QByteArray expected = golden.open(QIODevice::ReadOnly) ? golden.readAll() : QByteArray();
        if (actual != expected) {
            rigscope::test::writeFile(dataPath(QStringLiteral("golden_v2.json.actual")), actual);
            QFAIL("serialized profile differs from data/golden_v2.json (see golden_v2.json.actual)");
        }
        const Result<MappingProfile> parsed =
            importMappingProfile(dataPath(QStringLiteral("golden_v2.json")).toStdString());
        QVERIFY2(parsed.ok(), parsed.ok() ? "" : parsed.error().toString().c_str());
        QVERIFY(sameProfile(*parsed, profile));
    }

    void makeProfileWithSecondTierIsV2()
    {
        const Character character = characterWithJoints({"Hips", "Thumb"});
        BoneMapping mapping = mappingWithTypes({HumanoidBoneType::Hips, std::nullopt}, MappingAlgorithm::Smart);
        mapping.bones[1].setHuman(HumanBone::ThumbDistalRight);
        const MappingProfile profile = makeMappingProfile(character, mapping, "rig.glb");
        QCOMPARE(profile.version, 2);
        QVERIFY(profile.bones[1].secondTier == HumanBone::ThumbDistalRight);
        QVERIFY(!profile.bones[1].type);
        QVERIFY(validateMappingProfile(profile).ok());
        MappingProfile downgraded = profile;
        downgraded.version = 1;
        QVERIFY(!validateMappingProfile(downgraded).ok());
    }

    void goldenFileParses()
    {
        const Result<MappingProfile> parsed =
            importMappingProfile(dataPath(QStringLiteral("golden_v1.json")).toStdString());
        QVERIFY2(parsed.ok(), parsed.ok() ? "" : parsed.error().toString().c_str());
        QVERIFY(sameProfile(*parsed, goldenProfile()));
    }

    void roundTripThroughFile_data()
    {
        QTest::addColumn<int>("variant");
        QTest::newRow("golden") << 0;
        QTest::newRow("empty bones") << 1;
        QTest::newRow("all 21 types, every third by hand") << 2;
    }
    void roundTripThroughFile()
    {
        QFETCH(int, variant);
        MappingProfile profile = goldenProfile();
        if (variant == 1) {
            profile.bones.clear();
        } else if (variant == 2) {
            profile.bones.clear();
            for (HumanoidBoneType type : allHumanoidBoneTypes())
                profile.bones.push_back({"bone_" + std::string(toString(type)), type, toIndex(type) % 3 == 0});
            profile.bones.push_back({"finger", std::nullopt, true});
        }
        QTemporaryDir dir;
        const std::string path = QDir(dir.path()).filePath(QStringLiteral("p.json")).toStdString();
        const Result<void> written = exportMappingProfile(profile, path);
        QVERIFY2(written.ok(), written.ok() ? "" : written.error().toString().c_str());
        const Result<MappingProfile> read = importMappingProfile(path);
        QVERIFY2(read.ok(), read.ok() ? "" : read.error().toString().c_str());
        QVERIFY(sameProfile(*read, profile));
        // Export of the import is byte-identical: nothing is lost or reordered.
        QCOMPARE(serializeMappingProfile(*read), serializeMappingProfile(profile));
    }

    void profileFromMappingRoundTrips()
    {
        const Character character = characterWithJoints({"a:Hips", "a:Spine", "a:Tail"});
        const BoneMapping mapping = mappingWithTypes({HumanoidBoneType::Hips, HumanoidBoneType::Spine, std::nullopt});
        const MappingProfile profile = makeMappingProfile(character, mapping, "x.glb");
        const Result<MappingProfile> parsed = parseMappingProfile(serializeMappingProfile(profile), "mem");
        QVERIFY(parsed.ok());
        QVERIFY(sameProfile(*parsed, profile));
    }

    void unknownExtraFieldsAreIgnored()
    {
        QByteArray json = serializeMappingProfile(goldenProfile());
        json.replace("\"algorithm\"", "\"comment\": {\"by\": \"someone\"}, \"algorithm\"");
        json.replace("\"setByHand\": false", "\"setByHand\": false, \"confidence\": 0.5");
        const Result<MappingProfile> parsed = parseMappingProfile(json, "extra.json");
        QVERIFY2(parsed.ok(), parsed.ok() ? "" : parsed.error().toString().c_str());
        QVERIFY(sameProfile(*parsed, goldenProfile()));
    }

    void exportRefusesAnInvalidProfileAndKeepsTheOldFile()
    {
        QTemporaryDir dir;
        const QString path = QDir(dir.path()).filePath(QStringLiteral("p.json"));
        QVERIFY(rigscope::test::writeFile(path, "previous"));
        MappingProfile profile = goldenProfile();
        profile.bones[1].type = HumanoidBoneType::Hips; // two entries claim hips
        const Result<void> written = exportMappingProfile(profile, path.toStdString());
        QVERIFY(!written.ok());
        QCOMPARE(written.error().file, path.toStdString());
        QCOMPARE(written.error().place, std::string("bones[1].type"));
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QCOMPARE(file.readAll(), QByteArray("previous"));
    }

    void exportToAnUnwritablePlaceFails_data()
    {
        QTest::addColumn<QString>("relative");
        QTest::newRow("missing folder") << QStringLiteral("no/such/folder/p.json");
        QTest::newRow("a folder") << QStringLiteral("folder");
    }
    void exportToAnUnwritablePlaceFails()
    {
        QFETCH(QString, relative);
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("folder")));
        const std::string path = QDir(dir.path()).filePath(relative).toStdString();
        const Result<void> written = exportMappingProfile(goldenProfile(), path);
        QVERIFY(!written.ok());
        QCOMPARE(written.error().file, path);
        QVERIFY2(written.error().message.rfind("cannot write", 0) == 0, written.error().message.c_str());
    }

    void importOfAMissingOrUnreadableFileFails_data()
    {
        QTest::addColumn<QString>("relative");
        QTest::newRow("missing") << QStringLiteral("missing.json");
        QTest::newRow("a folder") << QStringLiteral("folder");
    }
    void importOfAMissingOrUnreadableFileFails()
    {
        QFETCH(QString, relative);
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("folder")));
        const std::string path = QDir(dir.path()).filePath(relative).toStdString();
        const Result<MappingProfile> read = importMappingProfile(path);
        QVERIFY(!read.ok());
        QCOMPARE(read.error().file, path);
        QVERIFY2(!read.error().message.empty(), "an error must say what is wrong");
    }
};

QTEST_GUILESS_MAIN(TestProfileFormat)
#include "test_profile_format.moc"
