#include "core/profile/engine_mappings.h"

#include <QList>

#include <algorithm>

namespace rigscope {

namespace {

std::string withoutFolders(const std::string& file)
{
    const std::size_t slash = file.find_last_of("/\\");
    return slash == std::string::npos ? file : file.substr(slash + 1);
}

// YAML: a plain scalar unless the text could be read as something else; then single-quoted ('' for ').
QByteArray yamlScalar(const std::string& text)
{
    const bool plain = !text.empty() && text.find_first_of(":#'\"{}[],&*!|>%@`\t\n\r") == std::string::npos &&
                       text.front() != ' ' && text.back() != ' ' && text.front() != '-' && text.front() != '?';
    if (plain)
        return QByteArray::fromStdString(text);
    QByteArray out = "'";
    for (char c : text)
        out += c == '\'' ? QByteArray("''") : QByteArray(1, c);
    return out + "'";
}

QByteArray godotString(const std::string& text)
{
    QByteArray out = "\"";
    for (char c : text) {
        if (c == '"' || c == '\\')
            out += '\\';
        out += c;
    }
    return out + "\"";
}

// The mapped (bone, joint name) pairs.
std::vector<std::pair<HumanBone, std::string>> mappedNames(const Character& character, const BoneMapping& mapping)
{
    std::vector<std::pair<HumanBone, std::string>> out;
    if (mapping.skin < 0 || mapping.skin >= int(character.skins.size()))
        return out;
    const std::vector<int>& joints = character.skins[std::size_t(mapping.skin)].joints;
    for (const HumanBoneInfo& row : humanBoneTable()) {
        const int j = mapping.jointOf(row.bone);
        if (j < 0 || joints[std::size_t(j)] < 0 || joints[std::size_t(j)] >= int(character.nodes.size()))
            continue;
        const std::string& name = character.nodes[std::size_t(joints[std::size_t(j)])].name;
        if (!name.empty())
            out.emplace_back(row.bone, name);
    }
    return out;
}

// Godot's SkeletonProfileHumanoid order: body and head, left arm and hand, right arm and hand, legs.
std::vector<HumanBone> godotOrder()
{
    using B = HumanBone;
    std::vector<B> order{B::Hips, B::Spine, B::Chest, B::UpperChest, B::Neck, B::Head, B::EyeLeft, B::EyeRight, B::Jaw};
    for (int side = 0; side < 2; ++side) {
        for (B b : {B::ShoulderLeft, B::UpperArmLeft, B::ForearmLeft, B::HandLeft})
            order.push_back(B(toIndex(b) + side));
        for (int i = toIndex(B::ThumbMetacarpalLeft); i < 55; i += 2)
            order.push_back(B(i + side));
    }
    for (int side = 0; side < 2; ++side) {
        for (B b : {B::ThighLeft, B::ShinLeft, B::FootLeft, B::ToeLeft})
            order.push_back(B(toIndex(b) + side));
    }
    return order;
}

class ProfileBuilder {
public:
    explicit ProfileBuilder(const std::string& file) : m_file(file)
    {
        m_profile.version = 1;
        m_profile.rig.file = withoutFolders(file);
        m_profile.rig.jointNamesHash = jointNamesHash({});
    }

    Result<void> add(HumanBone bone, const std::string& name, int line)
    {
        if (name.empty())
            return {};
        for (const ProfileBone& entry : m_profile.bones) {
            if (entry.human() == bone)
                return Error{m_file, "line " + std::to_string(line),
                             "bone '" + std::string(toString(bone)) + "' given twice"};
            if (entry.name == name)
                return Error{m_file, "line " + std::to_string(line),
                             "joint '" + name + "' is both " + std::string(toString(*entry.human())) + " and " +
                                 std::string(toString(bone))};
        }
        ProfileBone entry;
        entry.name = name;
        entry.type = seedType(bone);
        if (!entry.type) {
            entry.secondTier = bone;
            m_profile.version = 2;
        }
        m_profile.bones.push_back(std::move(entry));
        return {};
    }

