// rigscope-cli info FILE [--json]: what a character file contains, counted as the file has it (one entry
// per glTF node, skin, mesh and animation), plus what the import had to warn about.
#include "app/cli/cli_command.h"
#include "app/cli/cli_output.h"

#include "core/io/character_import.h"

#include <QJsonArray>
#include <QJsonObject>

#include <algorithm>
#include <cmath>

namespace rigscope::cli {

namespace {

std::size_t keyCount(const Clip& clip)
{
    std::size_t keys = 0;
    for (const Channel& channel : clip.channels)
        keys += channel.keyCount();
    return keys;
}

// Seconds rounded to microseconds: a float key time printed as a double shows noise digits (0.66666668).
double seconds(float t)
{
    return std::round(double(t) * 1e6) / 1e6;
}

QJsonObject toJson(const Character& c, const QString& file)
{
    QJsonArray nodes;
    for (int i = 0; i < int(c.nodes.size()); ++i)
        nodes.append(QJsonObject{{QStringLiteral("index"), i},
                                 {QStringLiteral("name"), QString::fromStdString(c.nodes[std::size_t(i)].name)},
                                 {QStringLiteral("parent"), c.nodes[std::size_t(i)].parent}});
    QJsonArray skins;
    for (const Skin& skin : c.skins) {
        QJsonArray joints;
        for (int joint : skin.joints)
            joints.append(joint);
        skins.append(QJsonObject{{QStringLiteral("name"), QString::fromStdString(skin.name)},
                                 {QStringLiteral("joints"), joints},
                                 {QStringLiteral("skeleton"), skin.skeleton}});
    }
    QJsonArray meshes;
    for (const Mesh& mesh : c.meshes) {
        QJsonArray primitives;
        for (const Primitive& p : mesh.primitives)
            primitives.append(QJsonObject{{QStringLiteral("vertices"), qint64(p.vertexCount())},
                                          {QStringLiteral("triangles"), qint64(p.triangleCount())},
                                          {QStringLiteral("influences"), p.influences}});
        meshes.append(QJsonObject{{QStringLiteral("name"), QString::fromStdString(mesh.name)},
                                  {QStringLiteral("primitives"), primitives}});
    }
    QJsonArray clips;
    for (const Clip& clip : c.clips)
        clips.append(QJsonObject{{QStringLiteral("name"), QString::fromStdString(clip.name)},
                                 {QStringLiteral("duration"), seconds(clip.duration())},
                                 {QStringLiteral("channels"), qint64(clip.channels.size())},
                                 {QStringLiteral("keys"), qint64(keyCount(clip))}});
    QJsonArray warnings;
    for (const std::string& w : c.warnings)
        warnings.append(QString::fromStdString(w));
    return QJsonObject{{QStringLiteral("file"), file},   {QStringLiteral("nodes"), nodes},
                       {QStringLiteral("skins"), skins}, {QStringLiteral("meshes"), meshes},
                       {QStringLiteral("clips"), clips}, {QStringLiteral("warnings"), warnings}};
}

// A name as the summary shows it; an unnamed object by its place in the file.
QString label(const std::string& name, const char* array, std::size_t index)
{
    return name.empty() ? QLatin1String(array) + QLatin1Char('[') + QString::number(index) + QLatin1Char(']')
                        : printable(name);
}

QString summary(const Character& c, const QString& file)
{
    QString out;
    out += printable(file) + QLatin1Char('\n');
    out += QStringLiteral("  nodes:  %1 (%2 roots in the scene)\n")
               .arg(QString::number(c.nodes.size()), QString::number(c.sceneRoots.size()));
    out += QStringLiteral("  skins:  %1\n").arg(c.skins.size());
    for (std::size_t i = 0; i < c.skins.size(); ++i) {
        const Skin& s = c.skins[i];
        out += QStringLiteral("    %1: %2 joints").arg(label(s.name, "skins", i), QString::number(s.joints.size()));
        if (s.skeleton >= 0)
            out += QStringLiteral(", skeleton '%1'").arg(printable(c.nodes[std::size_t(s.skeleton)].name));
        out += QLatin1Char('\n');
    }
    out += QStringLiteral("  meshes: %1\n").arg(c.meshes.size());
    for (std::size_t i = 0; i < c.meshes.size(); ++i) {
        const Mesh& m = c.meshes[i];
        std::size_t vertices = 0, triangles = 0;
        int influences = 0;
        for (const Primitive& p : m.primitives) {
            vertices += p.vertexCount();
            triangles += p.triangleCount();
            influences = std::max(influences, p.influences);
        }
        out += QStringLiteral("    %1: %2 primitive(s), %3 vertices, %4 triangles, %5 influences per vertex\n")
                   .arg(label(m.name, "meshes", i), QString::number(m.primitives.size()), QString::number(vertices),
                        QString::number(triangles), QString::number(influences));
    }
    out += QStringLiteral("  clips:  %1\n").arg(c.clips.size());
    for (std::size_t i = 0; i < c.clips.size(); ++i) {
        const Clip& clip = c.clips[i];
        out += QStringLiteral("    %1: %2 s, %3 channels, %4 keys\n")
                   .arg(label(clip.name, "animations", i), QString::number(double(clip.duration()), 'f', 3),
                        QString::number(clip.channels.size()), QString::number(keyCount(clip)));
    }
    if (c.warnings.empty()) {
        out += QStringLiteral("  warnings: none\n");
    } else {
        out += QStringLiteral("  warnings: %1\n").arg(c.warnings.size());
        for (const std::string& w : c.warnings)
            out += QStringLiteral("    ") + printable(w) + QLatin1Char('\n');
    }
    return out;
}

} // namespace

int runInfo(const QStringList& arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Summary of a rigged glTF character: nodes, skins, meshes, clips and import warnings."));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print one JSON object instead of text."));
    parser.addOption(json);
    parser.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("A .gltf or .glb file."));
    if (const int code = parseArguments(parser, QStringLiteral("info"), arguments); code >= 0)
        return code;
    const QStringList files = parser.positionalArguments();
    if (files.size() != 1) {
        printError(files.isEmpty() ? QStringLiteral("info: missing FILE (try 'rigscope-cli info --help')")
                                   : QStringLiteral("info: expected one FILE, got %1").arg(files.size()));
        return ExitUsage;
    }
    const QString file = files.front();
    Result<Character> character = loadCharacter(file.toStdString());
    if (!character) {
        printError(character.error());
        return ExitInvalidInput;
    }
    if (parser.isSet(json))
        printJson(toJson(*character, file));
    else
        printOut(summary(*character, file));
    return ExitOk;
}

} // namespace rigscope::cli
