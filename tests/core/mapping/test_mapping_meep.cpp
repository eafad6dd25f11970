// The seed-compatible mapper: hand-worked cases (ties, prefixes, UTF-16, more names than types), the edit
// distance over UTF-16 code units, and agreement with a literal transcription of the seed's quadratic
// algorithm (stable descending sort, pop the smallest, drop every pair sharing its type or name).

#include "core/mapping/bone_mapping.h"
#include "core/mapping/levenshtein.h"
#include "core/mapping/meep_mapper.h"

#include <QtTest>

#include <algorithm>
#include <random>

using namespace rigscope;

namespace {

// The seed's algorithm as it was written, O(P^2): the oracle for the fast version.
std::vector<std::optional<HumanoidBoneType>> seedReference(const std::vector<std::string>& names)
{
    std::vector<std::u16string> stripped;
    for (const std::string& name : names)
        stripped.push_back(toUtf16(name));
    const std::size_t prefix = longestCommonPrefix(stripped).size();
    for (auto& name : stripped)
        name.erase(0, prefix);
    struct Pair {
        int d, type, name;
    };
    std::vector<Pair> pairs;
    for (HumanoidBoneType type : allHumanoidBoneTypes())
        for (std::size_t n = 0; n < names.size(); ++n)
            pairs.push_back({levenshteinDistance(toUtf16(toString(type)), stripped[n]), toIndex(type), int(n)});
    std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.d > b.d; });
    std::vector<std::optional<HumanoidBoneType>> result(names.size());
    while (!pairs.empty()) {
        const Pair best = pairs.back();
        pairs.pop_back();
        result[std::size_t(best.name)] = static_cast<HumanoidBoneType>(best.type);
        std::erase_if(pairs, [&](const Pair& p) { return p.type == best.type || p.name == best.name; });
    }
    return result;
}

std::vector<std::optional<HumanoidBoneType>> typesOf(const std::vector<BoneAssignment>& bones)
{
    std::vector<std::optional<HumanoidBoneType>> types;
    for (const BoneAssignment& bone : bones)
        types.push_back(bone.type);
    return types;
}

QString describe(const std::vector<std::optional<HumanoidBoneType>>& types)
{
    QStringList parts;
    for (const auto& t : types)
        parts << (t ? QString::fromUtf8(toString(*t).data(), qsizetype(toString(*t).size())) : QStringLiteral("-"));
    return parts.join(QLatin1Char(' '));
}

} // namespace

