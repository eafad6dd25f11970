// The optimized file as a file: it never grows, its statistics are what it holds (estimate before writing
// equals the size written; per-track bytes add up to the file's animation data), channels that shared a
// time array still share one, quantised rotations decode within the reported error, and re-importing gives
// the reported key counts. Real characters skip cleanly when ../shared/assets is absent.
#include "core/io/character_import.h"
#include "core/io/gltf_document.h"
#include "core/optimize/keyframe_optimizer.h"
#include "core/optimize/optimized_export.h"
#include "core/optimize/track_error.h"
#include "core/animation/pose.h"
#include "tests/core/optimize/optimize_fixtures.h"
#include "tests/support/test_support.h"

#include <QFileInfo>
#include <QTemporaryDir>

#include <tiny_gltf.h>

#include <cmath>
#include <set>

using namespace rigscope;

namespace {

// Distinct input accessors of the file's samplers.
std::size_t timeAccessors(const tinygltf::Model& model)
{
    std::set<int> inputs;
    for (const auto& animation : model.animations)
        for (const auto& sampler : animation.samplers)
            inputs.insert(sampler.input);
    return inputs.size();
}

// Sum of the sampler accessors' data (each accessor once), read from the file's JSON independently of the
// exporter's attribution.
std::uint64_t animationAccessorBytes(const tinygltf::Model& model)
{
    std::set<int> used;
    for (const auto& animation : model.animations)
        for (const auto& sampler : animation.samplers)
            used.insert({sampler.input, sampler.output});
    std::uint64_t bytes = 0;
    for (int index : used) {
        const tinygltf::Accessor& a = model.accessors[std::size_t(index)];
        bytes += std::uint64_t(a.count) * std::uint64_t(tinygltf::GetNumComponentsInType(std::uint32_t(a.type))) *
                 std::uint64_t(tinygltf::GetComponentSizeInBytes(std::uint32_t(a.componentType)));
    }
    return bytes;
}

// The largest error of `after` against `before`, at every key time of `before` and every midpoint.
double errorAtKeysAndMidpoints(const Channel& before, const Channel& after, double errorDistance)
{
    std::vector<float> a(std::size_t(before.components)), b(a.size());
    double worst = 0.0;
    auto at = [&](float t) {
        sampleChannel(before, t, a.data());
        sampleChannel(after, t, b.data());
        worst = std::max(worst, trackValueError(before.path, before.components, a.data(), b.data(), errorDistance));
    };
    for (std::size_t k = 0; k < before.keyCount(); ++k) {
        at(before.times[k]);
        if (k + 1 < before.keyCount())
            at(before.times[k] + 0.5f * (before.times[k + 1] - before.times[k]));
    }
    return worst;
}

// Five channels on one 61-key input; each loses a different interior key to the lossless pass, so
// reducing them one by one would give five time arrays of 60 keys instead of one of 61.
bool writeSharedInputFixture(const QString& path)
{
    test::FixtureBuilder b;
    tinygltf::Model& m = b.model();
    const int root = b.addNode("root");
    m.scenes.resize(1);
    m.scenes[0].nodes = {root};
    std::vector<float> times;
    for (int k = 0; k <= 60; ++k)
        times.push_back(float(k) / 30.0f);
    const int input = b.addFloats(times, TINYGLTF_TYPE_SCALAR);
    tinygltf::Animation animation;
    animation.name = "Shared";
    for (int c = 0; c < 5; ++c) {
        const int node = b.addNode("joint" + std::to_string(c), root);
        std::vector<float> values;
        for (int k = 0; k <= 60; ++k) {
            // Moves every frame except around key 10 + c, which lies in a run of three equal values.
            const int held = (k == 9 + c || k == 10 + c || k == 11 + c) ? 10 + c : k;
            values.insert(values.end(), {0.01f * float(held * held), float(c), 0.0f});
        }
        tinygltf::AnimationSampler sampler;
        sampler.input = input;
        sampler.output = b.addFloats(values, TINYGLTF_TYPE_VEC3);
        animation.samplers.push_back(sampler);
        tinygltf::AnimationChannel channel;
        channel.sampler = c;
        channel.target_node = node;
        channel.target_path = "translation";
        animation.channels.push_back(channel);
    }
    m.animations.push_back(animation);
    return b.writeGlb(path);
}

} // namespace

