// rigscope-cli optimize FILE [--mode meep|lossless|lossy] [--tolerance T] [--tolerance-rotation DEG]
//                      [--error-distance D] [-o OUT] [--force] [--json]
// Keyframe reduction statistics per track, clip and file; with -o, an optimized copy of the file.
#include "app/cli/cli_command.h"
#include "app/cli/cli_output.h"

#include "core/io/character_import.h"
#include "core/io/gltf_document.h"
#include "core/optimize/keyframe_optimizer.h"
#include "core/optimize/optimized_export.h"
#include "core/profile/vrm_meta.h"
#include "core/output/input_protection.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>

#include <cmath>
#include <numbers>

namespace rigscope::cli {

namespace {

const char* const kCommand = "optimize";

QString nodeLabel(const TrackStats& track)
{
    // Names are what artists recognise; an unnamed node is named by its place in the file.
    return track.nodeName.empty() ? QStringLiteral("nodes[%1]").arg(track.node) : printable(track.nodeName);
}

// The counts TrackStats and ReductionTotals share, under the names the JSON gives them.
template <typename Counts> QJsonObject countsJson(const Counts& t)
{
    return QJsonObject{{QStringLiteral("keysBefore"), qint64(t.keysBefore)},
                       {QStringLiteral("keysAfter"), qint64(t.keysAfter)},
                       {QStringLiteral("fileKeysAfter"), qint64(t.fileKeysAfter)},
                       {QStringLiteral("removedSameTime"), qint64(t.removedSameTime)},
                       {QStringLiteral("removedConstant"), qint64(t.removedConstant)},
                       {QStringLiteral("removedByTolerance"), qint64(t.removedByTolerance)},
                       {QStringLiteral("bytesBefore"), qint64(t.bytesBefore)},
                       {QStringLiteral("bytesAfter"), qint64(t.bytesAfter)},
                       {QStringLiteral("maxError"), t.maxError}};
}

QJsonObject toJson(const ReductionTotals& t)
{
    QJsonObject json = countsJson(t);
    json.insert(QStringLiteral("tracks"), qint64(t.tracks));
    json.insert(QStringLiteral("percentKeysSaved"), t.percentKeysSaved());
    json.insert(QStringLiteral("percentSaved"), t.percentBytesSaved());
    return json;
}

QJsonObject toJson(const TrackStats& t)
{
    QJsonObject json = countsJson(t);
    json.insert(QStringLiteral("node"), nodeLabel(t));
    json.insert(QStringLiteral("path"), QString::fromLatin1(toString(t.path)));
    json.insert(QStringLiteral("interpolation"), QString::fromLatin1(toString(t.interpolation)));
    return json;
}

QJsonArray toJson(const std::vector<std::string>& warnings)
{
    QJsonArray json;
    for (const std::string& warning : warnings)
        json.append(QString::fromStdString(warning));
    return json;
}

QJsonObject toJson(const FileStats& stats, const QString& file, OptimizeMode mode,
                   const std::vector<std::string>& warnings)
{
    QJsonArray clips;
    for (const ClipStats& clip : stats.clips) {
        QJsonArray tracks;
        for (const TrackStats& track : clip.tracks)
            tracks.append(toJson(track));
        clips.append(QJsonObject{{QStringLiteral("name"), QString::fromStdString(clip.name)},
                                 {QStringLiteral("tracks"), tracks},
                                 {QStringLiteral("totals"), toJson(clip.totals)}});
    }
    QJsonObject json{{QStringLiteral("file"), file},
                     {QStringLiteral("mode"), QString::fromLatin1(toString(mode))},
                     {QStringLiteral("clips"), clips},
                     {QStringLiteral("totals"), toJson(stats.totals)},
                     {QStringLiteral("fileBytesBefore"), qint64(stats.fileBytesBefore)},
                     {QStringLiteral("fileBytesAfter"), qint64(stats.fileBytesAfter)},
                     {QStringLiteral("percentFileSaved"), stats.percentFileBytesSaved()},
                     {QStringLiteral("timeAccessorsBefore"), qint64(stats.timeAccessorsBefore)},
                     {QStringLiteral("timeAccessorsAfter"), qint64(stats.timeAccessorsAfter)},
                     {QStringLiteral("warnings"), toJson(warnings)}};
    return json;
}

QString totalsLine(const QString& label, const ReductionTotals& t)
{
    return QStringLiteral("  %1: %2 tracks, keys %3 -> %4 (%5% fewer), %6 in the file, bytes %7 -> %8 (%9% saved), max "
                          "error %10\n")
        .arg(label)
        .arg(t.tracks)
        .arg(t.keysBefore)
        .arg(t.keysAfter)
        .arg(t.percentKeysSaved(), 0, 'f', 1)
        .arg(t.fileKeysAfter)
        .arg(t.bytesBefore)
        .arg(t.bytesAfter)
        .arg(t.percentBytesSaved(), 0, 'f', 1)
        .arg(t.maxError, 0, 'g', 4);
}

QString table(const FileStats& stats, const QString& file, OptimizeMode mode, const std::vector<std::string>& warnings)
{
    QString out = QStringLiteral("%1 (mode %2)\n").arg(printable(file), QString::fromLatin1(toString(mode)));
    for (std::size_t c = 0; c < stats.clips.size(); ++c) {
        const ClipStats& clip = stats.clips[c];
        const QString name = clip.name.empty() ? QStringLiteral("animations[%1]").arg(c) : printable(clip.name);
        out += QStringLiteral("clip '%1'\n").arg(name);
        out += QStringLiteral("  %1 %2 %3 %4 %5 %6 %7 %8 %9 %10 %11\n")
                   .arg(QStringLiteral("node"), -28)
                   .arg(QStringLiteral("path"), -11)
                   .arg(QStringLiteral("interp"), -11)
                   .arg(QStringLiteral("before"), 7)
                   .arg(QStringLiteral("after"), 7)
                   .arg(QStringLiteral("inFile"), 7)
                   .arg(QStringLiteral("sameT"), 6)
                   .arg(QStringLiteral("const"), 6)
                   .arg(QStringLiteral("toler"), 6)
                   .arg(QStringLiteral("bytes"), 17)
                   .arg(QStringLiteral("maxError"), 10);
        for (const TrackStats& t : clip.tracks) {
            // The name is joined, not substituted: one holding "%2" would take the next argument.
            out += QStringLiteral("  ") + nodeLabel(t).left(28).leftJustified(28) +
                   QStringLiteral(" %1 %2 %3 %4 %5 %6 %7 %8 %9 %10\n")
                       .arg(QString::fromLatin1(toString(t.path)), -11)
                       .arg(QString::fromLatin1(toString(t.interpolation)), -11)
                       .arg(t.keysBefore, 7)
                       .arg(t.keysAfter, 7)
                       .arg(t.fileKeysAfter, 7)
                       .arg(t.removedSameTime, 6)
                       .arg(t.removedConstant, 6)
                       .arg(t.removedByTolerance, 6)
                       .arg(QStringLiteral("%1->%2").arg(t.bytesBefore).arg(t.bytesAfter), 17)
                       .arg(t.maxError, 10, 'g', 4);
        }
        out += totalsLine(QStringLiteral("clip total"), clip.totals);
    }
    out += totalsLine(QStringLiteral("file total"), stats.totals);
    out += QStringLiteral("  file: %1 -> %2 bytes (%3% saved), time arrays %4 -> %5\n")
               .arg(stats.fileBytesBefore)
               .arg(stats.fileBytesAfter)
               .arg(stats.percentFileBytesSaved(), 0, 'f', 1)
               .arg(stats.timeAccessorsBefore)
               .arg(stats.timeAccessorsAfter);
    // What the reduction did not touch (an untargeted channel, an image not found) is said, not dropped.
    for (const std::string& warning : warnings)
        out += QStringLiteral("  warning: ") + printable(warning) + QLatin1Char('\n');
    return out;
}

// A finite number >= 0 (or > 0 when `positive`); false with a message otherwise.
bool parseTolerance(const QCommandLineParser& parser, const QString& option, bool positive, double& value)
{
    bool ok = false;
    value = parser.value(option).toDouble(&ok);
    if (!ok || !std::isfinite(value) || value < 0.0 || (positive && value == 0.0)) {
        printError(QStringLiteral("%1: --%2 must be a finite number %3 0, not '%4'")
                       .arg(QLatin1String(kCommand), option, positive ? QStringLiteral(">") : QStringLiteral(">="),
                            parser.value(option)));
        return false;
    }
    return true;
}

} // namespace

int runOptimize(const QStringList& arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Keyframe reduction: per track, clip and file, keys and bytes before/after and the error introduced.\n"
        "Modes: meep (three.js KeyframeTrack.optimize rules), lossless (default; the curve does not change),\n"
        "lossy (keys interpolation reproduces within a tolerance; the error is measured against the input).\n"
        "--tolerance T sets translation, scale and weights tolerances to T (file units) and the rotation\n"
        "tolerance to the angle whose chord at unit distance is T, 2*asin(T/2); with --error-distance D the\n"
        "rotation error is the displacement 2*D*sin(angle/2) of a point at distance D, and its tolerance is T.\n"
        "--tolerance-rotation DEG overrides the rotation tolerance (an angle). Defaults: T = 0.0001.\n"
        "maxError is in the path's unit: file units (translation), scale factor, radians (rotation; file\n"
        "units with --error-distance), morph weight. 'node' is the node's name, or nodes[i] when unnamed.\n"
        "--quantize stores rotations and morph weights as normalized 16-bit integers (glTF core); the\n"
        "rounding is counted in maxError and lossy budgets it within the tolerance.\n"
        "keysAfter, the removed counts and percentKeysSaved are the mode's rule applied to each track (meep:\n"
        "exactly three.js's); fileKeysAfter ('inFile') is what the written file stores, which differs where\n"
        "the reduced keys would cost more bytes than sharing a time array with other tracks.\n"
        "Bytes are what the files hold: bytesBefore/bytesAfter per track are its sampler accessors in the\n"
        "input and in the optimized file (an accessor shared by several tracks counts for the first one);\n"
        "fileBytesBefore/fileBytesAfter are the whole files (after is exact, -o or not).\n"
        "-o writes the optimized copy (.glb or .gltf); it never overwrites FILE unless --force is given.\n"
        "A VRM keeps its VRM extensions; one whose licence forbids modification is refused (exit 3) unless --force."));
    parser.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("The glTF 2.0 character (.glb or .gltf)."));
    const QCommandLineOption modeOption(QStringLiteral("mode"), QStringLiteral("meep, lossless or lossy."),
                                        QStringLiteral("mode"), QStringLiteral("lossless"));
    const QCommandLineOption toleranceOption(
        QStringLiteral("tolerance"), QStringLiteral("Lossy tolerance in file units (see above)."), QStringLiteral("T"));
    const QCommandLineOption rotationOption(QStringLiteral("tolerance-rotation"),
                                            QStringLiteral("Lossy rotation tolerance in degrees."),
                                            QStringLiteral("DEG"));
    const QCommandLineOption distanceOption(QStringLiteral("error-distance"),
                                            QStringLiteral("Measure rotation error as displacement at D file units."),
                                            QStringLiteral("D"));
    const QCommandLineOption outputOption(QStringList{QStringLiteral("o"), QStringLiteral("output")},
                                          QStringLiteral("Write the optimized file here."), QStringLiteral("OUT"));
    const QCommandLineOption forceOption(
        QStringLiteral("force"),
        QStringLiteral("Allow -o to name FILE itself, and to write a VRM whose licence forbids modification."));
    const QCommandLineOption jsonOption(QStringLiteral("json"), QStringLiteral("Print JSON instead of a table."));
    const QCommandLineOption quantizeOption(QStringLiteral("quantize"),
                                            QStringLiteral("Rotations and morph weights as normalized int16."));
    for (const QCommandLineOption* option : {&modeOption, &toleranceOption, &rotationOption, &distanceOption,
                                             &outputOption, &forceOption, &jsonOption, &quantizeOption})
        parser.addOption(*option);
    if (const int code = parseArguments(parser, QLatin1String(kCommand), arguments); code >= 0)
        return code;

    const QStringList positional = parser.positionalArguments();
    if (positional.size() != 1) {
        printError(QStringLiteral("%1: expected one FILE, got %2 (try --help)")
                       .arg(QLatin1String(kCommand))
                       .arg(positional.size()));
        return ExitUsage;
    }
    const QString file = positional.front();
    const std::optional<OptimizeMode> mode = parseOptimizeMode(parser.value(modeOption).toStdString());
    if (!mode) {
        printError(QStringLiteral("%1: unknown --mode '%2' (meep, lossless or lossy)")
                       .arg(QLatin1String(kCommand), parser.value(modeOption)));
        return ExitUsage;
    }
    const bool anyTolerance =
        parser.isSet(toleranceOption) || parser.isSet(rotationOption) || parser.isSet(distanceOption);
    if (anyTolerance && *mode != OptimizeMode::Lossy) {
        printError(QStringLiteral("%1: --tolerance, --tolerance-rotation and --error-distance need --mode lossy")
                       .arg(QLatin1String(kCommand)));
        return ExitUsage;
    }
    OptimizeOptions options;
    options.mode = *mode;
    options.quantize = parser.isSet(quantizeOption);
    double distance = 0.0;
    if (parser.isSet(distanceOption) && !parseTolerance(parser, QStringLiteral("error-distance"), true, distance))
        return ExitUsage;
    double linear = 1e-4;
    if (parser.isSet(toleranceOption) && !parseTolerance(parser, QStringLiteral("tolerance"), false, linear))
        return ExitUsage;
    options.tolerances = OptimizeTolerances::fromLinear(linear, distance);
    if (parser.isSet(rotationOption)) {
        double degrees = 0.0;
        if (!parseTolerance(parser, QStringLiteral("tolerance-rotation"), false, degrees))
            return ExitUsage;
        if (degrees > 180.0) {
            printError(QStringLiteral("%1: --tolerance-rotation must be at most 180 degrees, not %2")
                           .arg(QLatin1String(kCommand))
                           .arg(degrees));
            return ExitUsage;
        }
        options.tolerances.rotation =
            OptimizeTolerances::rotationFromAngle(degrees * std::numbers::pi / 180.0, distance);
    }

    const QString output = parser.value(outputOption);
    if (parser.isSet(outputOption)) {
        const QString suffix = QFileInfo(output).suffix().toLower();
        if (suffix != QLatin1String("glb") && suffix != QLatin1String("gltf")) {
            printError(
                QStringLiteral("%1: -o %2: the output must end in .glb or .gltf").arg(QLatin1String(kCommand), output));
            return ExitUsage;
        }
    }

    Result<GltfDocument> document = readGltfDocument(file.toStdString());
    if (!document) {
        printError(document.error());
        return ExitInvalidInput;
    }
    // Checked against the files just read before anything is computed: naming an input is bad usage. --force
    // allows FILE itself, never its buffers or images.
    const std::string mayReplace = parser.isSet(forceOption) ? file.toStdString() : std::string();
    if (Result<void> allowed = checkOutputDestination(output.toStdString(), mayReplace); !allowed) {
        const bool forceAllows = checkOutputDestination(output.toStdString(), file.toStdString()).ok();
        printError(QString::fromStdString(allowed.error().toString()) +
                   (forceAllows ? QStringLiteral(" (add --force to allow)") : QString()));
        return ExitUsage;
    }
    Result<Character> character = importCharacter(*document);
    if (!character) {
        printError(character.error());
        return ExitInvalidInput;
    }
    const std::vector<std::vector<int>> componentBytes = outputComponentBytes(*document, *character, options.quantize);
    KeyframeOptimizer optimizer(options);
    FileStats stats = optimizer.optimizeCharacter(*character, componentBytes);
    ExportSettings settings;
    settings.quantize = options.quantize;
    settings.binary = !parser.isSet(outputOption) || QFileInfo(output).suffix().toLower() == QLatin1String("glb");
    // A file the writer cannot rewrite (an unsupported extension) still gets its key statistics; its byte
    // figures then stay the optimizer's per-track model, and -o is refused.
    const Result<void> measured = measureExportBytes(*document, *character, stats, settings);
    if (!measured) {
        printError(measured.error());
        if (parser.isSet(outputOption)) // the file's content cannot be rewritten: invalid input, nothing written
            return ExitInvalidInput;
    }
    if (parser.isSet(outputOption)) {
        // An optimized copy is a modification: a VRM licence that forbids it refuses the run.
        Result<std::optional<std::string>> licence = checkVrmModificationLicence(*document, parser.isSet(forceOption));
        if (!licence) {
            Error error = licence.error();
            error.message += " (--force writes it anyway)";
            printError(error);
            return ExitInvalidInput;
        }
        if (*licence)
            printError(QString::fromStdString("warning: " + document->path + ": " + **licence));
    }

    std::vector<std::string> findings; // the writer's (images embedded for another folder)
    if (parser.isSet(outputOption)) {
        ExportOptions exportOptions;
        exportOptions.allowOverwritingSource = parser.isSet(forceOption);
        exportOptions.quantize = options.quantize;
        exportOptions.writeDespiteLicence = parser.isSet(forceOption);
        if (Result<void> written =
                exportOptimizedDocument(*document, *character, output.toStdString(), exportOptions, &findings);
            !written) {
            Error error = written.error();
            if (error.file.empty())
                error.file = output.toStdString();
            printError(error);
            return ExitFailure;
        }
        stats.fileBytesAfter = static_cast<std::uint64_t>(QFileInfo(output).size()); // what was written
    }
    if (parser.isSet(jsonOption)) {
        QJsonObject json = toJson(stats, file, *mode, character->warnings);
        if (!findings.empty()) {
            QJsonArray lines;
            for (const std::string& finding : findings)
                lines.append(QString::fromStdString(finding));
            json.insert(QStringLiteral("findings"), lines);
        }
        printJson(json);
    } else {
        QString text = table(stats, file, *mode, character->warnings);
        for (const std::string& finding : findings)
            text += QStringLiteral("finding: ") + printable(finding) + QLatin1Char('\n');
        printOut(text);
    }
    return ExitOk;
}

} // namespace rigscope::cli
