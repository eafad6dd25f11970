// rigscope-cli bounds: live bounding volumes of the skinned meshes per sampled frame, for the clip as a
// whole, and in the bind pose, in world space.
//
// Sampling: --time T (repeatable), --samples N (N times evenly spaced from 0 to the clip's duration) and
// --fps F (0, 1/F, 2/F, ... and the duration) may be combined; the samples are the union of all of them,
// sorted by time, duplicates removed. With --clip and none of them: every key time of the clip. Without
// --clip: the rest pose, one sample at time 0 (and --time/--samples/--fps are a usage error).
//
// Exit codes: 2 for bad usage, including values that cannot be used with this file (unknown clip or mesh,
// a time past the clip's end; the message names the choices); 3 when the file cannot be read or has no
// skinned mesh to bound.

#include "app/cli/cli_command.h"
#include "app/cli/cli_output.h"
#include "core/animation/sample_times.h"
#include "core/common/json_writer.h"
#include "core/evaluation/bind_pose_check.h"
#include "core/evaluation/clip_bounds.h"
#include "core/io/character_import.h"
#include "core/rig/clip_lookup.h"

#include <QCommandLineParser>

#include <algorithm>
#include <cmath>
#include <optional>

namespace rigscope::cli {

namespace {

constexpr qsizetype kMaxSamples = 1000000;
constexpr int kMaxThreads = 1024;

struct BoundsRequest {
    QString file;
    QString clip;               // empty: rest pose
    std::vector<double> times;  // explicit --time values
    std::optional<int> samples; // --samples
    std::optional<double> fps;  // --fps
    QString mesh;               // empty: all skinned meshes combined
    int threads = 0;            // --threads; 0: all hardware threads
    bool json = false;
};

QString fileLabel(const QString& file)
{
    return QStringLiteral("bounds: %1").arg(file);
}

// Parses the options; on failure prints one line and returns the exit code.
std::optional<int> parseRequest(const QStringList& arguments, BoundsRequest& request)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Bounding box, exact minimal sphere and the fraction of vertices outside the bind-pose box of the\n"
        "skinned meshes (world space, combined unless --mesh) per sampled time, plus the clip's bounds\n"
        "(one box and sphere holding every sampled frame) and the bind-pose bounds.\n"
        "Each sample and the clip bounds also give `character`: every skinned mesh and the rigid meshes the\n"
        "skeleton carries (what an engine culls as one object).\n"
        "--time, --samples and --fps combine (union of the times, sorted); with --clip and none of them every\n"
        "key time of the clip is sampled; without --clip the rest pose is the only sample.\n"
        "Exit codes: 0 ok, 2 bad usage (also an unknown clip or mesh, a time past the clip's end),\n"
        "3 unreadable or invalid file, no skinned mesh in it, or a pose whose vertices are not finite."));
    const QCommandLineOption clip(QStringLiteral("clip"),
                                  QStringLiteral("Clip by name, or by index if no clip has that name."),
                                  QStringLiteral("NAME|INDEX"));
    const QCommandLineOption time(QStringLiteral("time"), QStringLiteral("Sample at T seconds (repeatable)."),
                                  QStringLiteral("T"));
    const QCommandLineOption samples(QStringLiteral("samples"),
                                     QStringLiteral("N samples evenly spaced from 0 to the clip's duration."),
                                     QStringLiteral("N"));
    const QCommandLineOption fps(QStringLiteral("fps"), QStringLiteral("Sample at F frames per second."),
                                 QStringLiteral("F"));
    const QCommandLineOption mesh(QStringLiteral("mesh"),
                                  QStringLiteral("Only the skinned mesh with this mesh or node name."),
                                  QStringLiteral("NAME"));
    const QCommandLineOption threads(QStringLiteral("threads"),
                                     QStringLiteral("Worker threads over the frames (default: all cores); the "
                                                    "results are identical for any count."),
                                     QStringLiteral("N"));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Write JSON instead of text."));
    parser.addOptions({clip, time, samples, fps, mesh, threads, json});
    parser.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("The glTF 2.0 character (.glb or .gltf)."));
    const int parsed = parseArguments(parser, QStringLiteral("bounds"), arguments);
    if (parsed >= 0)
        return parsed;

    const QStringList positional = parser.positionalArguments();
    if (positional.size() != 1) {
        printError(QStringLiteral("bounds: expected one FILE, got %1 (try --help)").arg(positional.size()));
        return ExitUsage;
    }
    request.file = positional.front();
    request.clip = parser.value(clip);
    if (parser.isSet(clip) && request.clip.isEmpty()) {
        printError(QStringLiteral("bounds: --clip needs a name or an index"));
        return ExitUsage;
    }
    for (const QString& value : parser.values(time)) {
        bool ok = false;
        const double t = value.toDouble(&ok);
        if (!ok || !std::isfinite(t) || t < 0.0) {
            printError(QStringLiteral("bounds: --time '%1' is not a time in seconds >= 0").arg(value));
            return ExitUsage;
        }
        request.times.push_back(t);
    }
    if (parser.isSet(samples)) {
        bool ok = false;
        const int n = parser.value(samples).toInt(&ok);
        if (!ok || n < 1 || n > kMaxSamples) {
            printError(QStringLiteral("bounds: --samples '%1' is not a count from 1 to %2")
                           .arg(parser.value(samples), QString::number(kMaxSamples)));
            return ExitUsage;
        }
        request.samples = n;
    }
    if (parser.isSet(fps)) {
        bool ok = false;
        const double f = parser.value(fps).toDouble(&ok);
        if (!ok || !std::isfinite(f) || f <= 0.0) {
            printError(QStringLiteral("bounds: --fps '%1' is not a rate > 0").arg(parser.value(fps)));
            return ExitUsage;
        }
        request.fps = f;
    }
    if (request.clip.isEmpty() && (!request.times.empty() || request.samples || request.fps)) {
        printError(
            QStringLiteral("bounds: --time, --samples and --fps need --clip (without it the rest pose is bounded)"));
        return ExitUsage;
    }
    request.mesh = parser.value(mesh);
    if (parser.isSet(mesh) && request.mesh.isEmpty()) {
        printError(QStringLiteral("bounds: --mesh needs a name"));
        return ExitUsage;
    }
    if (parser.isSet(threads)) {
        bool ok = false;
        const int n = parser.value(threads).toInt(&ok);
        if (!ok || n < 1 || n > kMaxThreads) {
            printError(QStringLiteral("bounds: --threads '%1' is not a count from 1 to %2")
                           .arg(parser.value(threads), QString::number(kMaxThreads)));
            return ExitUsage;
        }
        request.threads = n;
    }
    request.json = parser.isSet(json);
    return std::nullopt;
}

