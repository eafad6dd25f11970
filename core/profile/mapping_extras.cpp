#include "core/profile/mapping_extras.h"

#include "core/profile/vrm_meta.h"

#include <tiny_gltf.h>

namespace rigscope {

namespace {

const char* const kBoneTypeKey = "boneType";

std::string nodePlace(int node)
{
    return "nodes[" + std::to_string(node) + "].extras";
}

const char* describe(const tinygltf::Value& value)
{
    if (value.IsBool())
        return "a boolean";
    if (value.IsNumber())
        return "a number";
    if (value.IsString())
        return "a string";
    if (value.IsArray())
        return "an array";
    if (value.IsObject())
        return "an object";
    if (value.IsBinary())
        return "binary data";
    if (value.Type() == tinygltf::NULL_TYPE)
        return "null";
    return "an unknown value";
}

// The joints of the skin, checked against the document (and the mapping size when given), or an Error.
Result<std::vector<int>> jointsOf(const GltfDocument& document, int skin, std::optional<std::size_t> expectedCount)
{
    const tinygltf::Model& model = *document.model;
    if (skin < 0 || skin >= static_cast<int>(model.skins.size()))
        return Error{document.path, "skins", "no skin " + std::to_string(skin) + " to write the mapping onto"};
    const std::vector<int>& joints = model.skins[std::size_t(skin)].joints;
    if (expectedCount && joints.size() != *expectedCount)
        return Error{document.path, "skins[" + std::to_string(skin) + "].joints",
                     std::to_string(joints.size()) + " joints, but the mapping has " + std::to_string(*expectedCount) +
                         " bones"};
    for (std::size_t i = 0; i < joints.size(); ++i) {
        if (joints[i] < 0 || joints[i] >= static_cast<int>(model.nodes.size()))
            return Error{document.path, "skins[" + std::to_string(skin) + "].joints[" + std::to_string(i) + "]",
                         "not a node index"};
    }
    return joints;
}

} // namespace

Result<void> addMappingExtras(GltfDocument& document, const BoneMapping& mapping)
{
    assert(document.model);
    Result<std::vector<int>> joints = jointsOf(document, mapping.skin, mapping.bones.size());
    if (!joints)
        return joints.error();
    std::vector<tinygltf::Node>& nodes = document.model->nodes;
    // Check every joint before changing any, so that a failure leaves the model as it was.
    for (std::size_t i = 0; i < joints->size(); ++i) {
        const tinygltf::Value& extras = nodes[std::size_t((*joints)[i])].extras;
        if (mapping.bones[i].human() && !extras.IsObject() && extras.Type() != tinygltf::NULL_TYPE)
            return Error{document.path, nodePlace((*joints)[i]),
                         std::string("is ") + describe(extras) + ", not an object; cannot add \"boneType\" to it"};
    }
    for (std::size_t i = 0; i < joints->size(); ++i) {
        tinygltf::Value& extras = nodes[std::size_t((*joints)[i])].extras;
        const std::optional<HumanBone> type = mapping.bones[i].human();
        if (type) {
            if (!extras.IsObject())
                extras = tinygltf::Value(tinygltf::Value::Object{});
            extras.Get<tinygltf::Value::Object>()[kBoneTypeKey] = tinygltf::Value(std::string(toString(*type)));
        } else if (extras.IsObject()) {
            tinygltf::Value::Object& object = extras.Get<tinygltf::Value::Object>();
            if (object.erase(kBoneTypeKey) > 0 && object.empty())
                extras = tinygltf::Value();
        }
    }
    return {};
}

Result<GltfDocument> withMappingExtras(const GltfDocument& document, const BoneMapping& mapping,
                                       bool writeDespiteLicence)
{
    assert(document.model);
    if (Result<std::optional<std::string>> licence = checkVrmModificationLicence(document, writeDespiteLicence);
        !licence)
        return licence.error();
    GltfDocument copy = document; // a deep copy: GltfDocument is a value type
    if (Result<void> added = addMappingExtras(copy, mapping); !added)
        return added.error();
    return copy;
}

Result<void> writeMappingExtras(const GltfDocument& document, const BoneMapping& mapping, const std::string& path,
                                bool writeDespiteLicence, std::vector<std::string>* findings)
{
    Result<GltfDocument> copy = withMappingExtras(document, mapping, writeDespiteLicence);
    if (!copy)
        return copy.error();
    return writeGltfDocument(*copy, path, {}, findings);
}

Result<std::vector<std::optional<HumanoidBoneType>>> readMappingExtras(const GltfDocument& document, int skin)
{
    Result<std::vector<std::optional<HumanBone>>> bones = readHumanBoneExtras(document, skin);
    if (!bones)
        return bones.error();
    std::vector<std::optional<HumanoidBoneType>> types;
    for (const std::optional<HumanBone>& bone : *bones)
        types.push_back(bone ? seedType(*bone) : std::nullopt);
    return types;
}

Result<std::vector<std::optional<HumanBone>>> readHumanBoneExtras(const GltfDocument& document, int skin)
{
    assert(document.model);
    Result<std::vector<int>> joints = jointsOf(document, skin, std::nullopt);
    if (!joints)
        return joints.error();
    std::vector<std::optional<HumanBone>> types;
    for (int joint : *joints) {
        const tinygltf::Value& extras = document.model->nodes[std::size_t(joint)].extras;
        if (!extras.Has(kBoneTypeKey)) {
            types.emplace_back();
            continue;
        }
        const tinygltf::Value& value = extras.Get(kBoneTypeKey);
        const std::string place = nodePlace(joint) + "." + kBoneTypeKey;
        if (!value.IsString())
            return Error{document.path, place, std::string("expected a string, found ") + describe(value)};
        const std::optional<HumanBone> type = parseHumanBone(value.Get<std::string>());
        if (!type)
            return Error{document.path, place, "unknown bone type '" + value.Get<std::string>() + "'"};
        for (std::size_t k = 0; k < types.size(); ++k) {
            if (types[k] == type && (*joints)[k] != joint)
                return Error{document.path, place,
                             "bone type '" + value.Get<std::string>() + "' also on node " +
                                 std::to_string((*joints)[k])};
        }
        types.push_back(type);
    }
    return types;
}

ExtrasApplyReport applyBoneTypeExtras(const std::vector<std::optional<HumanBone>>& extras, BoneMapping& mapping)
{
    assert(extras.size() == mapping.bones.size());
    ExtrasApplyReport report;
    std::vector<bool> claimed(kHumanBoneCount, false);
    for (const std::optional<HumanBone>& bone : extras) {
        if (bone)
            claimed[std::size_t(toIndex(*bone))] = true;
    }
    for (std::size_t j = 0; j < extras.size(); ++j) {
        BoneAssignment& bone = mapping.bones[j];
        if (extras[j]) {
            bone.setHuman(extras[j]);
            bone.confidence = 1.0f;
            bone.setByHand = false;
            ++report.applied;
        } else if (const std::optional<HumanBone> had = bone.human(); had && claimed[std::size_t(toIndex(*had))]) {
            bone = BoneAssignment{};
            report.clearedJoints.push_back(int(j));
        }
    }
    return report;
}

} // namespace rigscope