class TestMappingMeep : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void utf16Conversion()
    {
        QCOMPARE(toUtf16("hips"), std::u16string(u"hips"));
        QCOMPARE(toUtf16("左足"), std::u16string(u"左足"));
        QCOMPARE(toUtf16("\xF0\x9F\x98\x80").size(), std::size_t(2)); // U+1F600: a surrogate pair
        QCOMPARE(toUtf16("\xF0\x9F\x98\x80"), std::u16string(u"\U0001F600"));
        // Invalid UTF-8 never fails: one U+FFFD per offending byte.
        QCOMPARE(toUtf16("a\xFF"
                         "b"),
                 std::u16string(u"a\uFFFDb"));
        QCOMPARE(toUtf16("\xC0\x80"), std::u16string(u"\uFFFD\uFFFD"));           // overlong NUL
        QCOMPARE(toUtf16("\xE5\xB7"), std::u16string(u"\uFFFD\uFFFD"));           // truncated sequence
        QCOMPARE(toUtf16("\xED\xA0\x80"), std::u16string(u"\uFFFD\uFFFD\uFFFD")); // encoded surrogate
        QCOMPARE(toUtf16(""), std::u16string());
    }

    void distance_data()
    {
        QTest::addColumn<QString>("a");
        QTest::addColumn<QString>("b");
        QTest::addColumn<int>("expected");
        QTest::newRow("equal") << "hips"
                               << "hips" << 0;
        QTest::newRow("case-sensitive") << "Hips"
                                        << "hips" << 1;
        QTest::newRow("empty") << ""
                               << "spine" << 5;
        QTest::newRow("both empty") << ""
                                    << "" << 0;
        QTest::newRow("kitten") << "kitten"
                                << "sitting" << 3;
        QTest::newRow("prefix") << "Spine1"
                                << "spine" << 2;
        QTest::newRow("CJK one unit each") << "左足"
                                           << "右足" << 1;
        // U+1F600 vs U+1F601 share the high surrogate: one unit differs. Against "" it is 2 units, as in JS.
        QTest::newRow("astral vs astral")
            << QString::fromUtf8("\xF0\x9F\x98\x80") << QString::fromUtf8("\xF0\x9F\x98\x81") << 1;
        QTest::newRow("astral vs empty") << QString::fromUtf8("\xF0\x9F\x98\x80") << "" << 2;
    }
    void distance()
    {
        QFETCH(QString, a);
        QFETCH(QString, b);
        QFETCH(int, expected);
        const std::u16string ua = toUtf16(a.toStdString());
        const std::u16string ub = toUtf16(b.toStdString());
        QCOMPARE(levenshteinDistance(ua, ub), expected);
        QCOMPARE(levenshteinDistance(ub, ua), expected);
    }

    void longestPrefix()
    {
        QCOMPARE(longestCommonPrefix({}), std::u16string());
        QCOMPARE(longestCommonPrefix({u"mixamorig:Hips", u"mixamorig:Spine"}), std::u16string(u"mixamorig:"));
        QCOMPARE(longestCommonPrefix({u"abc"}), std::u16string(u"abc")); // one name is its own prefix
        QCOMPARE(longestCommonPrefix({u"abc", u""}), std::u16string());
        QCOMPARE(longestCommonPrefix({u"Bone", u"Bone.001"}), std::u16string(u"Bone"));
        // Over code units: the prefix of U+1F600 and U+1F601 is half a surrogate pair.
        QCOMPARE(longestCommonPrefix({toUtf16("\xF0\x9F\x98\x80"), toUtf16("\xF0\x9F\x98\x81")}).size(),
                 std::size_t(1));
    }

    void handWorked_data()
    {
        QTest::addColumn<QStringList>("names");
        QTest::addColumn<QString>("expected");
        // "X" and "Y" match nothing: 4 edits from each 4-letter type (hips, neck, head), 5+ from the rest.
        // All four smallest pairs tie at 4; the larger type index wins (head), then the larger name index
        // (Y): Y -> head. Left: X with hips and neck at 4 -> neck (larger index).
        QTest::newRow("ties: type index, then name index") << QStringList{"X", "Y"} << "neck head";
        // The common prefix "a" is stripped first, so this is the case above.
        QTest::newRow("prefix stripped") << QStringList{"aX", "aY"} << "neck head";
        // "mixamorig:" stripped: Hips/Spine/Head are one substitution from hips/spine/head, 4+ from others.
        QTest::newRow("mixamo prefix") << QStringList{"mixamorig:Hips", "mixamorig:Spine", "mixamorig:Head"}
                                       << "hips spine head";
        // One name is its own longest prefix: stripped to "", 4 from hips/neck/head -> head (largest index).
        QTest::newRow("single name strips to empty") << QStringList{"mixamorig:Hips"} << "head";
        // U+1F600 / U+1F601: the prefix is their shared high surrogate; each leftover is one unit, 4 from
        // the 4-letter types: the same tie as X/Y.
        QTest::newRow("astral names") << QStringList{QString::fromUtf8("\xF0\x9F\x98\x80"),
                                                     QString::fromUtf8("\xF0\x9F\x98\x81")}
                                      << "neck head";
        // Exact matches always win regardless of order.
        QTest::newRow("exact") << QStringList{"toe-right", "hips", "hand-left"} << "toe-right hips hand-left";
    }
    void handWorked()
    {
        QFETCH(QStringList, names);
        QFETCH(QString, expected);
        std::vector<std::string> input;
        for (const QString& n : names)
            input.push_back(n.toStdString());
        const std::vector<BoneAssignment> bones = mapNamesMeep(input);
        QCOMPARE(describe(typesOf(bones)), expected);
        QCOMPARE(describe(seedReference(input)), expected);
    }

    void caseSensitive()
    {
        const std::vector<BoneAssignment> bones = mapNamesMeep({"Hips", "hips"});
        QVERIFY((bones[1].type) == (std::optional(HumanoidBoneType::Hips)));
        QCOMPARE(bones[1].confidence, 1.0f);
        QVERIFY(bones[0].type != std::optional(HumanoidBoneType::Hips));
        QVERIFY((typesOf(bones)) == (seedReference({"Hips", "hips"})));
    }

    void confidences()
    {
        // "Spine1" vs spine: 2 edits over max(5, 6) units -> 1 - 2/6.
        const std::vector<BoneAssignment> bones = mapNamesMeep({"Spine1", "hips"});
        QVERIFY((bones[0].type) == (std::optional(HumanoidBoneType::Spine)));
        QVERIFY(qAbs(bones[0].confidence - (1.0f - 2.0f / 6.0f)) < 1e-6f);
        QCOMPARE(bones[1].confidence, 1.0f);
        // Single-name rig: "" vs head = 4 edits over 4 -> 0.
        QCOMPARE(mapNamesMeep({"Root"})[0].confidence, 0.0f);
    }

    void moreNamesThanTypes()
    {
        std::vector<std::string> names;
        for (int i = 0; i < 40; ++i)
            names.push_back("bone_" + std::to_string(i * 7));
        const std::vector<BoneAssignment> bones = mapNamesMeep(names);
        QCOMPARE(bones.size(), names.size());
        std::vector<int> used(kHumanoidBoneTypeCount, 0);
        int assigned = 0;
        for (const BoneAssignment& bone : bones) {
            if (!bone.type) {
                QCOMPARE(bone.confidence, 0.0f);
                continue;
            }
            ++assigned;
            QCOMPARE(++used[std::size_t(toIndex(*bone.type))], 1);
            QVERIFY(bone.confidence >= 0.0f && bone.confidence <= 1.0f);
        }
        QCOMPARE(assigned, kHumanoidBoneTypeCount);
        QVERIFY((typesOf(bones)) == (seedReference(names)));
    }

    void fewerNamesThanTypes()
    {
        const std::vector<BoneAssignment> bones = mapNamesMeep({"a", "b", "c"});
        for (const BoneAssignment& bone : bones)
            QVERIFY(bone.type);
        QVERIFY(mapNamesMeep({}).empty());
    }

    void agreesWithSeedOnRandomRigs()
    {
        // Names drawn from real convention fragments (and non-ASCII ones), so that ties and near-ties abound.
        const std::vector<std::string> parts = {"Left",  "Right",
                                                "L",     "R",
                                                "_",     ".",
                                                ":",     "Hips",
                                                "Spine", "Arm",
                                                "Fore",  "Hand",
                                                "Up",    "Leg",
                                                "Foot",  "Toe",
                                                "Head",  "Neck",
                                                "hips",  "head",
                                                "1",     "2",
                                                "左",    "右",
                                                "足",    "\xF0\x9F\x98\x80",
                                                "chest", "-"};
        std::mt19937 random(7);
        for (int round = 0; round < 200; ++round) {
            const std::string prefix = round % 3 == 0 ? "mixamorig:" : (round % 3 == 1 ? "" : "Bip01 ");
            std::vector<std::string> names;
            const int count = 1 + int(random() % 45);
            for (int n = 0; n < count; ++n) {
                std::string name = prefix;
                const int pieces = 1 + int(random() % 4);
                for (int p = 0; p < pieces; ++p)
                    name += parts[random() % parts.size()];
                names.push_back(name);
            }
            const auto fast = typesOf(mapNamesMeep(names));
            const auto slow = seedReference(names);
            if (fast != slow)
                QFAIL(qPrintable(
                    QStringLiteral("round %1: %2 vs seed %3").arg(round).arg(describe(fast), describe(slow))));
        }
    }

    void characterUsesSkinJointOrder()
    {
        // Nodes in one order, the skin's joints in another: the result is parallel to the joints.
        Character character;
        for (const char* name : {"mixamorig:Spine", "mixamorig:Hips", "mixamorig:Head"}) {
            Node node;
            node.name = name;
            character.nodes.push_back(node);
        }
        Skin skin;
        skin.joints = {2, 1, 0};
        character.skins.push_back(skin);
        const BoneMapping mapping = mapBones(character, MappingAlgorithm::Meep);
        QVERIFY((mapping.algorithm) == (MappingAlgorithm::Meep));
        QCOMPARE(mapping.bones.size(), std::size_t(3));
        QVERIFY((mapping.bones[0].type) == (std::optional(HumanoidBoneType::Head)));
        QVERIFY((mapping.bones[1].type) == (std::optional(HumanoidBoneType::Hips)));
        QVERIFY((mapping.bones[2].type) == (std::optional(HumanoidBoneType::Spine)));
        QCOMPARE(mapping.jointOf(HumanoidBoneType::Hips), 1);
    }
};

QTEST_GUILESS_MAIN(TestMappingMeep)
#include "test_mapping_meep.moc"