int findClipOrReport(const Character& character, const QString& wanted, const QString& file)
{
    const int index = findClip(character, wanted.toStdString());
    if (index < 0)
        printError(QStringLiteral("%1: no clip '%2' (%3)")
                       .arg(fileLabel(file), wanted, QString::fromStdString(describeClips(character))));
    return index;
}

// Indices into buildSkinnedMeshData order whose node or mesh is called `wanted`; empty after an error.
std::optional<std::vector<int>> findMeshes(const Character& character, const std::vector<SkinnedMeshData>& meshes,
                                           const QString& wanted, const QString& file)
{
    std::vector<int> selection;
    if (wanted.isEmpty())
        return selection;
    QStringList choices;
    for (std::size_t i = 0; i < meshes.size(); ++i) {
        const QString node = QString::fromStdString(character.nodes[meshes[i].node].name);
        const QString mesh = QString::fromStdString(character.meshes[meshes[i].mesh].name);
        if (node == wanted || mesh == wanted)
            selection.push_back(int(i));
        choices << (node == mesh || mesh.isEmpty() ? QStringLiteral("'%1'").arg(node)
                                                   : QStringLiteral("'%1' (node '%2')").arg(mesh, node));
    }
    if (selection.empty()) {
        printError(QStringLiteral("%1: no skinned mesh '%2' (skinned meshes: %3)")
                       .arg(fileLabel(file), wanted, choices.join(QStringLiteral(", "))));
        return std::nullopt;
    }
    return selection;
}

