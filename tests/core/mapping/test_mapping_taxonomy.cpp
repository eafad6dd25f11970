// The humanoid taxonomy: canonical strings and order, parsing, the tree, sides; the algorithm names and
// the BoneMapping queries.

#include "core/mapping/bone_mapping.h"
#include "core/mapping/humanoid_bone_type.h"

#include <QtTest>

using namespace rigscope;

class TestMappingTaxonomy : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void canonicalOrder()
    {
        const char* expected[] = {
            "hips",           "spine",          "chest",           "neck",         "head",          "shoulder-left",
            "shoulder-right", "upper-arm-left", "upper-arm-right", "forearm-left", "forearm-right", "hand-left",
            "hand-right",     "thigh-left",     "thigh-right",     "shin-left",    "shin-right",    "foot-left",
            "foot-right",     "toe-left",       "toe-right"};
        QCOMPARE(int(allHumanoidBoneTypes().size()), kHumanoidBoneTypeCount);
        for (int i = 0; i < kHumanoidBoneTypeCount; ++i) {
            const HumanoidBoneType type = allHumanoidBoneTypes()[std::size_t(i)];
            QCOMPARE(toIndex(type), i);
            QCOMPARE(QString::fromUtf8(toString(type).data(), qsizetype(toString(type).size())),
                     QString::fromUtf8(expected[i]));
            QVERIFY((parseHumanoidBoneType(expected[i])) == (std::optional<HumanoidBoneType>(type)));
        }
    }

    void parseRejects_data()
    {
        QTest::addColumn<QString>("text");
        for (const char* bad : {"", "Hips", "HIPS", " hips", "hips ", "upper_arm_left", "upperarm-left", "hand",
                                "toe-left-", "shoulder", "hips\n", "neck2"})
            QTest::newRow(bad[0] ? bad : "(empty)") << QString::fromUtf8(bad);
    }
    void parseRejects()
    {
        QFETCH(QString, text);
        QVERIFY(!parseHumanoidBoneType(text.toStdString()).has_value());
    }

    void tree_data()
    {
        QTest::addColumn<QString>("type");
        QTest::addColumn<QString>("parent");
        const char* rows[][2] = {{"hips", ""},
                                 {"spine", "hips"},
                                 {"chest", "spine"},
                                 {"neck", "chest"},
                                 {"head", "neck"},
                                 {"shoulder-left", "chest"},
                                 {"shoulder-right", "chest"},
                                 {"upper-arm-left", "shoulder-left"},
                                 {"upper-arm-right", "shoulder-right"},
                                 {"forearm-left", "upper-arm-left"},
                                 {"forearm-right", "upper-arm-right"},
                                 {"hand-left", "forearm-left"},
                                 {"hand-right", "forearm-right"},
                                 {"thigh-left", "hips"},
                                 {"thigh-right", "hips"},
                                 {"shin-left", "thigh-left"},
                                 {"shin-right", "thigh-right"},
                                 {"foot-left", "shin-left"},
                                 {"foot-right", "shin-right"},
                                 {"toe-left", "foot-left"},
                                 {"toe-right", "foot-right"}};
        for (const auto& row : rows)
            QTest::newRow(row[0]) << QString::fromUtf8(row[0]) << QString::fromUtf8(row[1]);
    }
    void tree()
    {
        QFETCH(QString, type);
        QFETCH(QString, parent);
        const auto t = parseHumanoidBoneType(type.toStdString());
        QVERIFY(t);
        const auto p = parentType(*t);
        if (parent.isEmpty()) {
            QVERIFY(!p);
        } else {
            QVERIFY(p);
            QCOMPARE(QString::fromUtf8(toString(*p).data(), qsizetype(toString(*p).size())), parent);
            // A parent always precedes its child in the canonical order.
            QVERIFY(toIndex(*p) < toIndex(*t));
        }
    }

    void sides()
    {
        for (HumanoidBoneType type : allHumanoidBoneTypes()) {
            const std::string name(toString(type));
            const BodySide side = sideOf(type);
            if (name.ends_with("-left"))
                QVERIFY((side) == (BodySide::Left));
            else if (name.ends_with("-right"))
                QVERIFY((side) == (BodySide::Right));
            else
                QVERIFY((side) == (BodySide::Center));
            const HumanoidBoneType other = mirrored(type);
            QVERIFY((mirrored(other)) == (type));
            if (side == BodySide::Center) {
                QVERIFY((other) == (type));
            } else {
                QVERIFY(sideOf(other) != side && sideOf(other) != BodySide::Center);
                const std::string stem = name.substr(0, name.rfind('-'));
                QVERIFY(std::string(toString(other)).starts_with(stem + "-"));
            }
        }
    }

    void algorithms()
    {
        QCOMPARE(QString(toString(MappingAlgorithm::Smart)), QStringLiteral("smart"));
        QCOMPARE(QString(toString(MappingAlgorithm::Meep)), QStringLiteral("meep"));
        QVERIFY((parseMappingAlgorithm("smart")) == (std::optional<MappingAlgorithm>(MappingAlgorithm::Smart)));
        QVERIFY((parseMappingAlgorithm("meep")) == (std::optional<MappingAlgorithm>(MappingAlgorithm::Meep)));
        for (const char* bad : {"", "Smart", "MEEP", "fuzzy", "smart "})
            QVERIFY(!parseMappingAlgorithm(bad));
    }

    void mappingQueries()
    {
        BoneMapping mapping;
        QCOMPARE(mapping.jointOf(HumanoidBoneType::Hips), -1);
        QCOMPARE(int(mapping.missingTypes().size()), kHumanoidBoneTypeCount);
        mapping.bones.resize(4);
        mapping.bones[1].type = HumanoidBoneType::Hips;
        mapping.bones[3].type = HumanoidBoneType::ToeRight;
        QCOMPARE(mapping.jointOf(HumanoidBoneType::Hips), 1);
        QCOMPARE(mapping.jointOf(HumanoidBoneType::ToeRight), 3);
        QCOMPARE(mapping.jointOf(HumanoidBoneType::Spine), -1);
        const std::vector<HumanoidBoneType> missing = mapping.missingTypes();
        QCOMPARE(int(missing.size()), kHumanoidBoneTypeCount - 2);
        QVERIFY((missing.front()) == (HumanoidBoneType::Spine));
        QVERIFY((missing.back()) == (HumanoidBoneType::ToeLeft));
        QVERIFY(std::is_sorted(missing.begin(), missing.end(), [](auto a, auto b) { return toIndex(a) < toIndex(b); }));
    }

    void noSkinsGivesEmptyMapping()
    {
        Character character;
        character.nodes.resize(2);
        for (MappingAlgorithm algorithm : {MappingAlgorithm::Smart, MappingAlgorithm::Meep}) {
            const BoneMapping mapping = mapBones(character, algorithm);
            QVERIFY(mapping.bones.empty());
            QVERIFY((mapping.algorithm) == (algorithm));
            QCOMPARE(int(mapping.missingTypes().size()), kHumanoidBoneTypeCount);
        }
    }
};

QTEST_GUILESS_MAIN(TestMappingTaxonomy)
#include "test_mapping_taxonomy.moc"