class TestOptimizeFileSize : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void sizeNeverGrows_data();
    void sizeNeverGrows();
    void importSharesTimeArrays();
    void sharedTimeAccessorsAfterExport();
    void quantizedRotationsDecodeWithinReportedError_data();
    void quantizedRotationsDecodeWithinReportedError();

private:
    QTemporaryDir m_dir;
    QString m_shared;
};

void TestOptimizeFileSize::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_shared = m_dir.filePath(QStringLiteral("shared_input.glb"));
    QVERIFY(writeSharedInputFixture(m_shared));
}

void TestOptimizeFileSize::sizeNeverGrows_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("mode");
    QTest::addColumn<double>("tolerance");
    QTest::addColumn<bool>("quantize");
    const struct {
        const char* name;
        OptimizeMode mode;
        double tolerance;
        bool quantize;
    } modes[] = {{"meep", OptimizeMode::Meep, 0.0, false},
                 {"lossless", OptimizeMode::Lossless, 0.0, false},
                 {"lossy 1e-4", OptimizeMode::Lossy, 1e-4, false},
                 {"lossy 1e-3", OptimizeMode::Lossy, 1e-3, false},
                 {"lossless quantize", OptimizeMode::Lossless, 0.0, true},
                 {"lossy 1e-3 quantize", OptimizeMode::Lossy, 1e-3, true}};
    for (const char* file : {"fixture", "sample", "Soldier.glb", "Xbot.glb", "RobotExpressive.glb", "Fox.glb"})
        for (const auto& mode : modes)
            QTest::newRow(qPrintable(QStringLiteral("%1 %2").arg(QLatin1String(file), QLatin1String(mode.name))))
                << QString::fromLatin1(file) << int(mode.mode) << mode.tolerance << mode.quantize;
}

void TestOptimizeFileSize::sizeNeverGrows()
{
    QFETCH(QString, file);
    QFETCH(int, mode);
    QFETCH(double, tolerance);
    QFETCH(bool, quantize);
    QString path = m_shared;
    if (file == QLatin1String("sample")) {
        path = test::samplePath();
        if (!QFileInfo::exists(path))
            QSKIP("the bundled sample is not generated yet");
    } else if (file != QLatin1String("fixture")) {
        path = test::assetPath(file);
        if (path.isEmpty())
            QSKIP(qPrintable(QStringLiteral("real character %1 not available (../shared/assets absent)").arg(file)));
    }
    OptimizeOptions options{OptimizeMode(mode), OptimizeTolerances::fromLinear(tolerance)};
    options.quantize = quantize;
    const QString out =
        m_dir.filePath(QStringLiteral("%1.glb").arg(QString::fromLatin1(QTest::currentDataTag())).replace(' ', '_'));
    const test::OptimizedRoundTrip r = test::optimizeWriteAndReimport(path, options, out);

    QVERIFY2(r.writtenBytes <= r.inputBytes,
             qPrintable(QStringLiteral("%1 -> %2 bytes").arg(r.inputBytes).arg(r.writtenBytes)));
    QCOMPARE(r.stats.fileBytesBefore, r.inputBytes);
    // The estimate (serialised in memory, nothing written) against the file written afterwards: 1 %.
    const double estimateError = std::abs(double(r.stats.fileBytesAfter) - double(r.writtenBytes));
    QVERIFY2(estimateError <= 0.01 * double(r.writtenBytes),
             qPrintable(QStringLiteral("estimate %1, written %2").arg(r.stats.fileBytesAfter).arg(r.writtenBytes)));
    // Per-track bytes add up to what the written file's sampler accessors hold.
    QCOMPARE(r.stats.totals.bytesAfter, animationAccessorBytes(*r.written.model));
    QVERIFY(r.stats.totals.bytesAfter <= r.stats.totals.bytesBefore);
    QCOMPARE(std::uint64_t(timeAccessors(*r.written.model)), r.stats.timeAccessorsAfter);
    // Re-import gives the reported key counts, track by track.
    QCOMPARE(r.reimported.clips.size(), r.stats.clips.size());
    for (std::size_t c = 0; c < r.stats.clips.size(); ++c) {
        QCOMPARE(r.reimported.clips[c].channels.size(), r.stats.clips[c].tracks.size());
        for (std::size_t i = 0; i < r.stats.clips[c].tracks.size(); ++i) {
            const TrackStats& t = r.stats.clips[c].tracks[i];
            QCOMPARE(std::uint64_t(r.reimported.clips[c].channels[i].keyCount()), t.fileKeysAfter);
            QCOMPARE(t.keysBefore - t.keysAfter, t.removedSameTime + t.removedConstant + t.removedByTolerance);
            QVERIFY(t.fileKeysAfter >= t.keysAfter || OptimizeMode(mode) == OptimizeMode::Meep);
            if (OptimizeMode(mode) == OptimizeMode::Lossy && !quantize)
                QVERIFY2(t.maxError <= tolerance, qPrintable(QStringLiteral("clip %1 track %2").arg(c).arg(i)));
        }
    }
    RIGSCOPE_VALIDATE_NO_NEW_ERRORS(path, out);
}