void write(JsonWriter& json, const glm::vec3& v)
{
    json.vector3(double(v.x), double(v.y), double(v.z));
}

// {"aabb": {"min", "max"}, "sphere": {"center", "radius"}} as members of the object being written.
void writeMembers(JsonWriter& json, const Aabb& box, const Sphere& sphere)
{
    json.key("aabb");
    json.beginObject();
    json.key("min");
    write(json, box.min);
    json.key("max");
    write(json, box.max);
    json.endObject();
    json.key("sphere");
    json.beginObject();
    json.key("center");
    write(json, sphere.center);
    json.key("radius");
    json.value(double(sphere.radius));
    json.endObject();
}

void writeVolumes(JsonWriter& json, std::string_view name, const Aabb& box, const Sphere& sphere)
{
    json.key(name);
    json.beginObject();
    writeMembers(json, box, sphere);
    json.endObject();
}

QString text(const glm::vec3& v)
{
    return QStringLiteral("(%1, %2, %3)").arg(v.x, 0, 'g', 7).arg(v.y, 0, 'g', 7).arg(v.z, 0, 'g', 7);
}

QString text(const Aabb& box, const Sphere& sphere)
{
    return QStringLiteral("box min %1 max %2, sphere centre %3 radius %4")
        .arg(text(box.min), text(box.max), text(sphere.center))
        .arg(sphere.radius, 0, 'g', 7);
}

} // namespace

