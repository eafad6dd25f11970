#include "core/profile/engine_mappings.h"

#include "core/common/utf8.h"

#include <QList>

#include <algorithm>
#include <cstdint>
#include <map>

namespace rigscope {

namespace {

std::string withoutFolders(const std::string& file)
{
    const std::size_t slash = file.find_last_of("/\\");
    return slash == std::string::npos ? file : file.substr(slash + 1);
}

// What YAML's single-quoted and plain styles cannot hold (YAML 1.1, 5.1): controls, DEL, C1 controls
// other than NEL, the line breaks NEL, LS and PS (folded on reading), the byte order mark, and non-characters.
bool needsYamlEscape(std::uint32_t c)
{
    return c < 0x20 || (c >= 0x7f && c <= 0x9f) || c == 0x2028 || c == 0x2029 || c == 0xfeff || c == 0xfffe ||
           c == 0xffff;
}

QByteArray hexEscape(char prefix, std::uint32_t c, int digits)
{
    return QByteArray(1, '\\') + prefix + QByteArray::number(uint(c), 16).rightJustified(digits, '0');
}

// The backslash escapes YAML's and Godot's double-quoted strings share; empty for any other character.
QByteArray sharedEscape(std::uint32_t c)
{
    switch (c) {
    case '"': return "\\\"";
    case '\\': return "\\\\";
    case '\n': return "\\n";
    case '\t': return "\\t";
    case '\r': return "\\r";
    default: return {};
    }
}

// YAML (1.1, as Unity reads it; valid UTF-8 only): plain when the text reads back unchanged that way,
// single-quoted ('' for ') when it only needs quoting, double-quoted with escapes when it holds a character
// the other styles cannot carry (a newline, a control, a line separator).
QByteArray yamlScalar(const std::string& text)
{
    bool escape = false;
    for (std::size_t i = 0; i < text.size();) {
        std::uint32_t c = 0;
        i += decodeUtf8(text, i, c); // the caller checked isValidUtf8
        escape = escape || needsYamlEscape(c);
    }
    if (escape) {
        QByteArray out = "\"";
        for (std::size_t i = 0; i < text.size();) {
            std::uint32_t c = 0;
            const std::size_t length = decodeUtf8(text, i, c);
            if (const QByteArray escaped = sharedEscape(c); !escaped.isEmpty())
                out += escaped;
            else if (needsYamlEscape(c))
                out += c < 0x100 ? hexEscape('x', c, 2) : hexEscape('u', c, 4);
            else
                out += QByteArray(text.data() + i, qsizetype(length));
            i += length;
        }
        return out + "\"";
    }
    const bool plain = !text.empty() && text.find_first_of(":#'\"{}[],&*!|>%@`\t\n\r") == std::string::npos &&
                       text.front() != ' ' && text.back() != ' ' && text.front() != '-' && text.front() != '?';
    if (plain)
        return QByteArray::fromStdString(text);
    QByteArray out = "'";
    for (char c : text)
        out += c == '\'' ? QByteArray("''") : QByteArray(1, c);
    return out + "'";
}

// A Godot string (VariantParser's rules): '"' and '\' escaped, controls as \n, \t, \r or \uXXXX; everything
// else raw UTF-8, because Godot reads a \u escape in a UTF-8 file as one byte.
QByteArray godotString(const std::string& text)
{
    QByteArray out = "\"";
    for (char c : text) {
        const unsigned char u = static_cast<unsigned char>(c);
        if (const QByteArray escaped = sharedEscape(u); !escaped.isEmpty())
            out += escaped;
        else if (u < 0x20)
            out += hexEscape('u', u, 4);
        else
            out += c;
    }
    return out + "\"";
}

// The mapped (bone, name as the format spells it) pairs, leaving out, with a finding in `findings`, bones the
// format could not give back: a name-keyed format cannot tell apart joints of the same (spelled) name, and
// `writable` says which names it can hold at all.
std::vector<std::pair<HumanBone, std::string>> mappedNames(const Character& character, const BoneMapping& mapping,
                                                           const std::string& format,
                                                           std::string (*spell)(const std::string&),
                                                           const char* (*unwritable)(const std::string&),
                                                           std::vector<std::string>& findings)
{
    std::vector<std::pair<HumanBone, std::string>> out;
    if (mapping.skin < 0 || mapping.skin >= int(character.skins.size()))
        return out;
    const std::vector<int>& joints = character.skins[std::size_t(mapping.skin)].joints;
    std::map<std::string, int> spelledCount;
    for (int node : joints)
        if (node >= 0 && node < int(character.nodes.size()))
            ++spelledCount[spell(character.nodes[std::size_t(node)].name)];
    std::map<std::string, std::vector<HumanBone>> shared; // spelled name -> bones left out for it
    for (const HumanBoneInfo& row : humanBoneTable()) {
        const int j = mapping.jointOf(row.bone);
        if (j < 0 || joints[std::size_t(j)] < 0 || joints[std::size_t(j)] >= int(character.nodes.size()))
            continue;
        const std::string& name = character.nodes[std::size_t(joints[std::size_t(j)])].name;
        if (name.empty())
            continue;
        const std::string spelled = spell(name);
        if (const char* why = unwritable(spelled)) {
            findings.push_back(format + ": left out " + std::string(toString(row.bone)) + ": its joint name '" + name +
                               "' " + why);
        } else if (spelledCount[spelled] > 1) {
            shared[spelled].push_back(row.bone);
        } else {
            out.emplace_back(row.bone, spelled);
        }
    }
    for (const auto& [name, bones] : shared) {
        std::string list;
        for (HumanBone bone : bones)
            list += (list.empty() ? "" : ", ") + std::string(toString(bone));
        findings.push_back(format + ": left out " + list + ": " + std::to_string(spelledCount[name]) +
                           " joints are named '" + name + "' and the format keys bones by name");
    }
    return out;
}

std::string asWritten(const std::string& name)
{
    return name;
}

const char* unwritableInYaml(const std::string& name)
{
    return isValidUtf8(name) ? nullptr : "is not UTF-8, which YAML needs";
}

const char* unwritableInGodot(const std::string& name)
{
    if (name.find('\0') != std::string::npos)
        return "holds a NUL, which a Godot string cannot";
    return isValidUtf8(name) ? nullptr : "is not UTF-8, which a Godot resource needs";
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

// `digits` hex digits of `text` from `at`, or nullopt.
std::optional<std::uint32_t> hexAt(const QByteArray& text, qsizetype at, int digits)
{
    if (at + digits > text.size())
        return std::nullopt;
    bool ok = false;
    const std::uint32_t value = text.mid(at, digits).toUInt(&ok, 16);
    if (!ok || value > 0x10FFFF || (value >= 0xD800 && value <= 0xDFFF))
        return std::nullopt;
    return value;
}

// How a double-quoted string escapes characters: YAML 1.1's rules (5.7) or Godot's VariantParser's.
struct QuotedStyle {
    std::string_view simple; // pairs: escape letter, the character it stands for
    int xDigits;             // hex digits after \x (0: no \x escape)
    int bigUDigits;          // hex digits after \U (\u always takes 4)
    bool yaml;               // \N, \_, \L, \P, "\ " and "\/"; an unknown escape is an error (else: the character)
};

constexpr char kYamlEscapes[] = {'0', '\0', 'a', '\a', 'b', '\b', 't', '\t', '\t', '\t',
                                 'n', '\n', 'v', '\v', 'f', '\f', 'r', '\r', 'e',  '\x1b'};
constexpr QuotedStyle kYamlStyle{{kYamlEscapes, sizeof kYamlEscapes}, 2, 8, true};
constexpr char kGodotEscapes[] = {'b', '\b', 't', '\t', 'n', '\n', 'f', '\f', 'r', '\r'};
constexpr QuotedStyle kGodotStyle{{kGodotEscapes, sizeof kGodotEscapes}, 0, 6, false};

std::optional<char> simpleEscape(const QuotedStyle& style, char letter)
{
    for (std::size_t k = 0; k + 1 < style.simple.size(); k += 2)
        if (style.simple[k] == letter)
            return style.simple[k + 1];
    return std::nullopt;
}

// The text between a double quote at `text[0]` and the closing one, which must end `text`, with its
// escapes decoded; nullopt when it is not closed there or an escape is malformed.
std::optional<std::string> unquote(const QByteArray& text, const QuotedStyle& style)
{
    if (text.size() < 2 || !text.startsWith('"'))
        return std::nullopt;
    std::string out;
    for (qsizetype i = 1; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '"')
            return i == text.size() - 1 ? std::optional<std::string>(out) : std::nullopt;
        if (c != '\\') {
            out += c;
            continue;
        }
        if (++i >= text.size())
            return std::nullopt;
        const char e = text[i];
        const int digits = e == 'x' ? style.xDigits : e == 'u' ? 4 : e == 'U' ? style.bigUDigits : 0;
        if (digits > 0) {
            const std::optional<std::uint32_t> code = hexAt(text, i + 1, digits);
            if (!code)
                return std::nullopt;
            appendUtf8(out, *code);
            i += digits;
        } else if (const std::optional<char> simple = simpleEscape(style, e)) {
            out += *simple;
        } else if (!style.yaml || e == '"' || e == '\\' || e == '/' || e == ' ') {
            out += e;
        } else if (e == 'N' || e == '_' || e == 'L' || e == 'P') { // NEL, no-break space, LS, PS
            appendUtf8(out, e == 'N' ? 0x85 : e == '_' ? 0xA0 : e == 'L' ? 0x2028 : 0x2029);
        } else {
            return std::nullopt;
        }
    }
    return std::nullopt;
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
    if (text.startsWith('"'))
        return unquote(text, kYamlStyle);
    return text.toStdString();
}

// A Godot String or StringName value (`"..."` or `&"..."`).
std::optional<std::string> godotValue(QByteArray text)
{
    if (text.startsWith('&'))
        text = text.mid(1);
    return unquote(text, kGodotStyle);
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

EngineMappingText serializeUnityHumanTemplate(const Character& character, const BoneMapping& mapping,
                                              const std::string& name)
{
    EngineMappingText result;
    QByteArray& out = result.text;
    out = "%YAML 1.1\n%TAG !u! tag:unity3d.com,2011:\n--- !u!1105 &110500000\nHumanTemplate:\n";
    out += "  m_ObjectHideFlags: 0\n  m_CorrespondingSourceObject: {fileID: 0}\n";
    out += "  m_PrefabInstance: {fileID: 0}\n  m_PrefabAsset: {fileID: 0}\n";
    out += "  m_Name: " + yamlScalar(name.empty() || !isValidUtf8(name) ? std::string("RigScope") : name) + "\n";
    out += "  m_BoneTemplate:\n";
    for (const auto& [bone, joint] :
         mappedNames(character, mapping, "Unity HumanTemplate", &asWritten, &unwritableInYaml, result.findings))
        out += "    " + QByteArray::fromStdString(std::string(nameIn(bone, HumanBoneNaming::UnityTrait))) + ": " +
               yamlScalar(joint) + "\n";
    return result;
}

EngineMappingText serializeGodotBoneMap(const Character& character, const BoneMapping& mapping)
{
    EngineMappingText result;
    const std::vector<std::pair<HumanBone, std::string>> mapped =
        mappedNames(character, mapping, "Godot BoneMap", &godotBoneName, &unwritableInGodot, result.findings);
    QByteArray& out = result.text;
    out = "[gd_resource type=\"BoneMap\" load_steps=2 format=3]\n\n";
    out += "[sub_resource type=\"SkeletonProfileHumanoid\" id=\"SkeletonProfileHumanoid_rigscope\"]\n\n";
    out += "[resource]\nprofile = SubResource(\"SkeletonProfileHumanoid_rigscope\")\n";
    out += "bone_map/Root = &\"\"\n";
    for (HumanBone bone : godotOrder()) {
        std::string joint;
        for (const auto& [b, name] : mapped) {
            if (b == bone)
                joint = name;
        }
        out += "bone_map/" + QByteArray::fromStdString(std::string(nameIn(bone, HumanBoneNaming::Godot))) + " = &" +
               godotString(joint) + "\n";
    }
    return result;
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
            return Error{file, "line " + std::to_string(lineNumber), "unterminated quoted name, or a malformed escape"};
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
        const std::optional<std::string> value = godotValue(trimmed(line.mid(equals + 1)));
        if (!value)
            return Error{file, "line " + std::to_string(lineNumber), "expected a quoted bone name after '='"};
        const std::string& name = *value;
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