void TestOptimizeFileSize::importSharesTimeArrays()
{
    Result<Character> character = loadCharacter(m_shared.toStdString());
    QVERIFY(character.ok());
    const std::vector<Channel>& channels = character->clips.at(0).channels;
    QCOMPARE(channels.size(), std::size_t(5));
    for (const Channel& channel : channels) {
        QVERIFY(channel.times.sharesStorageWith(channels[0].times));
        QCOMPARE(channel.keyCount(), std::size_t(61));
    }
    QVERIFY(!channels[1].values.sharesStorageWith(channels[0].values)); // one output accessor each
    Character copy = *character;
    copy.clips[0].channels[0].times.set(0, -1.0f); // copy-on-write: the others keep their times
    QCOMPARE(character->clips[0].channels[0].times[0], 0.0f);
    QVERIFY(!copy.clips[0].channels[0].times.sharesStorageWith(copy.clips[0].channels[1].times));
    QVERIFY(copy.clips[0].channels[1].times.sharesStorageWith(character->clips[0].channels[1].times));
}

void TestOptimizeFileSize::sharedTimeAccessorsAfterExport()
{
    const QString out = m_dir.filePath(QStringLiteral("shared_lossless.glb"));
    const test::OptimizedRoundTrip r = test::optimizeWriteAndReimport(m_shared, {OptimizeMode::Lossless, {}}, out);
    // Removing one key per channel would cost 5 time arrays of 60 keys (and 4 more bytes of values per key
    // than it saves): every channel keeps the one shared array. The reduction's own result is still reported.
    QCOMPARE(timeAccessors(*r.written.model), std::size_t(1));
    QCOMPARE(r.stats.timeAccessorsBefore, std::uint64_t(1));
    QCOMPARE(r.stats.totals.fileKeysAfter, r.stats.totals.keysBefore);
    for (const TrackStats& t : r.stats.clips[0].tracks) {
        QCOMPARE(t.fileKeysAfter, t.keysBefore);
        QCOMPARE(t.keysAfter, t.keysBefore - 1);
        QCOMPARE(t.removedConstant, std::uint64_t(1));
    }
    // Meep likewise: its statistics are three.js's rule (one key fewer per track), the file keeps the source's.
    const test::OptimizedRoundTrip meep = test::optimizeWriteAndReimport(
        m_shared, {OptimizeMode::Meep, {}}, m_dir.filePath(QStringLiteral("shared_meep.glb")));
    for (std::size_t i = 0; i < meep.stats.clips[0].tracks.size(); ++i) {
        const TrackStats& t = meep.stats.clips[0].tracks[i];
        QCOMPARE(t.keysAfter, t.keysBefore - 1);
        QCOMPARE(t.fileKeysAfter, t.keysBefore);
        QCOMPARE(std::uint64_t(meep.reimported.clips[0].channels[i].keyCount()), t.fileKeysAfter);
    }
    QCOMPARE(meep.stats.totals.percentKeysSaved(), 100.0 * 5.0 / (5.0 * 61.0));
    // The shared array is attributed to the first track only.
    QCOMPARE(r.stats.clips[0].tracks[0].bytesBefore, std::uint64_t(61 * 4 + 61 * 12));
    QCOMPARE(r.stats.clips[0].tracks[1].bytesBefore, std::uint64_t(61 * 12));
    QCOMPARE(r.stats.totals.bytesBefore, std::uint64_t(61 * 4 + 5 * 61 * 12));

    // Lossy, on real files: channels whose kept key times are equal read one input accessor, so the file
    // holds exactly as many time accessors as there are distinct time arrays.
    for (const char* name : {"Soldier.glb", "Fox.glb", "RobotExpressive.glb"}) {
        const QString path = test::assetPath(QString::fromLatin1(name));
        if (path.isEmpty())
            continue;
        const QString lossy = m_dir.filePath(QStringLiteral("shared_lossy_%1").arg(QLatin1String(name)));
        const test::OptimizedRoundTrip l =
            test::optimizeWriteAndReimport(path, {OptimizeMode::Lossy, OptimizeTolerances::fromLinear(1e-3)}, lossy);
        std::set<std::vector<float>> distinct;
        for (const Clip& clip : l.reimported.clips)
            for (const Channel& channel : clip.channels)
                distinct.insert(std::vector<float>(channel.times.begin(), channel.times.end()));
        QCOMPARE(timeAccessors(*l.written.model), distinct.size());
        QVERIFY(l.stats.totals.bytesAfter < l.stats.totals.bytesBefore);
        qInfo("%s lossy 1e-3: time accessors %llu -> %llu", name,
              static_cast<unsigned long long>(l.stats.timeAccessorsBefore),
              static_cast<unsigned long long>(l.stats.timeAccessorsAfter));
    }
}

