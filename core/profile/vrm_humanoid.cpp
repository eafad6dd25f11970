#include "core/profile/vrm_humanoid.h"

#include "core/output/atomic_write.h"
#include "core/io/gltf_writer.h"
#include "core/profile/vrm_version_change.h"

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

// A new humanBones entry: 1.0 keys the entry by the bone's name, 0.x names the bone inside it.
Value freshEntry(VrmVersion version, HumanBone bone, int node)
{
    if (version == VrmVersion::V1)
        return object({{"node", integer(node)}});
    return object({{"bone", Value(std::string(nameIn(bone, HumanBoneNaming::Vrm0)))},
                   {"node", integer(node)},
                   {"useDefaultValues", Value(true)}});
}

// The file's own humanBones entry of `bone` in `humanoid` (the block's humanoid object), or nullptr.
const Value* fileEntry(const Value& humanoid, VrmVersion version, HumanBone bone)
{
    const Value& humanBones = humanoid.Get("humanBones");
    if (version == VrmVersion::V1) {
        const std::string key(nameIn(bone, HumanBoneNaming::Vrm1));
        return humanBones.IsObject() && humanBones.Has(key) ? &humanBones.Get(key) : nullptr;
    }
    const std::string_view name = nameIn(bone, HumanBoneNaming::Vrm0);
    for (std::size_t i = 0; humanBones.IsArray() && i < humanBones.ArrayLen(); ++i) {
        const Value& entry = humanBones.Get(int(i));
        if (entry.IsObject() && entry.Get("bone").IsString() && entry.Get("bone").Get<std::string>() == name)
            return &entry;
    }
    return nullptr;
}

struct WrittenBone {
    HumanBone bone;
    int node = -1;
    Value entry;
};

// The humanBones to write (see withVrmHumanoid): the file's entries as the mapping leaves them, then the
// mapping's other bones.
std::vector<WrittenBone> mergedHumanBones(const std::optional<VrmHumanoid>& file, const Value* fileHumanoid,
                                          const std::vector<int>& joints, const BoneMapping& mapping,
                                          VrmVersion version)
{
    std::vector<WrittenBone> bones;
    std::vector<bool> written(std::size_t(kHumanBoneCount), false);
    const auto mappedNode = [&](HumanBone bone) {
        const int j = mapping.jointOf(bone);
        return j < 0 ? -1 : joints[std::size_t(j)];
    };
    if (file) {
        // Entries are kept as written only within one version; converted, they are new entries.
        const bool sameVersion = file->version == version && fileHumanoid;
        for (const VrmHumanBoneEntry& entry : file->bones) {
            const int node = mappedNode(entry.bone);
            const bool isJoint = std::find(joints.begin(), joints.end(), entry.node) != joints.end();
            if (node < 0 && isJoint)
                continue; // the mapping took this bone off its joint
            const Value* kept = sameVersion ? fileEntry(*fileHumanoid, version, entry.bone) : nullptr;
            const bool same = node < 0 || node == entry.node;
            const int at = same ? entry.node : node;
            bones.push_back({entry.bone, at, same && kept ? *kept : freshEntry(version, entry.bone, at)});
            written[std::size_t(toIndex(entry.bone))] = true;
        }
    }
    for (const HumanBoneInfo& row : humanBoneTable()) {
        const int node = mappedNode(row.bone);
        if (node >= 0 && !written[std::size_t(toIndex(row.bone))])
            bones.push_back({row.bone, node, freshEntry(version, row.bone, node)});
    }
    return bones;
}

// The file's humanoid (or a new one) with its humanBones replaced; the humanoid's other members stay as the file had
// them.
Value humanoidWith(const Value* fileHumanoid, const std::vector<WrittenBone>& bones, VrmVersion version)
{
    Value::Object humanoid = fileHumanoid ? fileHumanoid->Get<Value::Object>() : Value::Object{};
    if (version == VrmVersion::V1) {
        Value::Object humanBones;
        for (const WrittenBone& bone : bones)
            humanBones[std::string(nameIn(bone.bone, HumanBoneNaming::Vrm1))] = bone.entry;
        humanoid["humanBones"] = object(std::move(humanBones));
    } else {
        Value::Array humanBones;
        for (const WrittenBone& bone : bones)
            humanBones.push_back(bone.entry);
        humanoid["humanBones"] = Value(std::move(humanBones));
    }
    return object(std::move(humanoid));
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
                                    const BoneMapping& mapping, VrmVersion version, const VrmMeta& meta,
                                    bool writeDespiteLicence)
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
    VrmDocument out;
    Result<std::optional<std::string>> licence = checkVrmModificationLicence(document, writeDespiteLicence);
    if (!licence)
        return licence.error();
    if (*licence)
        out.findings.push_back(**licence);
    Result<std::optional<VrmHumanoid>> file = readVrmHumanoid(document);
    if (!file)
        return file.error();

    const std::string extension = version == VrmVersion::V1 ? kVrm1Extension : kVrm0Extension;
    const auto own = model.extensions.find(extension);
    const Value* fileBlock = own != model.extensions.end() && own->second.IsObject() ? &own->second : nullptr;
    const Value* fileHumanoid =
        fileBlock && fileBlock->Get("humanoid").IsObject() ? &fileBlock->Get("humanoid") : nullptr;
    const std::vector<WrittenBone> bones = mergedHumanBones(*file, fileHumanoid, joints, mapping, version);

    std::vector<std::string> missing;
    for (const HumanBoneInfo& row : humanBoneTable()) {
        const bool required = version == VrmVersion::V1 ? row.vrmRequired : row.vrm0Required;
        if (required &&
            std::none_of(bones.begin(), bones.end(), [&](const WrittenBone& b) { return b.bone == row.bone; }))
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

    const std::string fileName = QFileInfo(QString::fromStdString(document.path)).completeBaseName().toStdString();
    Value metaValue = vrmMetaFor(document, version, meta, fileName.empty() ? "model" : fileName, out.findings);
    restPoseFindings(character, mapping, out.findings);

    out.document = document; // GltfDocument is a value: this is a deep copy, the input stays as it was
    tinygltf::Model& copy = *out.document.model;
    // Over the same version the file's block is the start: everything but the humanoid and the meta stays.
    Value::Object block = fileBlock ? fileBlock->Get<Value::Object>() : Value::Object{};
    if (!fileBlock) {
        if (version == VrmVersion::V1)
            block["specVersion"] = Value(std::string("1.0"));
        else {
            block["exporterVersion"] = Value(std::string("RigScope"));
            block["specVersion"] = Value(std::string("0.0"));
        }
    }
    block["meta"] = std::move(metaValue);
    block["humanoid"] = humanoidWith(fileHumanoid, bones, version);
    dropOtherVrmVersion(copy, version, out.findings);
    copy.extensions[extension] = object(std::move(block));
    if (std::find(copy.extensionsUsed.begin(), copy.extensionsUsed.end(), extension) == copy.extensionsUsed.end())
        copy.extensionsUsed.push_back(extension);
    return out;
}

Result<std::vector<std::string>> writeVrm(const GltfDocument& document, const Character& character,
                                          const BoneMapping& mapping, VrmVersion version, const VrmMeta& meta,
                                          const std::string& path, bool writeDespiteLicence)
{
    Result<VrmDocument> vrm = withVrmHumanoid(document, character, mapping, version, meta, writeDespiteLicence);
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
