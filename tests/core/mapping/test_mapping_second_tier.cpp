// The smart mapper's second tier (fingers, eyes, jaw) on the benchmark rigs, named and anonymised.

#include "benchmark_rig.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>

using namespace rigscope;
using namespace rigscope::bench;

namespace {

BenchmarkRig loadRig(const QString& key)
{
    return loadCommittedRig(key.toStdString());
}

QString humanName(const BoneAssignment& bone)
{
    const std::optional<HumanBone> human = bone.human();
    return human ? QString::fromUtf8(toString(*human).data(), qsizetype(toString(*human).size())) : QString();
}

} // namespace

class TestMappingSecondTier : public QObject {
    Q_OBJECT
private Q_SLOTS:
    // The targets: precision and recall >= 0.99 on the named rigs, >= 0.95 on anonymised ones.
    void benchmarkTargets()
    {
        MappingScore named, anonymous;
        for (const std::string& path : rigPaths()) {
            Result<BenchmarkRig> loaded = loadBenchmarkRig(path);
            QVERIFY2(loaded.ok(), loaded.ok() ? "" : loaded.error().toString().c_str());
            for (unsigned variant : {0u, 1u, 2u}) {
                const BenchmarkRig rig = variant ? anonymised(loaded.value(), variant) : loaded.value();
                const BoneMapping mapping = mapBones(rig.character);
                (variant ? anonymous : named) += scoreSecondTier(mapping, rig);
                // The first tier is not disturbed by the second.
                QVERIFY2(mappingErrors(mapping, rig).empty(), rig.key.c_str());
            }
        }
        QVERIFY(named.expected > 400); // finger truth is present on the rigs
        QVERIFY2(named.precision() >= 0.99, qPrintable(QString::number(named.precision())));
        QVERIFY2(named.recall() >= 0.99, qPrintable(QString::number(named.recall())));
        QVERIFY2(anonymous.precision() >= 0.95, qPrintable(QString::number(anonymous.precision())));
        QVERIFY2(anonymous.recall() >= 0.95, qPrintable(QString::number(anonymous.recall())));
    }

    // Hand fingers come from structure alone: these rigs' fingers are exact in their anonymised variants too.
    // (Not OpenXR's: without names or weights, its four-bone thumb could end in a nub or start with a metacarpal.)
    void fingersWithoutNames_data()
    {
        QTest::addColumn<QString>("rig");
        for (const char* key : {"mixamo", "rigify", "daz_genesis8", "ue5_manny", "spanish_names", "chinese_names",
                                "max_biped", "vroid", "ready_player_me"})
            QTest::newRow(key) << key;
    }
    void fingersWithoutNames()
    {
        QFETCH(QString, rig);
        const BenchmarkRig named = loadRig(rig);
        for (unsigned seed : {0u, 1u, 2u, 5u}) {
            const BenchmarkRig variant = seed ? anonymised(named, seed) : named;
            const BoneMapping mapping = mapBones(variant.character);
            for (const std::string& error : secondTierErrors(mapping, variant)) {
                const bool face = error.find("eye") != std::string::npos || error.find("jaw") != std::string::npos;
                QVERIFY2(face, error.c_str());
            }
        }
    }