void TestOptimizeFileSize::quantizedRotationsDecodeWithinReportedError_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<double>("tolerance");
    QTest::newRow("Fox lossless") << QStringLiteral("Fox.glb") << 0.0;
    QTest::newRow("Fox lossy 1e-3") << QStringLiteral("Fox.glb") << 1e-3;
    QTest::newRow("sample lossy 1e-3") << QStringLiteral("sample") << 1e-3;
}

void TestOptimizeFileSize::quantizedRotationsDecodeWithinReportedError()
{
    QFETCH(QString, file);
    QFETCH(double, tolerance);
    const QString path = file == QLatin1String("sample") ? test::samplePath() : test::assetPath(file);
    if (path.isEmpty() || !QFileInfo::exists(path))
        QSKIP("character not available");
    OptimizeOptions options{tolerance > 0 ? OptimizeMode::Lossy : OptimizeMode::Lossless,
                            OptimizeTolerances::fromLinear(tolerance)};
    options.quantize = true;
    const QString out =
        m_dir.filePath(QStringLiteral("quantized_%1.glb").arg(QTest::currentDataTag()).replace(' ', '_'));
    const test::OptimizedRoundTrip r = test::optimizeWriteAndReimport(path, options, out);
    int rotations = 0;
    for (std::size_t c = 0; c < r.original.clips.size(); ++c) {
        const tinygltf::Animation& animation = r.written.model->animations[c];
        for (std::size_t i = 0; i < r.original.clips[c].channels.size(); ++i) {
            const Channel& before = r.original.clips[c].channels[i];
            if (before.path != AnimationPath::Rotation)
                continue;
            ++rotations;
            const tinygltf::Accessor& output =
                r.written.model
                    ->accessors[std::size_t(animation.samplers[std::size_t(animation.channels[i].sampler)].output)];
            QCOMPARE(output.componentType, TINYGLTF_COMPONENT_TYPE_SHORT);
            QVERIFY(output.normalized);
            const TrackStats& t = r.stats.clips[c].tracks[i];
            const double e = errorAtKeysAndMidpoints(before, r.reimported.clips[c].channels[i], 0.0);
            QVERIFY2(e <= t.maxError * (1.0 + 1e-9) + 1e-12,
                     qPrintable(QStringLiteral("clip %1 track %2: decoded error %3, reported %4")
                                    .arg(c)
                                    .arg(i)
                                    .arg(e)
                                    .arg(t.maxError)));
            if (tolerance > 0.0)
                QVERIFY(t.maxError <= tolerance);
        }
    }
    QVERIFY(rotations > 0);
}

QTEST_GUILESS_MAIN(TestOptimizeFileSize)
#include "test_optimize_file_size.moc"