    MappingProfile take() { return std::move(m_profile); }

private:
    std::string m_file;
    MappingProfile m_profile;
};

QByteArray trimmed(const QByteArray& line)
{
    return line.trimmed();
}

// A YAML scalar as written by Unity or by us: plain, 'single' or "double" quoted.
std::optional<std::string> yamlValue(const QByteArray& raw)
{
    const QByteArray text = raw.trimmed();
    if (text.startsWith('\'')) {
        if (text.size() < 2 || !text.endsWith('\''))
            return std::nullopt;
        return text.mid(1, text.size() - 2).replace("''", "'").toStdString();
    }
    if (text.startsWith('"')) {
        if (text.size() < 2 || !text.endsWith('"'))
            return std::nullopt;
        return text.mid(1, text.size() - 2).replace("\\\"", "\"").replace("\\\\", "\\").toStdString();
    }
    return text.toStdString();
}

} // namespace

std::string godotBoneName(const std::string& name)
{
    std::string out = name;
    std::replace_if(
        out.begin(), out.end(), [](char c) { return std::string_view(".:@/\"%").find(c) != std::string_view::npos; },
        '_');
    return out;
}

QByteArray serializeUnityHumanTemplate(const Character& character, const BoneMapping& mapping, const std::string& name)
{
    QByteArray out = "%YAML 1.1\n%TAG !u! tag:unity3d.com,2011:\n--- !u!1105 &110500000\nHumanTemplate:\n";
    out += "  m_ObjectHideFlags: 0\n  m_CorrespondingSourceObject: {fileID: 0}\n";
    out += "  m_PrefabInstance: {fileID: 0}\n  m_PrefabAsset: {fileID: 0}\n";
    out += "  m_Name: " + yamlScalar(name.empty() ? std::string("RigScope") : name) + "\n";
    out += "  m_BoneTemplate:\n";
    for (const auto& [bone, joint] : mappedNames(character, mapping))
        out += "    " + QByteArray::fromStdString(std::string(nameIn(bone, HumanBoneNaming::UnityTrait))) + ": " +
               yamlScalar(joint) + "\n";
    return out;
}

QByteArray serializeGodotBoneMap(const Character& character, const BoneMapping& mapping)
{
    const std::vector<std::pair<HumanBone, std::string>> mapped = mappedNames(character, mapping);
    QByteArray out = "[gd_resource type=\"BoneMap\" load_steps=2 format=3]\n\n";
    out += "[sub_resource type=\"SkeletonProfileHumanoid\" id=\"SkeletonProfileHumanoid_rigscope\"]\n\n";
    out += "[resource]\nprofile = SubResource(\"SkeletonProfileHumanoid_rigscope\")\n";
    out += "bone_map/Root = &\"\"\n";
    for (HumanBone bone : godotOrder()) {
        std::string joint;
        for (const auto& [b, name] : mapped) {
            if (b == bone)
                joint = godotBoneName(name);
        }
        out += "bone_map/" + QByteArray::fromStdString(std::string(nameIn(bone, HumanBoneNaming::Godot))) + " = &" +
               godotString(joint) + "\n";
    }
    return out;
}

Result<MappingProfile> parseUnityHumanTemplate(const QByteArray& text, const std::string& file)
{
    const QList<QByteArray> lines = text.split('\n');
    int templateLine = -1, bonesLine = -1;
    for (qsizetype i = 0; i < lines.size(); ++i) {
        const QByteArray line = trimmed(lines[i]);
        if (line == "HumanTemplate:")
            templateLine = int(i);
        else if (line == "m_BoneTemplate:" && templateLine >= 0)
            bonesLine = int(i);
    }
    if (templateLine < 0)
        return Error{file, {}, "not a Unity HumanTemplate (no 'HumanTemplate:' object)"};
    if (bonesLine < 0)
        return Error{file, {}, "a HumanTemplate without 'm_BoneTemplate:'"};
    ProfileBuilder profile(file);
    const qsizetype indent = lines[bonesLine].indexOf('m');
    for (qsizetype i = bonesLine + 1; i < lines.size(); ++i) {
        const QByteArray& line = lines[i];
        if (trimmed(line).isEmpty())
            continue;
        qsizetype lead = 0;
        while (lead < line.size() && line[lead] == ' ')
            ++lead;
        if (lead <= indent)
            break; // the next field of HumanTemplate
        const int lineNumber = int(i) + 1;
        const qsizetype colon = line.indexOf(": ");
        const QByteArray key = trimmed(colon < 0 ? line.left(line.lastIndexOf(':')) : line.left(colon));
        if (colon < 0 && !trimmed(line).endsWith(':'))
            return Error{file, "line " + std::to_string(lineNumber), "expected 'Bone Name: joint name'"};
        const std::optional<HumanBone> bone = parseHumanBone(key.toStdString(), HumanBoneNaming::UnityTrait);
        if (!bone)
            return Error{file, "line " + std::to_string(lineNumber), "unknown Unity bone '" + key.toStdString() + "'"};
        const std::optional<std::string> value =
            colon < 0 ? std::optional<std::string>("") : yamlValue(line.mid(colon + 2));
        if (!value)
            return Error{file, "line " + std::to_string(lineNumber), "unterminated quoted name"};
        if (Result<void> added = profile.add(*bone, *value, lineNumber); !added)
            return added.error();
    }
    return profile.take();
}

Result<MappingProfile> parseGodotBoneMap(const QByteArray& text, const std::string& file)
{
    const QList<QByteArray> lines = text.split('\n');
    if (lines.isEmpty() || !trimmed(lines.front()).startsWith("[gd_resource") ||
        !lines.front().contains("type=\"BoneMap\""))
        return Error{file, "line 1", "not a Godot BoneMap resource (expected [gd_resource type=\"BoneMap\" ...])"};
    ProfileBuilder profile(file);
    bool inResource = false;
    for (qsizetype i = 1; i < lines.size(); ++i) {
        const QByteArray line = trimmed(lines[i]);
        const int lineNumber = int(i) + 1;
        if (line.startsWith('[')) {
            inResource = line == "[resource]";
            continue;
        }
        if (!inResource || !line.startsWith("bone_map/"))
            continue;
        const qsizetype equals = line.indexOf('=');
        if (equals < 0)
            return Error{file, "line " + std::to_string(lineNumber), "expected 'bone_map/Bone = &\"name\"'"};
        const std::string key = trimmed(line.mid(9, equals - 9)).toStdString();
        QByteArray value = trimmed(line.mid(equals + 1));
        if (value.startsWith('&'))
            value = value.mid(1);
        if (value.size() < 2 || !value.startsWith('"') || !value.endsWith('"'))
            return Error{file, "line " + std::to_string(lineNumber), "expected a quoted bone name after '='"};
        const std::string name =
            value.mid(1, value.size() - 2).replace("\\\"", "\"").replace("\\\\", "\\").toStdString();
        if (key == "Root")
            continue; // not a humanoid bone
        const std::optional<HumanBone> bone = parseHumanBone(key, HumanBoneNaming::Godot);
        if (!bone)
            return Error{file, "line " + std::to_string(lineNumber),
                         "unknown SkeletonProfileHumanoid bone '" + key + "'"};
        if (Result<void> added = profile.add(*bone, name, lineNumber); !added)
            return added.error();
    }
    return profile.take();
}

} // namespace rigscope