int runBounds(const QStringList& arguments)
{
    BoundsRequest request;
    if (const std::optional<int> exit = parseRequest(arguments, request))
        return *exit;

    const Result<Character> loaded = loadCharacter(request.file.toStdString());
    if (!loaded) {
        Error error = loaded.error();
        if (error.file.empty())
            error.file = request.file.toStdString();
        printError(error);
        return ExitInvalidInput;
    }
    const Character& character = *loaded;
    if (character.skinnedMeshNodes().empty()) {
        printError(QStringLiteral("%1: no skinned mesh to bound").arg(fileLabel(request.file)));
        return ExitInvalidInput;
    }

    const Clip* clip = nullptr;
    if (!request.clip.isEmpty()) {
        const int index = findClipOrReport(character, request.clip, request.file);
        if (index < 0)
            return ExitUsage;
        clip = &character.clips[std::size_t(index)];
    }

    std::vector<float> times;
    if (!clip) {
        times.push_back(0.0f);
    } else {
        const float duration = clip->duration();
        for (double t : request.times) {
            if (t > double(duration)) {
                printError(QStringLiteral("%1: --time %2 is past the end of clip '%3' (duration %4 s)")
                               .arg(fileLabel(request.file), QString::number(t), QString::fromStdString(clip->name),
                                    QString::number(double(duration))));
                return ExitUsage;
            }
            times.push_back(float(t));
        }
        if (request.samples) {
            const std::vector<float> even = evenSampleTimes(duration, *request.samples);
            times.insert(times.end(), even.begin(), even.end());
        }
        if (request.fps) {
            if (double(duration) * *request.fps > double(kMaxSamples)) {
                printError(QStringLiteral("%1: --fps %2 gives more than %3 samples over %4 s")
                               .arg(fileLabel(request.file), QString::number(*request.fps),
                                    QString::number(kMaxSamples), QString::number(double(duration))));
                return ExitUsage;
            }
            const std::vector<float> rate = rateSampleTimes(duration, *request.fps);
            times.insert(times.end(), rate.begin(), rate.end());
        }
        if (times.empty())
            times = boundsSampleTimes(clip);
        std::sort(times.begin(), times.end());
        times.erase(std::unique(times.begin(), times.end()), times.end());
    }

    const CharacterEvaluation evaluation(character);
    const std::vector<SkinnedMeshData>& meshData = evaluation.skinnedMeshes();
    const std::optional<std::vector<int>> selection = findMeshes(character, meshData, request.mesh, request.file);
    if (!selection)
        return ExitUsage;
    FrameEvaluatorOptions frameOptions;
    frameOptions.selection = *selection;
    const FrameEvaluator evaluator(evaluation, frameOptions);
    ClipBoundsOptions clipOptions;
    clipOptions.threads = request.threads;
    const ClipBounds bounds = computeClipBounds(evaluation, frameOptions, clip, times, clipOptions);
    if (!bounds.finite) {
        const auto bad = std::find_if(bounds.frames.begin(), bounds.frames.end(),
                                      [](const FrameBounds& frame) { return !frame.finite; });
        printError(QStringLiteral("%1: %2 at t=%3 s: skinned or attached vertices are not finite (a position, joint "
                                  "transform or key overflows); no bounds can be given")
                       .arg(fileLabel(request.file),
                            clip ? QStringLiteral("clip '") + QString::fromStdString(clip->name) + QLatin1Char('\'')
                                 : QStringLiteral("rest pose"),
                            QString::number(double(bad->time))));
        return ExitInvalidInput;
    }

    // The GUI's explanation of a bind box that does not hold the rest pose (a scaled mesh node, stale inverse
    // bind matrices): without it "100 % outside the bind-pose box" reads as a broken measurement.
    const BindPoseCheck bindCheck = checkRestBindPose(evaluation);

    if (request.json) {
        // Written as text directly: with thousands of samples a QJsonObject tree was most of the output's
        // cost (core/common/json_writer.h).
        JsonWriter json;
        json.beginObject();
        json.key("file");
        json.value(request.file.toStdString());
        json.key("clip");
        if (clip)
            json.value(clip->name);
        else
            json.null();
        json.key("samples");
        json.beginArray();
        for (const FrameBounds& frame : bounds.frames) {
            json.beginObject();
            json.key("time");
            json.value(double(frame.time));
            writeMembers(json, frame.box, frame.sphere);
            json.key("outsideBindPose");
            json.value(double(frame.outsideBindPose));
            writeVolumes(json, "character", frame.character.box, frame.character.sphere);
            json.endObject();
        }
        json.endArray();
        json.key("clipBounds");
        json.beginObject();
        writeMembers(json, bounds.box, bounds.sphere);
        writeVolumes(json, "character", bounds.character.box, bounds.character.sphere);
        json.endObject();
        writeVolumes(json, "bindPose", evaluator.bindPose().box, evaluator.bindPose().sphere);
        json.key("findings");
        json.beginArray();
        if (!bindCheck.agrees)
            json.value(bindCheck.explanation);
        json.endArray();
        json.endObject();
        printJsonText(json.text());
        return ExitOk;
    }

    const std::size_t meshCount = selection->empty() ? meshData.size() : selection->size();
    const QString pose =
        clip ? QStringLiteral("clip '%1' (%2 s)").arg(printable(clip->name), QString::number(double(clip->duration())))
             : QStringLiteral("rest pose");
    QString out =
        QStringLiteral("%1: %2, %3 sample%4, %5 skinned mesh%6 (%7 vertices)\n")
            .arg(printable(request.file), pose, QString::number(bounds.frames.size()),
                 bounds.frames.size() == 1 ? QString() : QStringLiteral("s"), QString::number(meshCount),
                 meshCount == 1 ? QString() : QStringLiteral("es"), QString::number(evaluator.selectedVertexCount()));
    for (const FrameBounds& frame : bounds.frames)
        out += QStringLiteral("t=%1 s: %2, %3% outside the bind-pose box\n    character: %4\n")
                   .arg(double(frame.time), 0, 'g', 7)
                   .arg(text(frame.box, frame.sphere))
                   .arg(100.0 * frame.outsideBindPose, 0, 'f', 2)
                   .arg(text(frame.character.box, frame.character.sphere));
    out += QStringLiteral("clip bounds: %1\n    character: %2\n")
               .arg(text(bounds.box, bounds.sphere), text(bounds.character.box, bounds.character.sphere));
    out += QStringLiteral("bind pose: %1\n").arg(text(evaluator.bindPose().box, evaluator.bindPose().sphere));
    if (!bindCheck.agrees)
        out += QStringLiteral("finding: ") + printable(bindCheck.explanation) + QLatin1Char('\n');
    printOut(out);
    return ExitOk;
}

} // namespace rigscope::cli
