#include "tests/core/optimize/optimize_fixtures.h"

#include "core/animation/pose.h"
#include "core/io/character_import.h"
#include "core/optimize/optimized_export.h"
#include "core/optimize/track_error.h"

#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace rigscope::test {

Channel makeChannel(AnimationPath path, Interpolation interpolation, int components, std::vector<float> times,
                    std::vector<float> values)
{
    Channel c;
    c.targetNode = 0;
    c.path = path;
    c.interpolation = interpolation;
    c.components = components;
    c.times = std::move(times);
    c.values = std::move(values);
    return c;
}

OptimizedRoundTrip optimizeWriteAndReimport(const QString& input, const OptimizeOptions& options, const QString& output)
{
    OptimizedRoundTrip r;
    Result<GltfDocument> doc = readGltfDocument(input.toStdString());
    if (!doc)
        qFatal("%s", doc.error().toString().c_str());
    r.source = *doc;
    Result<Character> character = importCharacter(r.source);
    if (!character)
        qFatal("%s", character.error().toString().c_str());
    r.original = *character;
    r.optimized = *character;
    KeyframeOptimizer optimizer(options);
    r.stats = optimizer.optimizeCharacter(r.optimized, outputComponentBytes(r.source, r.optimized, options.quantize));
    ExportSettings settings;
    settings.quantize = options.quantize;
    settings.binary = output.endsWith(QLatin1String(".glb"));
    if (const Result<void> measured = measureExportBytes(r.source, r.optimized, r.stats, settings); !measured)
        qFatal("%s", measured.error().toString().c_str());
    ExportOptions exportOptions;
    exportOptions.quantize = options.quantize;
    if (const Result<void> written =
            exportOptimizedDocument(r.source, r.optimized, output.toStdString(), exportOptions);
        !written)
        qFatal("%s", written.error().toString().c_str());
    r.inputBytes = std::uint64_t(QFileInfo(input).size());
    r.writtenBytes = std::uint64_t(QFileInfo(output).size());
    Result<GltfDocument> again = readGltfDocument(output.toStdString());
    if (!again)
        qFatal("%s", again.error().toString().c_str());
    r.written = *again;
    Result<Character> reimported = importCharacter(r.written);
    if (!reimported)
        qFatal("%s", reimported.error().toString().c_str());
    r.reimported = *reimported;
    return r;
}

std::uint64_t ulpDistance(float a, float b)
{
    if (a == b)
        return 0;
    if (std::isnan(a) || std::isnan(b))
        return std::isnan(a) && std::isnan(b) ? 0 : UINT64_MAX;
    std::int32_t ia = 0;
    std::int32_t ib = 0;
    std::memcpy(&ia, &a, 4);
    std::memcpy(&ib, &b, 4);
    // Map the sign-magnitude bit patterns onto a monotonic integer line.
    const std::int64_t la = ia < 0 ? std::int64_t(INT32_MIN) - ia : ia;
    const std::int64_t lb = ib < 0 ? std::int64_t(INT32_MIN) - ib : ib;
    return static_cast<std::uint64_t>(la > lb ? la - lb : lb - la);
}

std::vector<float> probeTimes(const Channel& channel, std::mt19937& random, int randomCount)
{
    std::vector<float> times;
    if (channel.times.empty())
        return times;
    for (std::size_t k = 0; k < channel.times.size(); ++k) {
        const float t = channel.times[k];
        times.push_back(t);
        times.push_back(std::nextafter(t, -INFINITY));
        times.push_back(std::nextafter(t, INFINITY));
        if (k + 1 < channel.times.size()) {
            const float d = channel.times[k + 1] - t;
            for (float f : {0.25f, 0.5f, 0.75f})
                times.push_back(t + f * d);
        }
    }
    std::uniform_real_distribution<float> any(channel.times.front() - 1.0f, channel.times.back() + 1.0f);
    for (int i = 0; i < randomCount; ++i)
        times.push_back(any(random));
    return times;
}

std::uint64_t maxUlpDifference(const Channel& a, const Channel& b, const std::vector<float>& times)
{
    std::vector<float> sa(std::size_t(a.components));
    std::vector<float> sb(std::size_t(b.components));
    std::uint64_t worst = 0;
    for (float t : times) {
        sampleChannel(a, t, sa.data());
        sampleChannel(b, t, sb.data());
        for (std::size_t i = 0; i < sa.size(); ++i)
            worst = std::max(worst, ulpDistance(sa[i], sb[i]));
    }
    return worst;
}

double denseMaxError(const Channel& a, const Channel& b, int perSegment, double errorDistance)
{
    std::vector<float> sa(std::size_t(a.components));
    std::vector<float> sb(std::size_t(b.components));
    double worst = 0.0;
    auto at = [&](float t) {
        sampleChannel(a, t, sa.data());
        sampleChannel(b, t, sb.data());
        worst = std::max(worst, trackValueError(a.path, a.components, sa.data(), sb.data(), errorDistance));
    };
    for (std::size_t k = 0; k < a.times.size(); ++k) {
        at(a.times[k]);
        if (k + 1 < a.times.size())
            for (int s = 1; s <= perSegment; ++s)
                at(a.times[k] + float(s) / float(perSegment + 1) * (a.times[k + 1] - a.times[k]));
    }
    return worst;
}

ValidatorReport runGltfValidator(const QString& file)
{
    ValidatorReport report;
    const QString script = qEnvironmentVariable("RIGSCOPE_GLTF_VALIDATOR");
    if (script.isEmpty()) {
        report.message = QStringLiteral("RIGSCOPE_GLTF_VALIDATOR is not set (packaging/test.sh sets it; or export it "
                                        "to packaging/gltf-validator/validate.mjs after npm ci)");
        return report;
    }
    QProcess node;
    node.start(QStringLiteral("node"), {script, file});
    if (!node.waitForFinished(120000) || node.exitStatus() != QProcess::NormalExit) {
        report.message = QStringLiteral("node %1 %2 did not finish").arg(script, file);
        return report;
    }
    const QByteArray out = node.readAllStandardOutput();
    const QJsonObject json = QJsonDocument::fromJson(out.trimmed()).object();
    if (!json.contains(QStringLiteral("errors"))) {
        report.message = QStringLiteral("validator gave no report (exit %1): %2 %3")
                             .arg(node.exitCode())
                             .arg(QString::fromUtf8(out), QString::fromUtf8(node.readAllStandardError()));
        return report;
    }
    report.ran = true;
    report.errors = json.value(QStringLiteral("errors")).toInt(-1);
    report.message = QString::fromUtf8(out.trimmed());
    return report;
}

} // namespace rigscope::test