    void bones_data()
    {
        QTest::addColumn<QString>("rig");
        QTest::addColumn<QString>("bone");
        QTest::addColumn<QString>("type"); // empty: unmapped
        QTest::newRow("Mixamo Thumb1 is the metacarpal (VRM 1.0)") << "mixamo"
                                                                   << "mixamorig:LeftHandThumb1"
                                                                   << "thumb-metacarpal-left";
        QTest::newRow("Mixamo Pinky3 is little distal") << "mixamo"
                                                        << "mixamorig:RightHandPinky3"
                                                        << "little-distal-right";
        QTest::newRow("Mixamo nub stays untyped") << "mixamo"
                                                  << "mixamorig:LeftHandIndex4"
                                                  << "";
        // Ready Player Me: long palms, and tips that carry a little weight are no phalanx.
        QTest::newRow("RPM Index1 is index proximal") << "ready_player_me"
                                                      << "LeftHandIndex1"
                                                      << "index-proximal-left";
        QTest::newRow("RPM weighted tip stays untyped") << "ready_player_me"
                                                        << "LeftHandIndex4"
                                                        << "";
        QTest::newRow("RPM Thumb1 is the metacarpal") << "ready_player_me"
                                                      << "RightHandThumb1"
                                                      << "thumb-metacarpal-right";
        QTest::newRow("RPM Thumb3 is thumb distal") << "ready_player_me"
                                                    << "RightHandThumb3"
                                                    << "thumb-distal-right";
        // UE-style `_leaf` tips weighted like any bone: the name tells them.
        QTest::newRow("leaf tips: index_01_l is index proximal") << "ue_leaf_tips"
                                                                 << "index_01_l"
                                                                 << "index-proximal-left";
        QTest::newRow("leaf tips: index_03_r is index distal") << "ue_leaf_tips"
                                                               << "index_03_r"
                                                               << "index-distal-right";
        QTest::newRow("leaf tips: the leaf stays untyped") << "ue_leaf_tips"
                                                           << "middle_04_leaf_l"
                                                           << "";
        QTest::newRow("Rigify palm is a metacarpal, untyped") << "rigify"
                                                              << "DEF-palm.01.L"
                                                              << "";
        QTest::newRow("Rigify f_index.01") << "rigify"
                                           << "DEF-f_index.01.L"
                                           << "index-proximal-left";
        QTest::newRow("Daz carpal stays untyped") << "daz_genesis8"
                                                  << "lCarpal1"
                                                  << "";
        QTest::newRow("Daz lMid2") << "daz_genesis8"
                                   << "lMid2"
                                   << "middle-intermediate-left";
        QTest::newRow("Biped Finger0 is the thumb") << "max_biped"
                                                    << "Bip01 L Finger0"
                                                    << "thumb-metacarpal-left";
        QTest::newRow("OpenXR metacarpal untyped") << "openxr_meta_body"
                                                   << "LeftHandIndexMetacarpal"
                                                   << "";
        QTest::newRow("OpenXR thumb tip untyped") << "openxr_meta_body"
                                                  << "LeftHandThumbTip"
                                                  << "";
        QTest::newRow("CMU FingerBase is no finger set") << "cmu_bvh"
                                                         << "LeftFingerBase"
                                                         << "";
        QTest::newRow("VRoid eye") << "vroid"
                                   << "J_Adj_L_FaceEye"
                                   << "eye-left";
        QTest::newRow("Godot jaw") << "godot"
                                   << "Jaw"
                                   << "jaw";
        QTest::newRow("Daz lowerJaw") << "daz_genesis8"
                                      << "lowerJaw"
                                      << "jaw";
    }
    void bones()
    {
        QFETCH(QString, rig);
        QFETCH(QString, bone);
        QFETCH(QString, type);
        const BenchmarkRig r = loadRig(rig);
        const int joint = jointNamed(r, bone.toStdString());
        QVERIFY2(joint >= 0, qPrintable(bone));
        const BoneMapping mapping = mapBones(r.character);
        const BoneAssignment& got = mapping.bones[std::size_t(joint)];
        QCOMPARE(humanName(got), type);
        if (!type.isEmpty()) {
            QVERIFY(got.secondTier.has_value());
            QVERIFY(!got.type.has_value());
            QVERIFY(got.confidence > 0.5f && got.confidence <= 1.0f);
        }
    }

    void fourFingersAreReported()
    {
        // The Mixamo rig without its little fingers: four chains per hand. Named, the finger words decide;
        // anonymised, they are read as thumb, index, middle and ring, with a finding.
        QFile source(QString::fromStdString(rigFolder() + "/mixamo.rig"));
        QVERIFY(source.open(QIODevice::ReadOnly));
        QByteArray text;
        for (const QByteArray& line : source.readAll().split('\n')) {
            if (!line.contains("Pinky"))
                text += line + '\n';
        }
        QTemporaryDir folder;
        QFile rigFile(folder.filePath(QStringLiteral("four_fingers.rig")));
        QVERIFY(rigFile.open(QIODevice::WriteOnly) && rigFile.write(text) == text.size());
        rigFile.close();
        Result<BenchmarkRig> loaded = loadBenchmarkRig(rigFile.fileName().toStdString());
        QVERIFY2(loaded.ok(), loaded.ok() ? "" : loaded.error().toString().c_str());
        const BenchmarkRig anonymous = anonymised(loaded.value(), 1);
        const BenchmarkRig& named = loaded.value();
        for (const BenchmarkRig* variant : {&named, &anonymous}) {
            const BoneMapping mapping = mapBones(variant->character);
            const int ring = jointNamed(*variant, "mixamorig:LeftHandRing1");
            QCOMPARE(humanName(mapping.bones[std::size_t(ring)]), QStringLiteral("ring-proximal-left"));
            const int thumb = jointNamed(*variant, "mixamorig:RightHandThumb2");
            QCOMPARE(humanName(mapping.bones[std::size_t(thumb)]), QStringLiteral("thumb-proximal-right"));
            const bool reported =
                std::any_of(mapping.findings.begin(), mapping.findings.end(),
                            [](const std::string& f) { return f.find("has four fingers") != std::string::npos; });
            QCOMPARE(reported, variant->anonymous);
        }
    }

    void meepHasNoSecondTier()
    {
        const BenchmarkRig rig = loadRig(QStringLiteral("mixamo"));
        const BoneMapping mapping = mapBones(rig.character, MappingAlgorithm::Meep);
        for (const BoneAssignment& bone : mapping.bones)
            QVERIFY(!bone.secondTier);
        QCOMPARE(mapping.missingSecondTier().size(), std::size_t(kSecondTierBoneCount));
    }
};

QTEST_GUILESS_MAIN(TestMappingSecondTier)
#include "test_mapping_second_tier.moc"
