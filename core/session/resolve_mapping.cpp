#include "core/session/resolve_mapping.h"

#include "core/mapping/mapping_checks.h"
#include "core/profile/mapping_extras.h"
#include "core/profile/vrm_humanoid.h"

#include <algorithm>
#include <array>

namespace rigscope {

const char* toString(MappingDeclaration declaration)
{
    switch (declaration) {
    case MappingDeclaration::None: return "none";
    case MappingDeclaration::VrmHumanoid: return "VRM humanoid";
    case MappingDeclaration::BoneTypeExtras: return "boneType extras";
    }
    return "none";
}

int DeclaredMapping::declaredCount() const
{
    return int(std::count_if(bones.begin(), bones.end(), [](const auto& bone) { return bone.has_value(); }));
}

Result<DeclaredMapping> readDeclaredMapping(const GltfDocument& document, const Character& character, int skin)
{
    const auto naming = [&](Error error) {
        if (error.file.empty())
            error.file = document.path;
        return error;
    };
    DeclaredMapping declared;
    declared.skin = skin;
    if (!document.model || skin < 0 || skin >= int(character.skins.size()))
        return declared;
    const std::size_t jointCount = character.skins[std::size_t(skin)].joints.size();

    Result<std::optional<VrmHumanoid>> humanoid = readVrmHumanoid(document);
    if (!humanoid)
        return naming(humanoid.error());
    if (*humanoid) {
        const BoneMapping fromVrm = mappingFromVrm(**humanoid, character, skin, declared.notes);
        declared.by = MappingDeclaration::VrmHumanoid;
        declared.bones.resize(jointCount);
        for (std::size_t j = 0; j < jointCount && j < fromVrm.bones.size(); ++j)
            declared.bones[j] = fromVrm.bones[j].human();
        return declared;
    }

    Result<std::vector<std::optional<HumanBone>>> extras = readHumanBoneExtras(document, skin);
    if (!extras)
        return naming(extras.error());
    if (std::any_of(extras->begin(), extras->end(), [](const auto& bone) { return bone.has_value(); })) {
        declared.by = MappingDeclaration::BoneTypeExtras;
        declared.bones = std::move(*extras);
        declared.bones.resize(jointCount);
    }
    return declared;
}

BoneMapping withDeclaredBones(const Character& character, const DeclaredMapping& declared, BoneMapping mapped)
{
    if (declared.empty() || declared.skin != mapped.skin || declared.bones.size() != mapped.bones.size())
        return mapped;
    const std::vector<int>& joints = character.skins[std::size_t(mapped.skin)].joints;

    std::array<bool, kHumanBoneCount> claimed{};
    for (const std::optional<HumanBone>& bone : declared.bones)
        if (bone)
            claimed[std::size_t(toIndex(*bone))] = true;

    std::vector<std::string> disagreements;
    for (std::size_t j = 0; j < declared.bones.size(); ++j) {
        BoneAssignment& bone = mapped.bones[j];
        const std::optional<HumanBone> file = declared.bones[j], mapper = bone.human();
        if (file) {
            if (mapper != file)
                disagreements.push_back(std::string(toString(declared.by)) + ": '" +
                                        character.nodes[std::size_t(joints[j])].name + "' is " +
                                        std::string(toString(*file)) + ", the " + toString(mapped.algorithm) +
                                        " mapper says " + (mapper ? std::string(toString(*mapper)) : "none"));
            bone = BoneAssignment{};
            bone.setHuman(file);
            bone.confidence = 1.0f;
            bone.declaredByFile = true;
        } else if (mapper && claimed[std::size_t(toIndex(*mapper))]) {
            // Reported by the declared joint's own line; the type has one bone, the file's.
            bone = BoneAssignment{};
        }
    }

    // The mapper listed the types it found no bone for; the declaration may have supplied them.
    const std::string missingPrefix = "missing types:";
    std::erase_if(mapped.findings, [&](const std::string& line) { return line.starts_with(missingPrefix); });
    if (std::string missing = missingTypesFinding(mapped); !missing.empty())
        mapped.findings.push_back(std::move(missing));

    int filled = 0;
    for (const BoneAssignment& bone : mapped.bones)
        if (bone.human() && !bone.declaredByFile)
            ++filled;
    mapped.findings.push_back("the file's own " + std::string(toString(declared.by)) + " declares " +
                              std::to_string(declared.declaredCount()) + " bones, used as they are; the " +
                              toString(mapped.algorithm) + " mapper filled " + std::to_string(filled) +
                              " more and disagrees on " + std::to_string(disagreements.size()));
    mapped.findings.insert(mapped.findings.end(), disagreements.begin(), disagreements.end());
    mapped.findings.insert(mapped.findings.end(), declared.notes.begin(), declared.notes.end());
    return mapped;
}

BoneMapping resolveMapping(const Character& character, const DeclaredMapping& declared, const MappingRequest& request)
{
    BoneMapping mapped = mapBones(character, request.algorithm, request.skin);
    if (request.ignoreDeclaration) {
        mapped.declarationIgnored = !declared.empty();
        return mapped;
    }
    return withDeclaredBones(character, declared, std::move(mapped));
}

} // namespace rigscope
