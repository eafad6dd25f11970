#include "core/profile/profile_json.h"

#include "core/output/atomic_write.h"
#include "core/io/special_file.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonValue>

#include <cmath>
#include <limits>

namespace rigscope {

namespace {

const char* describe(const QJsonValue& value)
{
    switch (value.type()) {
    case QJsonValue::Null: return "null";
    case QJsonValue::Bool: return "a boolean";
    case QJsonValue::Double: return "a number";
    case QJsonValue::String: return "a string";
    case QJsonValue::Array: return "an array";
    case QJsonValue::Object: return "an object";
    case QJsonValue::Undefined: return "nothing";
    }
    return "an unknown value";
}

// Reads the fields of one JSON object, remembering the first problem; every reader names the full path.
class FieldReader {
public:
    FieldReader(const QJsonObject& object, std::string path, std::optional<Error>& error)
        : m_object(object), m_path(std::move(path)), m_error(error)
    {
    }

    std::string pathOf(const char* key) const { return m_path.empty() ? key : m_path + "." + key; }

    // The value, or nullopt (with the error set) when it is missing.
    std::optional<QJsonValue> required(const char* key)
    {
        if (m_error)
            return std::nullopt;
        const auto it = m_object.constFind(QLatin1String(key));
        if (it == m_object.constEnd()) {
            fail(key, "missing");
            return std::nullopt;
        }
        return it.value();
    }

    std::optional<std::string> string(const char* key)
    {
        const std::optional<QJsonValue> value = required(key);
        if (!value)
            return std::nullopt;
        if (!value->isString()) {
            mistyped(key, "a string", *value);
            return std::nullopt;
        }
        return value->toString().toStdString();
    }

    std::optional<bool> boolean(const char* key)
    {
        const std::optional<QJsonValue> value = required(key);
        if (!value)
            return std::nullopt;
        if (!value->isBool()) {
            mistyped(key, "a boolean", *value);
            return std::nullopt;
        }
        return value->toBool();
    }

    std::optional<int> integer(const char* key)
    {
        const std::optional<QJsonValue> value = required(key);
        if (!value)
            return std::nullopt;
        const double d = value->toDouble();
        const bool isInteger = value->isDouble() && std::floor(d) == d && d >= std::numeric_limits<int>::min() &&
                               d <= std::numeric_limits<int>::max();
        if (!isInteger) {
            mistyped(key, "an integer", *value);
            return std::nullopt;
        }
        return static_cast<int>(d);
    }

    std::optional<QJsonObject> object(const char* key)
    {
        const std::optional<QJsonValue> value = required(key);
        if (!value)
            return std::nullopt;
        if (!value->isObject()) {
            mistyped(key, "an object", *value);
            return std::nullopt;
        }
        return value->toObject();
    }

    std::optional<QJsonArray> array(const char* key)
    {
        const std::optional<QJsonValue> value = required(key);
        if (!value)
            return std::nullopt;
        if (!value->isArray()) {
            mistyped(key, "an array", *value);
            return std::nullopt;
        }
        return value->toArray();
    }

    void fail(const char* key, std::string message)
    {
        if (!m_error)
            m_error = makeError(pathOf(key), std::move(message));
    }

    void mistyped(const char* key, const char* expected, const QJsonValue& found)
    {
        fail(key, std::string("expected ") + expected + ", found " + describe(found));
    }

private:
    const QJsonObject& m_object;
    std::string m_path;
    std::optional<Error>& m_error;
};

std::optional<ProfileBone> readBone(const QJsonValue& value, std::size_t index, int version,
                                    std::optional<Error>& error)
{
    const std::string path = "bones[" + std::to_string(index) + "]";
    if (!value.isObject()) {
        error = makeError(path, std::string("expected an object, found ") + describe(value));
        return std::nullopt;
    }
    const QJsonObject object = value.toObject();
    FieldReader fields(object, path, error);
    ProfileBone bone;
    if (const std::optional<std::string> name = fields.string("name"))
        bone.name = *name;
    if (const std::optional<QJsonValue> type = fields.required("type")) {
        if (type->isString()) {
            const std::string text = type->toString().toStdString();
            // Version 1 knows the 21 seed strings only: a second-tier string there is as unknown as a typo.
            const std::optional<HumanBone> human = parseHumanBone(text);
            if (!human || (version < 2 && tierOf(*human) == 2))
                fields.fail("type", "unknown bone type '" + text + "'" +
                                        (human ? " in version " + std::to_string(version) : std::string()));
            else if (tierOf(*human) == 1)
                bone.type = seedType(*human);
            else
                bone.secondTier = human;
        } else if (!type->isNull()) {
            fields.mistyped("type", "a string or null", *type);
        }
    }
    if (const std::optional<bool> setByHand = fields.boolean("setByHand"))
        bone.setByHand = *setByHand;
    if (error)
        return std::nullopt;
    return bone;
}

// A JSON string literal with Qt's escaping (quotes, backslashes, control characters).
QByteArray jsonString(std::string_view text)
{
    const QJsonArray wrapper{QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size()))};
    const QByteArray compact = QJsonDocument(wrapper).toJson(QJsonDocument::Compact);
    return compact.mid(1, compact.size() - 2); // drop the array's brackets
}

Error inFile(Error error, const std::string& file)
{
    error.file = file;
    return error;
}

} // namespace

