#include "core/profile/vrm_humanoid.h"

#include "core/output/atomic_write.h"
#include "core/io/gltf_writer.h"

#include "core/mapping/skeleton_analysis.h"

#include <tiny_gltf.h>

#include <QDir>
#include <QFileInfo>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rigscope {

namespace {

using Value = tinygltf::Value;

const char* const kVrm1Extension = "VRMC_vrm";
const char* const kVrm0Extension = "VRM";

Value object(Value::Object members = {})
{
    return Value(std::move(members));
}

Value integer(int value)
{
    return Value(value);
}

// Where the rest pose differs from what VRM expects: facing +Z, arms straight out along X (a T-pose), no
// negative or zero scales.
void restPoseFindings(const Character& character, const BoneMapping& mapping, std::vector<std::string>& findings)
{
    for (std::size_t i = 0; i < character.nodes.size(); ++i) {
        const glm::vec3 scale = character.nodes[i].rest.scale;
        if (scale.x <= 0.0f || scale.y <= 0.0f || scale.z <= 0.0f) {
            findings.push_back("VRM expects positive scales; node '" + character.nodes[i].name + "' has a scale of " +
                               std::to_string(scale.x) + " " + std::to_string(scale.y) + " " + std::to_string(scale.z));
            break;
        }
    }
    const SkeletonView view = buildSkeletonView(character, mapping.skin);
    auto at = [&](HumanBone bone) -> std::optional<glm::vec3> {
        const int j = mapping.jointOf(bone);
        return j < 0 ? std::nullopt : std::optional<glm::vec3>(view.restWorld[std::size_t(j)]);
    };
    const auto hips = at(HumanBone::Hips), head = at(HumanBone::Head);
    const auto armLeft = at(HumanBone::UpperArmLeft), armRight = at(HumanBone::UpperArmRight);
    if (!hips || !head || !armLeft || !armRight)
        return;
    const glm::vec3 up = glm::normalize(*head - *hips);
    const glm::vec3 left = glm::normalize(*armLeft - *armRight);
    const glm::vec3 forward = glm::normalize(glm::cross(left, up));
    if (glm::dot(forward, glm::vec3(0, 0, 1)) < 0.95f)
        findings.push_back("VRM expects the model to face +Z; it faces (" + std::to_string(forward.x) + ", " +
                           std::to_string(forward.y) + ", " + std::to_string(forward.z) + ")");
    for (const auto& [arm, hand, side] : {std::tuple{armLeft, at(HumanBone::HandLeft), "left"},
                                          std::tuple{armRight, at(HumanBone::HandRight), "right"}}) {
        if (!hand)
            continue;
        const glm::vec3 along = glm::normalize(*hand - *arm);
        const float degrees = float(std::acos(std::clamp(std::abs(along.x), 0.0f, 1.0f)) * 180.0 / std::numbers::pi);
        if (degrees > 15.0f)
            findings.push_back(std::string("VRM expects a T-pose; the ") + side + " arm is " +
                               std::to_string(int(std::lround(degrees))) + " degrees off the X axis");
    }
}

Value humanoidV1(const std::vector<VrmHumanBoneEntry>& bones)
{
    Value::Object humanBones;
    for (const VrmHumanBoneEntry& entry : bones)
        humanBones[std::string(nameIn(entry.bone, HumanBoneNaming::Vrm1))] = object({{"node", integer(entry.node)}});
    return object({{"humanBones", object(std::move(humanBones))}});
}

Value humanoidV0(const std::vector<VrmHumanBoneEntry>& bones)
{
    Value::Array humanBones;
    for (const VrmHumanBoneEntry& entry : bones)
        humanBones.push_back(object({{"bone", Value(std::string(nameIn(entry.bone, HumanBoneNaming::Vrm0)))},
                                     {"node", integer(entry.node)},
                                     {"useDefaultValues", Value(true)}}));
    return object({{"humanBones", Value(std::move(humanBones))}});
}

std::string placeOf(const std::string& base, const std::string& key)
{
    return base + "." + key;
}

Result<int> nodeIndex(const GltfDocument& document, const Value& holder, const std::string& place)
{
    if (!holder.IsObject())
        return Error{document.path, place, "expected an object"};
    if (!holder.Has("node") || !holder.Get("node").IsInt())
        return Error{document.path, place + ".node", "expected a node index"};
    const int node = holder.Get("node").GetNumberAsInt();
    if (node < 0 || node >= int(document.model->nodes.size()))
        return Error{document.path, place + ".node",
                     "node " + std::to_string(node) + " is not in the file (" +
                         std::to_string(document.model->nodes.size()) + " nodes)"};
    return node;
}

Result<void> addEntry(const GltfDocument& document, VrmHumanoid& humanoid, HumanBone bone, int node,
                      const std::string& place)
{
    for (const VrmHumanBoneEntry& entry : humanoid.bones) {
        if (entry.bone == bone)
            return Error{document.path, place, "bone given twice"};
        if (entry.node == node)
            return Error{
                document.path, place + ".node",
                "node " + std::to_string(node) + " is also " +
                    std::string(nameIn(entry.bone, humanoid.version == VrmVersion::V1 ? HumanBoneNaming::Vrm1
                                                                                      : HumanBoneNaming::Vrm0))};
    }
    humanoid.bones.push_back({bone, node});
    return {};
}

} // namespace

