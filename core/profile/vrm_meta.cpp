#include "core/profile/vrm_meta.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <string_view>
#include <utility>

namespace rigscope {

namespace {

using Value = tinygltf::Value;

const char* const kVrm1Extension = "VRMC_vrm";
const char* const kVrm0Extension = "VRM";

// The meta object of an extension block, or nullptr when the file has none.
const Value* metaOf(const tinygltf::Model& model, const char* extension)
{
    const auto it = model.extensions.find(extension);
    if (it == model.extensions.end() || !it->second.IsObject() || !it->second.Has("meta"))
        return nullptr;
    const Value& meta = it->second.Get("meta");
    return meta.IsObject() ? &meta : nullptr;
}

std::string stringOf(const Value& object, const char* key)
{
    if (!object.Has(key) || !object.Get(key).IsString())
        return {};
    return object.Get(key).Get<std::string>();
}

bool hasText(const Value::Object& meta, const char* key)
{
    const auto it = meta.find(key);
    return it != meta.end() && it->second.IsString() && !it->second.Get<std::string>().empty();
}

bool hasAuthor(const Value::Object& meta)
{
    const auto it = meta.find("authors");
    if (it == meta.end() || !it->second.IsArray())
        return false;
    for (std::size_t i = 0; i < it->second.ArrayLen(); ++i) {
        const Value& author = it->second.Get(int(i));
        if (author.IsString() && !author.Get<std::string>().empty())
            return true;
    }
    return false;
}

// The strings of a string or an array of strings, joined with ", " (0.x author and reference are one string).
std::string joined(const Value& value)
{
    if (value.IsString())
        return value.Get<std::string>();
    std::string out;
    for (std::size_t i = 0; value.IsArray() && i < value.ArrayLen(); ++i) {
        const Value& item = value.Get(int(i));
        if (item.IsString() && !item.Get<std::string>().empty())
            out += (out.empty() ? "" : ", ") + item.Get<std::string>();
    }
    return out;
}

// The value mapped from `from` through `table` ({from, to} pairs), or empty.
template <std::size_t N>
std::string lookUp(const std::string& from, const std::array<std::pair<std::string_view, std::string_view>, N>& table)
{
    for (const auto& [key, value] : table)
        if (from == key)
            return std::string(value);
    return {};
}

constexpr std::array<std::pair<std::string_view, std::string_view>, 3> kAvatarPermission = {{
    {"onlyAuthor", "OnlyAuthor"},
    {"onlySeparatelyLicensedPerson", "ExplicitlyLicensedPerson"},
    {"everyone", "Everyone"},
}};

std::string noteOfMissing(const std::vector<std::string>& fields, const char* from, const char* to)
{
    std::string list;
    for (const std::string& field : fields)
        list += (list.empty() ? "" : ", ") + field;
    return std::string("VRM meta: not carried over from ") + from + " (" + to + " has no such field): " + list;
}

// VRM 1.0 meta fields from a VRM 0.x meta, as far as they correspond. Permissions are carried in the stricter
// direction where the two versions' choices differ (0.x "Allow" commercial use is 1.0 "personalProfit").
Value::Object metaV1FromV0(const Value& v0, const tinygltf::Model& model, std::vector<std::string>& findings)
{
    Value::Object meta;
    std::vector<std::string> lost;
    for (const auto& [from, to] :
         {std::pair{"title", "name"}, std::pair{"version", "version"},
          std::pair{"contactInformation", "contactInformation"}, std::pair{"otherLicenseUrl", "otherLicenseUrl"}})
        if (const std::string text = stringOf(v0, from); !text.empty())
            meta[to] = Value(text);
    if (const std::string author = stringOf(v0, "author"); !author.empty())
        meta["authors"] = Value(Value::Array{Value(author)});
    if (const std::string reference = stringOf(v0, "reference"); !reference.empty())
        meta["references"] = Value(Value::Array{Value(reference)});
    if (v0.Has("texture") && v0.Get("texture").IsInt()) {
        // 0.x names a texture, 1.0 the image itself.
        const int texture = v0.Get("texture").GetNumberAsInt();
        if (texture >= 0 && std::size_t(texture) < model.textures.size() &&
            model.textures[std::size_t(texture)].source >= 0)
            meta["thumbnailImage"] = Value(model.textures[std::size_t(texture)].source);
        else
            lost.emplace_back("texture");
    }
    for (const auto& [key, value] : kAvatarPermission)
        if (stringOf(v0, "allowedUserName") == value)
            meta["avatarPermission"] = Value(std::string(key));
    for (const auto& [from, to] : {std::pair{"violentUssageName", "allowExcessivelyViolentUsage"},
                                   std::pair{"sexualUssageName", "allowExcessivelySexualUsage"}})
        if (v0.Has(from))
            meta[to] = Value(stringOf(v0, from) == "Allow");
    if (v0.Has("commercialUssageName"))
        meta["commercialUsage"] = Value(
            std::string(stringOf(v0, "commercialUssageName") == "Allow" ? "personalProfit" : "personalNonProfit"));
    const std::string licence = stringOf(v0, "licenseName");
    if (licence == "CC_BY_ND" || licence == "CC_BY_NC_ND") {
        meta["modification"] = Value(std::string("prohibited"));
        meta["allowRedistribution"] = Value(true);
    } else if (licence == "CC0" || licence == "CC_BY" || licence == "CC_BY_NC" || licence == "CC_BY_SA" ||
               licence == "CC_BY_NC_SA") {
        meta["modification"] = Value(std::string("allowModificationRedistribution"));
        meta["allowRedistribution"] = Value(true);
    } else if (licence == "Redistribution_Prohibited") {
        meta["allowRedistribution"] = Value(false);
    }
    if (!licence.empty())
        lost.push_back("licenseName '" + licence + "' (its permissions are carried; the licence URL is VRM 1.0's own)");
    if (!stringOf(v0, "otherPermissionUrl").empty())
        lost.emplace_back("otherPermissionUrl");
    if (!lost.empty())
        findings.push_back(noteOfMissing(lost, "VRM 0.x", "VRM 1.0"));
    return meta;
}

// VRM 0.x meta fields from a VRM 1.0 meta; the licence URL becomes licenseName "Other" with that URL.
Value::Object metaV0FromV1(const Value& v1, const tinygltf::Model& model, std::vector<std::string>& findings)
{
    Value::Object meta;
    for (const auto& [from, to] : {std::pair{"name", "title"}, std::pair{"version", "version"},
                                   std::pair{"contactInformation", "contactInformation"}})
        if (const std::string text = stringOf(v1, from); !text.empty())
            meta[to] = Value(text);
    if (v1.Has("authors"))
        if (const std::string authors = joined(v1.Get("authors")); !authors.empty())
            meta["author"] = Value(authors);
    if (v1.Has("references"))
        if (const std::string references = joined(v1.Get("references")); !references.empty())
            meta["reference"] = Value(references);
    std::vector<std::string> lost;
    if (v1.Has("thumbnailImage") && v1.Get("thumbnailImage").IsInt()) {
        const int image = v1.Get("thumbnailImage").GetNumberAsInt();
        const auto texture = std::find_if(model.textures.begin(), model.textures.end(),
                                          [&](const tinygltf::Texture& t) { return t.source == image; });
        if (texture != model.textures.end())
            meta["texture"] = Value(int(texture - model.textures.begin()));
        else
            lost.emplace_back("thumbnailImage (no texture shows that image)");
    }
    if (const std::string permission = lookUp(stringOf(v1, "avatarPermission"), kAvatarPermission); !permission.empty())
        meta["allowedUserName"] = Value(permission);
    for (const auto& [from, to] : {std::pair{"allowExcessivelyViolentUsage", "violentUssageName"},
                                   std::pair{"allowExcessivelySexualUsage", "sexualUssageName"}})
        if (v1.Has(from))
            meta[to] = Value(std::string(v1.Get(from).IsBool() && v1.Get(from).Get<bool>() ? "Allow" : "Disallow"));
    if (v1.Has("commercialUsage"))
        meta["commercialUssageName"] =
            Value(std::string(stringOf(v1, "commercialUsage") == "corporation" ? "Allow" : "Disallow"));
    if (const std::string url = stringOf(v1, "licenseUrl"); !url.empty()) {
        meta["licenseName"] = Value(std::string("Other"));
        meta["otherLicenseUrl"] = Value(url);
    }
    for (const char* field :
         {"copyrightInformation", "thirdPartyLicenses", "allowPoliticalOrReligiousUsage", "allowAntisocialOrHateUsage",
          "creditNotation", "allowRedistribution", "modification", "otherLicenseUrl"})
        if (v1.Has(field))
            lost.emplace_back(field);
    if (!lost.empty())
        findings.push_back(noteOfMissing(lost, "VRM 1.0", "VRM 0.x"));
    return meta;
}

} // namespace

Result<std::optional<std::string>> checkVrmModificationLicence(const GltfDocument& document, bool writeAnyway)
{
    assert(document.model);
    std::string place, licence;
    if (const Value* v1 = metaOf(*document.model, kVrm1Extension)) {
        const std::string modification = stringOf(*v1, "modification");
        if (modification.empty() || modification == "prohibited") {
            place = std::string("extensions.") + kVrm1Extension + ".meta.modification";
            licence = modification.empty() ? "absent, which VRM 1.0 reads as 'prohibited'" : "'prohibited'";
        }
    }
    if (const Value* v0 = metaOf(*document.model, kVrm0Extension); v0 && place.empty()) {
        const std::string name = stringOf(*v0, "licenseName");
        if (name == "CC_BY_ND" || name == "CC_BY_NC_ND") {
            place = std::string("extensions.") + kVrm0Extension + ".meta.licenseName";
            licence = "'" + name + "' (no derivatives)";
        }
    }
    if (place.empty())
        return std::optional<std::string>();
    const std::string what =
        "the model's VRM licence forbids modifying it (" + place.substr(place.rfind('.') + 1) + " " + licence + ")";
    if (!writeAnyway)
        return Error{document.path, place, what + "; refusing to write a modified copy"};
    return std::optional<std::string>(what + "; written anyway (--force)");
}

Value vrmMetaFor(const GltfDocument& document, VrmVersion version, const VrmMeta& given, const std::string& defaultName,
                 std::vector<std::string>& findings)
{
    assert(document.model);
    const tinygltf::Model& model = *document.model;
    const bool v1 = version == VrmVersion::V1;
    Value::Object meta;
    bool fromFile = false;
    if (const Value* own = metaOf(model, v1 ? kVrm1Extension : kVrm0Extension)) {
        meta = own->Get<Value::Object>(); // the same version: every field as the file has it
        fromFile = true;
    } else if (const Value* other = metaOf(model, v1 ? kVrm0Extension : kVrm1Extension)) {
        meta = v1 ? metaV1FromV0(*other, model, findings) : metaV0FromV1(*other, model, findings);
        fromFile = true;
    }

    const char* nameKey = v1 ? "name" : "title";
    if (!given.name.empty())
        meta[nameKey] = Value(given.name);
    if (!given.author.empty()) {
        if (v1)
            meta["authors"] = Value(Value::Array{Value(given.author)});
        else
            meta["author"] = Value(given.author);
    }
    if (!given.licenseUrl.empty()) {
        if (v1) {
            meta["licenseUrl"] = Value(given.licenseUrl);
        } else {
            const std::string previous = hasText(meta, "licenseName") ? meta["licenseName"].Get<std::string>() : "";
            if (!previous.empty() && previous != "Other")
                findings.push_back("VRM meta: licenseName '" + previous +
                                   "' replaced by 'Other' with the given licence URL");
            meta["licenseName"] = Value(std::string("Other"));
            meta["otherLicenseUrl"] = Value(given.licenseUrl);
        }
    }

    // Required fields the file and the caller left empty take the documented defaults.
    const auto none = [&](const char* field) {
        return std::string("VRM meta: no ") + field + (fromFile ? " in the file's meta and none given" : " given");
    };
    if (!hasText(meta, nameKey)) {
        meta[nameKey] = Value(defaultName);
        findings.push_back(none("name") + "; used '" + defaultName + "' (--vrm-name)");
    }
    if (v1 ? !hasAuthor(meta) : !hasText(meta, "author")) {
        if (v1)
            meta["authors"] = Value(Value::Array{Value(std::string("unknown"))});
        else
            meta["author"] = Value(std::string("unknown"));
        findings.push_back(none("author") + "; used 'unknown' (--vrm-author)");
    }
    const bool licensed = v1 ? hasText(meta, "licenseUrl") : hasText(meta, "licenseName");
    if (!licensed) {
        if (v1) {
            meta["licenseUrl"] = Value(std::string(kVrmDefaultLicenseUrl));
        } else {
            meta["licenseName"] = Value(std::string("Other"));
            meta["otherLicenseUrl"] = Value(std::string(kVrmDefaultLicenseUrl));
        }
        findings.push_back(none("licence URL") + "; used '" + kVrmDefaultLicenseUrl + "' (--vrm-license-url)");
    }
    return Value(std::move(meta));
}

} // namespace rigscope