QByteArray serializeMappingProfile(const MappingProfile& profile)
{
    assert(validateMappingProfile(profile).ok());
    // Written by hand rather than through QJsonObject, which sorts keys: the documented order (format and
    // version first) and one line per bone keep profiles readable and their diffs small.
    QByteArray out;
    out += "{\n";
    out += "    \"format\": " + jsonString(kMappingProfileFormat) + ",\n";
    out += "    \"version\": " + QByteArray::number(profile.version) + ",\n";
    out += "    \"rig\": {\n";
    out += "        \"file\": " + jsonString(profile.rig.file) + ",\n";
    out += "        \"jointCount\": " + QByteArray::number(profile.rig.jointCount) + ",\n";
    out += "        \"jointNamesHash\": " + jsonString(profile.rig.jointNamesHash) + "\n";
    out += "    },\n";
    out += "    \"algorithm\": " + jsonString(toString(profile.algorithm)) + ",\n";
    out += "    \"bones\": [";
    for (std::size_t i = 0; i < profile.bones.size(); ++i) {
        const ProfileBone& bone = profile.bones[i];
        out += i == 0 ? "\n" : ",\n";
        out += "        { \"name\": " + jsonString(bone.name) +
               ", \"type\": " + (bone.human() ? jsonString(toString(*bone.human())) : QByteArray("null")) +
               ", \"setByHand\": " + (bone.setByHand ? "true" : "false") + " }";
    }
    out += profile.bones.empty() ? "]\n" : "\n    ]\n";
    out += "}\n";
    return out;
}

Result<MappingProfile> parseMappingProfile(const QByteArray& json, const std::string& file)
{
    QJsonParseError parseError;
    const QJsonDocument document = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError)
        return Error{file, "offset " + std::to_string(parseError.offset),
                     "not JSON: " + parseError.errorString().toLower().toStdString()};
    if (!document.isObject())
        return Error{file, {}, "expected a JSON object at the top level"};
    const QJsonObject root = document.object();

    std::optional<Error> error;
    FieldReader fields(root, {}, error);
    MappingProfile profile;
    // Format and version first: a file of another kind, or of a newer version, must be reported as such
    // rather than as whichever of its fields happens to differ.
    if (const std::optional<std::string> format = fields.string("format"); format && *format != kMappingProfileFormat)
        fields.fail("format", "not a mapping profile: expected '" + std::string(kMappingProfileFormat) + "', found '" +
                                  *format + "'");
    if (const std::optional<int> version = fields.integer("version")) {
        profile.version = *version;
        if (*version > kMappingProfileVersion)
            fields.fail("version", "version " + std::to_string(*version) + " is newer than this build reads (up to " +
                                       std::to_string(kMappingProfileVersion) + "); update RigScope");
        else if (*version < 1)
            fields.fail("version", "unknown version " + std::to_string(*version));
    }
    if (const std::optional<QJsonObject> rig = fields.object("rig")) {
        FieldReader rigFields(*rig, "rig", error);
        if (const std::optional<std::string> rigFile = rigFields.string("file"))
            profile.rig.file = *rigFile;
        if (const std::optional<int> count = rigFields.integer("jointCount"))
            profile.rig.jointCount = *count;
        if (const std::optional<std::string> hash = rigFields.string("jointNamesHash"))
            profile.rig.jointNamesHash = *hash;
    }
    if (const std::optional<std::string> algorithm = fields.string("algorithm")) {
        if (const std::optional<MappingAlgorithm> parsed = parseMappingAlgorithm(*algorithm))
            profile.algorithm = *parsed;
        else
            fields.fail("algorithm", "unknown algorithm '" + *algorithm + "' (expected 'smart' or 'meep')");
    }
    if (const std::optional<QJsonArray> bones = fields.array("bones")) {
        for (qsizetype i = 0; i < bones->size() && !error; ++i) {
            if (std::optional<ProfileBone> bone = readBone(bones->at(i), std::size_t(i), profile.version, error))
                profile.bones.push_back(std::move(*bone));
        }
    }
    if (error)
        return inFile(std::move(*error), file);
    if (Result<void> valid = validateMappingProfile(profile); !valid)
        return inFile(std::move(valid.error()), file);
    return profile;
}

Result<MappingProfile> importMappingProfile(const std::string& path)
{
    // Checked before opening: opening a FIFO would wait for a writer.
    if (std::string special = io::specialFileReason(path); !special.empty())
        return Error{path, {}, std::move(special)};
    QFile input(QString::fromStdString(path));
    if (!input.open(QIODevice::ReadOnly))
        return Error{path, {}, "cannot read: " + input.errorString().toLower().toStdString()};
    if (input.size() > kMaxMappingProfileBytes)
        return Error{path, {}, "too large for a mapping profile (" + std::to_string(input.size()) + " bytes)"};
    const QByteArray bytes = input.readAll();
    if (input.error() != QFileDevice::NoError)
        return Error{path, {}, "cannot read: " + input.errorString().toLower().toStdString()};
    return parseMappingProfile(bytes, path);
}

Result<void> exportMappingProfile(const MappingProfile& profile, const std::string& path)
{
    if (Result<void> valid = validateMappingProfile(profile); !valid)
        return inFile(std::move(valid.error()), path);
    const QByteArray bytes = serializeMappingProfile(profile);
    return writeFileAtomically(path, std::string_view(bytes.constData(), std::size_t(bytes.size())));
}

} // namespace rigscope