Result<VrmDocument> withVrmHumanoid(const GltfDocument& document, const Character& character,
                                    const BoneMapping& mapping, VrmVersion version, const VrmMeta& meta)
{
    assert(document.model);
    const tinygltf::Model& model = *document.model;
    if (mapping.skin < 0 || mapping.skin >= int(model.skins.size()))
        return Error{document.path, "skins", "no skin " + std::to_string(mapping.skin) + " to take the humanoid from"};
    const std::vector<int>& joints = model.skins[std::size_t(mapping.skin)].joints;
    if (joints.size() != mapping.bones.size())
        return Error{document.path, "skins[" + std::to_string(mapping.skin) + "].joints",
                     std::to_string(joints.size()) + " joints, but the mapping has " +
                         std::to_string(mapping.bones.size()) + " bones"};
    const char* other = version == VrmVersion::V1 ? kVrm0Extension : kVrm1Extension;
    if (model.extensions.count(other))
        return Error{document.path, std::string("extensions.") + other,
                     "the file already has the other VRM version's extension; refusing to write both"};

    std::vector<std::string> missing;
    for (const HumanBoneInfo& row : humanBoneTable()) {
        const bool required = version == VrmVersion::V1 ? row.vrmRequired : row.vrm0Required;
        if (required && mapping.jointOf(row.bone) < 0)
            missing.emplace_back(toString(row.bone));
    }
    if (!missing.empty()) {
        std::string list;
        for (const std::string& m : missing)
            list += (list.empty() ? "" : ", ") + m;
        return Error{document.path,
                     {},
                     std::string("VRM ") + (version == VrmVersion::V1 ? "1.0" : "0.x") +
                         " requires bones that are not mapped: " + list};
    }

    VrmDocument out;
    std::vector<VrmHumanBoneEntry> bones;
    for (const HumanBoneInfo& row : humanBoneTable()) {
        const int j = mapping.jointOf(row.bone);
        if (j >= 0)
            bones.push_back({row.bone, joints[std::size_t(j)]});
    }
    const std::string fileName = QFileInfo(QString::fromStdString(document.path)).completeBaseName().toStdString();
    VrmMeta filled = meta;
    if (filled.name.empty()) {
        filled.name = fileName.empty() ? "model" : fileName;
        out.findings.push_back("VRM meta: no name given; used '" + filled.name + "' (--vrm-name)");
    }
    if (filled.author.empty()) {
        filled.author = "unknown";
        out.findings.push_back("VRM meta: no author given; used 'unknown' (--vrm-author)");
    }
    if (filled.licenseUrl.empty()) {
        filled.licenseUrl = kVrmDefaultLicenseUrl;
        out.findings.push_back(std::string("VRM meta: no licence URL given; used '") + kVrmDefaultLicenseUrl +
                               "' (--vrm-license-url)");
    }
    restPoseFindings(character, mapping, out.findings);

    out.document = document; // GltfDocument is a value: this is a deep copy, the input stays as it was
    tinygltf::Model& copy = *out.document.model;
    const std::string extension = version == VrmVersion::V1 ? kVrm1Extension : kVrm0Extension;
    if (version == VrmVersion::V1) {
        copy.extensions[extension] = object({{"specVersion", Value(std::string("1.0"))},
                                             {"meta", object({{"name", Value(filled.name)},
                                                              {"authors", Value(Value::Array{Value(filled.author)})},
                                                              {"licenseUrl", Value(filled.licenseUrl)}})},
                                             {"humanoid", humanoidV1(bones)}});
    } else {
        copy.extensions[extension] = object({{"exporterVersion", Value(std::string("RigScope"))},
                                             {"specVersion", Value(std::string("0.0"))},
                                             {"meta", object({{"title", Value(filled.name)},
                                                              {"author", Value(filled.author)},
                                                              {"licenseName", Value(std::string("Other"))},
                                                              {"otherLicenseUrl", Value(filled.licenseUrl)}})},
                                             {"humanoid", humanoidV0(bones)}});
    }
    if (std::find(copy.extensionsUsed.begin(), copy.extensionsUsed.end(), extension) == copy.extensionsUsed.end())
        copy.extensionsUsed.push_back(extension);
    return out;
}

Result<std::vector<std::string>> writeVrm(const GltfDocument& document, const Character& character,
                                          const BoneMapping& mapping, VrmVersion version, const VrmMeta& meta,
                                          const std::string& path)
{
    Result<VrmDocument> vrm = withVrmHumanoid(document, character, mapping, version, meta);
    if (!vrm)
        return vrm.error();
    // Through the one glTF writer: a .vrm is a binary glTF whatever its suffix, written atomically.
    if (Result<void> written = writeGltfDocument(vrm->document, path, {true, {}}, &vrm->findings); !written)
        return written.error();
    return vrm->findings;
}

