// Every way a mapping profile can be malformed, one data row each: the error must name the file, the
// JSON path (or the byte offset for broken JSON) and what is wrong.

#include "core/profile/profile_json.h"
#include "tests/support/test_support.h"

#include <QDir>
#include <QTemporaryDir>

using namespace rigscope;

namespace {

// A valid profile, as text, with `replace` substituted for `find` (which must occur in it).
QByteArray validWith(const QByteArray& find = {}, const QByteArray& replace = {})
{
    QByteArray json = R"({
    "format": "rigscope-mapping-profile",
    "version": 1,
    "rig": { "file": "rig.glb", "jointCount": 3, "jointNamesHash": "0123456789abcdef" },
    "algorithm": "smart",
    "bones": [
        { "name": "Hips", "type": "hips", "setByHand": false },
        { "name": "Spine", "type": "spine", "setByHand": true },
        { "name": "Tail", "type": null, "setByHand": false }
    ]
})";
    if (!find.isEmpty()) {
        const qsizetype at = json.indexOf(find);
        Q_ASSERT_X(at >= 0, "validWith", find.constData());
        json.replace(at, find.size(), replace);
    }
    return json;
}

} // namespace

class TestProfileErrors : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void validBaseParses()
    {
        const Result<MappingProfile> parsed = parseMappingProfile(validWith(), "base.json");
        QVERIFY2(parsed.ok(), parsed.ok() ? "" : parsed.error().toString().c_str());
        QCOMPARE(parsed->bones.size(), std::size_t(3));
        QCOMPARE(parsed->bones[2].type, std::optional<HumanoidBoneType>());
        QVERIFY(parsed->bones[1].setByHand);
    }

    void malformed_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("place");
        QTest::addColumn<QString>("message"); // the start of the message

        // Not JSON at all, or not an object.
        QTest::newRow("empty file") << QByteArray() << "offset "
                                    << "not JSON:";
        QTest::newRow("truncated") << validWith().left(60) << "offset "
                                   << "not JSON:";
        QTest::newRow("trailing comma") << validWith("\"setByHand\": false }\n    ]", "\"setByHand\": false },\n    ]")
                                        << "offset "
                                        << "not JSON:";
        QTest::newRow("binary garbage") << QByteArray("\x00\x01\x02glTF", 7) << "offset "
                                        << "not JSON:";
        QTest::newRow("top-level array") << QByteArray("[1, 2]") << ""
                                         << "expected a JSON object at the top level";
        QTest::newRow("top-level string") << QByteArray("\"profile\"") << "offset "
                                          << "not JSON:"; // Qt 6.4 refuses scalars

        // The format tag.
        QTest::newRow("format missing") << validWith("\"format\": \"rigscope-mapping-profile\",", "") << "format"
                                        << "missing";
        QTest::newRow("format wrong")
            << validWith("rigscope-mapping-profile", "blender-rig") << "format"
            << "not a mapping profile: expected 'rigscope-mapping-profile', found 'blender-rig'";
        QTest::newRow("format not a string") << validWith("\"rigscope-mapping-profile\"", "7") << "format"
                                             << "expected a string, found a number";
        QTest::newRow("glTF file given as a profile")
            << QByteArray(R"({"asset": {"version": "2.0"}, "nodes": []})") << "format"
            << "missing";

        // The version.
        QTest::newRow("version missing") << validWith("\"version\": 1,", "") << "version"
                                         << "missing";
        QTest::newRow("version newer") << validWith("\"version\": 1", "\"version\": 3") << "version"
                                       << "version 3 is newer than this build reads (up to 2); update RigScope";
        QTest::newRow("second-tier type in version 1")
            << validWith("\"type\": null", "\"type\": \"index-proximal-left\"") << "bones[2].type"
            << "unknown bone type 'index-proximal-left' in version 1";
        QTest::newRow("duplicate second-tier type") << validWith("\"version\": 1", "\"version\": 2")
                                                           .replace("\"type\": null", "\"type\": \"jaw\"")
                                                           .replace("\"type\": \"hips\"", "\"type\": \"jaw\"")
                                                    << "bones[2].type"
                                                    << "duplicate type 'jaw' (already given to bones[0] 'Hips')";
        QTest::newRow("newer version with another layout")
            << QByteArray(R"({"format": "rigscope-mapping-profile", "version": 7, "entries": {}})") << "version"
            << "version 7 is newer";
        QTest::newRow("version zero") << validWith("\"version\": 1", "\"version\": 0") << "version"
                                      << "unknown version 0";
        QTest::newRow("version negative") << validWith("\"version\": 1", "\"version\": -3") << "version"
                                          << "unknown version -3";
        QTest::newRow("version fractional") << validWith("\"version\": 1", "\"version\": 1.5") << "version"
                                            << "expected an integer, found a number";
        QTest::newRow("version as string") << validWith("\"version\": 1", "\"version\": \"1\"") << "version"
                                           << "expected an integer, found a string";
        QTest::newRow("version huge") << validWith("\"version\": 1", "\"version\": 1e20") << "version"
                                      << "expected an integer, found a number";

        // The rig.
        QTest::newRow("rig missing")
            << validWith(R"("rig": { "file": "rig.glb", "jointCount": 3, "jointNamesHash": "0123456789abcdef" },)", "")
            << "rig"
            << "missing";
        QTest::newRow("rig not an object")
            << validWith(R"({ "file": "rig.glb", "jointCount": 3, "jointNamesHash": "0123456789abcdef" })", "[]")
            << "rig"
            << "expected an object, found an array";
        QTest::newRow("rig.file missing") << validWith("\"file\": \"rig.glb\", ", "") << "rig.file"
                                          << "missing";
        QTest::newRow("rig.file null") << validWith("\"rig.glb\"", "null") << "rig.file"
                                       << "expected a string, found null";
        QTest::newRow("rig.jointCount missing") << validWith("\"jointCount\": 3, ", "") << "rig.jointCount"
                                                << "missing";
        QTest::newRow("rig.jointCount string")
            << validWith("\"jointCount\": 3", "\"jointCount\": \"3\"") << "rig.jointCount"
            << "expected an integer, found a string";
        QTest::newRow("rig.jointCount negative")
            << validWith("\"jointCount\": 3", "\"jointCount\": -1") << "rig.jointCount"
            << "must not be negative";
        QTest::newRow("rig.jointNamesHash missing")
            << validWith(", \"jointNamesHash\": \"0123456789abcdef\"", "") << "rig.jointNamesHash"
            << "missing";
        QTest::newRow("rig.jointNamesHash short") << validWith("0123456789abcdef", "0123") << "rig.jointNamesHash"
                                                  << "expected 16 lower-case hex digits, found '0123'";
        QTest::newRow("rig.jointNamesHash upper case")
            << validWith("0123456789abcdef", "0123456789ABCDEF") << "rig.jointNamesHash"
            << "expected 16 lower-case hex digits";
        QTest::newRow("rig.jointNamesHash number") << validWith("\"0123456789abcdef\"", "123") << "rig.jointNamesHash"
                                                   << "expected a string, found a number";

        // The algorithm.
        QTest::newRow("algorithm missing") << validWith("\"algorithm\": \"smart\",", "") << "algorithm"
                                           << "missing";
        QTest::newRow("algorithm unknown") << validWith("\"smart\"", "\"neural\"") << "algorithm"
                                           << "unknown algorithm 'neural' (expected 'smart' or 'meep')";
        QTest::newRow("algorithm wrong case") << validWith("\"smart\"", "\"Smart\"") << "algorithm"
                                              << "unknown algorithm 'Smart'";
        QTest::newRow("algorithm boolean") << validWith("\"smart\"", "true") << "algorithm"
                                           << "expected a string, found a boolean";

        // The bones array and its entries.
        QTest::newRow("bones missing")
            << validWith("\"algorithm\": \"smart\",", "\"algorithm\": \"smart\", \"x\": [").replace("\"bones\": [", "")
            << "bones"
            << "missing";
        QTest::newRow("bones an object")
            << validWith("\"bones\": [", "\"bones\": {\"a\": [").replace("\n    ]\n}", "\n    ]}\n}") << "bones"
            << "expected an array, found an object";
        QTest::newRow("bone not an object")
            << validWith("{ \"name\": \"Tail\", \"type\": null, \"setByHand\": false }", "\"Tail\"") << "bones[2]"
            << "expected an object, found a string";
        QTest::newRow("bone name missing") << validWith("\"name\": \"Spine\", ", "") << "bones[1].name"
                                           << "missing";
        QTest::newRow("bone name number") << validWith("\"Spine\"", "42") << "bones[1].name"
                                          << "expected a string, found a number";
        QTest::newRow("bone name empty") << validWith("\"Spine\"", "\"\"") << "bones[1].name"
                                         << "must not be empty";
        QTest::newRow("bone type missing") << validWith("\"type\": \"spine\", ", "") << "bones[1].type"
                                           << "missing";
        QTest::newRow("bone type number") << validWith("\"spine\"", "3") << "bones[1].type"
                                          << "expected a string or null, found a number";
        QTest::newRow("bone type unknown") << validWith("\"spine\"", "\"upperarm-left\"") << "bones[1].type"
                                           << "unknown bone type 'upperarm-left'";
        QTest::newRow("bone type wrong case") << validWith("\"spine\"", "\"Spine\"") << "bones[1].type"
                                              << "unknown bone type 'Spine'";
        QTest::newRow("bone type empty string") << validWith("\"spine\"", "\"\"") << "bones[1].type"
                                                << "unknown bone type ''";
        QTest::newRow("setByHand missing") << validWith(", \"setByHand\": true", "") << "bones[1].setByHand"
                                           << "missing";
        QTest::newRow("setByHand as string")
            << validWith("\"setByHand\": true", "\"setByHand\": \"yes\"") << "bones[1].setByHand"
            << "expected a boolean, found a string";
        QTest::newRow("setByHand as number")
            << validWith("\"setByHand\": true", "\"setByHand\": 1") << "bones[1].setByHand"
            << "expected a boolean, found a number";

        // Rules across entries.
        QTest::newRow("duplicate name") << validWith("\"Tail\"", "\"Hips\"") << "bones[2].name"
                                        << "duplicate bone name 'Hips' (also bones[0])";
        QTest::newRow("duplicate type") << validWith("\"type\": null", "\"type\": \"hips\"") << "bones[2].type"
                                        << "duplicate type 'hips' (already given to bones[0] 'Hips')";
        QTest::newRow("first error wins")
            << validWith("\"spine\"", "\"nope\"").replace("\"Tail\"", "\"Hips\"") << "bones[1].type"
            << "unknown bone type 'nope'";
    }
    void malformed()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, place);
        QFETCH(QString, message);
        const Result<MappingProfile> parsed = parseMappingProfile(json, "bad.json");
        QVERIFY2(!parsed.ok(), "a malformed profile must be refused");
        const Error& error = parsed.error();
        QCOMPARE(error.file, std::string("bad.json"));
        if (place.endsWith(QLatin1Char(' '))) // an offset whose exact value is Qt's business
            QVERIFY2(QString::fromStdString(error.place).startsWith(place), error.place.c_str());
        else
            QCOMPARE(QString::fromStdString(error.place), place);
        QVERIFY2(QString::fromStdString(error.message).startsWith(message), error.toString().c_str());
        QVERIFY(error.toString().find('\n') == std::string::npos); // one line for the CLI
    }

    void malformedFileNamesTheFile()
    {
        QTemporaryDir dir;
        const QString path = QDir(dir.path()).filePath(QStringLiteral("broken.json"));
        QVERIFY(rigscope::test::writeFile(path, validWith("\"version\": 1", "\"version\": 9")));
        const Result<MappingProfile> read = importMappingProfile(path.toStdString());
        QVERIFY(!read.ok());
        QCOMPARE(read.error().file, path.toStdString());
        QCOMPARE(read.error().place, std::string("version"));
    }

    void oversizedFileIsRefusedUnread()
    {
        QTemporaryDir dir;
        const QString path = QDir(dir.path()).filePath(QStringLiteral("huge.json"));
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        QVERIFY(file.resize(kMaxMappingProfileBytes + 1)); // sparse: no 64 MiB written
        file.close();
        const Result<MappingProfile> read = importMappingProfile(path.toStdString());
        QVERIFY(!read.ok());
        QVERIFY2(read.error().message.rfind("too large", 0) == 0, read.error().message.c_str());
    }
};

QTEST_GUILESS_MAIN(TestProfileErrors)
#include "test_profile_errors.moc"