Result<std::optional<VrmHumanoid>> readVrmHumanoid(const GltfDocument& document)
{
    assert(document.model);
    const tinygltf::ExtensionMap& extensions = document.model->extensions;
    const bool v1 = extensions.count(kVrm1Extension) > 0;
    if (!v1 && !extensions.count(kVrm0Extension))
        return std::optional<VrmHumanoid>();
    VrmHumanoid humanoid;
    humanoid.version = v1 ? VrmVersion::V1 : VrmVersion::V0;
    const std::string root = std::string("extensions.") + (v1 ? kVrm1Extension : kVrm0Extension);
    const Value& block = extensions.at(v1 ? kVrm1Extension : kVrm0Extension);
    if (!block.IsObject())
        return Error{document.path, root, "expected an object"};
    if (!block.Has("humanoid") || !block.Get("humanoid").IsObject())
        return Error{document.path, root + ".humanoid", "missing, or not an object"};
    const Value& humanBones = block.Get("humanoid").Get("humanBones");
    const std::string place = root + ".humanoid.humanBones";
    if (v1) {
        if (!humanBones.IsObject())
            return Error{document.path, place, "expected an object of bones"};
        for (const std::string& key : humanBones.Keys()) {
            const std::optional<HumanBone> bone = parseHumanBone(key, HumanBoneNaming::Vrm1);
            if (!bone)
                return Error{document.path, placeOf(place, key), "unknown VRM 1.0 bone '" + key + "'"};
            Result<int> node = nodeIndex(document, humanBones.Get(key), placeOf(place, key));
            if (!node)
                return node.error();
            if (Result<void> added = addEntry(document, humanoid, *bone, *node, placeOf(place, key)); !added)
                return added.error();
        }
    } else {
        if (!humanBones.IsArray())
            return Error{document.path, place, "expected an array of bones"};
        for (std::size_t i = 0; i < humanBones.ArrayLen(); ++i) {
            const Value& entry = humanBones.Get(int(i));
            const std::string at = place + "[" + std::to_string(i) + "]";
            if (!entry.IsObject() || !entry.Has("bone") || !entry.Get("bone").IsString())
                return Error{document.path, at + ".bone", "expected a bone name"};
            const std::string name = entry.Get("bone").Get<std::string>();
            const std::optional<HumanBone> bone = parseHumanBone(name, HumanBoneNaming::Vrm0);
            if (!bone)
                return Error{document.path, at + ".bone", "unknown VRM 0.x bone '" + name + "'"};
            Result<int> node = nodeIndex(document, entry, at);
            if (!node)
                return node.error();
            if (Result<void> added = addEntry(document, humanoid, *bone, *node, at); !added)
                return added.error();
        }
    }
    return std::optional<VrmHumanoid>(std::move(humanoid));
}

BoneMapping mappingFromVrm(const VrmHumanoid& humanoid, const Character& character, int skin,
                           std::vector<std::string>& findings)
{
    BoneMapping mapping;
    mapping.skin = skin;
    if (skin < 0 || skin >= int(character.skins.size()))
        return mapping;
    const std::vector<int>& joints = character.skins[std::size_t(skin)].joints;
    mapping.bones.resize(joints.size());
    for (const VrmHumanBoneEntry& entry : humanoid.bones) {
        const auto it = std::find(joints.begin(), joints.end(), entry.node);
        if (it == joints.end()) {
            findings.push_back("VRM humanoid: " + std::string(toString(entry.bone)) + " is node " +
                               std::to_string(entry.node) + ", not a joint of skin " + std::to_string(skin) +
                               "; left out");
            continue;
        }
        BoneAssignment& bone = mapping.bones[std::size_t(it - joints.begin())];
        bone.setHuman(entry.bone);
        bone.confidence = 1.0f;
    }
    return mapping;
}

MappingProfile profileFromVrm(const VrmHumanoid& humanoid, const Character& character, const std::string& file)
{
    MappingProfile profile;
    profile.version = 1;
    const std::size_t slash = file.find_last_of("/\\");
    profile.rig.file = slash == std::string::npos ? file : file.substr(slash + 1);
    profile.rig.jointNamesHash = jointNamesHash({});
    for (const VrmHumanBoneEntry& entry : humanoid.bones) {
        if (entry.node < 0 || entry.node >= int(character.nodes.size()))
            continue;
        const std::string& name = character.nodes[std::size_t(entry.node)].name;
        const bool taken = std::any_of(profile.bones.begin(), profile.bones.end(),
                                       [&](const ProfileBone& b) { return b.name == name; });
        if (name.empty() || taken)
            continue;
        ProfileBone bone;
        bone.name = name;
        bone.type = seedType(entry.bone);
        if (!bone.type) {
            bone.secondTier = entry.bone;
            profile.version = 2;
        }
        profile.bones.push_back(std::move(bone));
    }
    return profile;
}

} // namespace rigscope
