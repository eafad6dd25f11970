#include "core/profile/mapping_profile.h"

#include <array>
#include <cstdio>
#include <unordered_map>

namespace rigscope {

std::string jointNamesHash(const std::vector<std::string>& names)
{
    // FNV-1a: simple enough to re-implement in any tool that wants to check a profile against a rig.
    std::uint64_t hash = 0xcbf29ce484222325ull;
    const auto mix = [&hash](unsigned char byte) {
        hash ^= byte;
        hash *= 0x100000001b3ull;
    };
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (i > 0)
            mix('\n');
        for (char c : names[i])
            mix(static_cast<unsigned char>(c));
    }
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
    return hex;
}

std::vector<std::string> jointNames(const Character& character, int skin)
{
    assert(skin >= 0 && skin < static_cast<int>(character.skins.size()));
    std::vector<std::string> names;
    for (int joint : character.skins[std::size_t(skin)].joints) {
        const bool valid = joint >= 0 && joint < static_cast<int>(character.nodes.size());
        names.push_back(valid ? character.nodes[std::size_t(joint)].name : std::string());
    }
    return names;
}

MappingProfile makeMappingProfile(const Character& character, const BoneMapping& mapping, const std::string& rigFile,
                                  std::vector<int>* skipped)
{
    MappingProfile profile;
    profile.version = 1;
    const std::size_t slash = rigFile.find_last_of("/\\");
    profile.rig.file = slash == std::string::npos ? rigFile : rigFile.substr(slash + 1);
    profile.algorithm = mapping.algorithm;
    if (character.skins.empty()) {
        profile.rig.jointNamesHash = jointNamesHash({});
        return profile;
    }

    const std::vector<std::string> names = jointNames(character, mapping.skin);
    assert(mapping.bones.size() == names.size());
    profile.rig.jointCount = static_cast<int>(names.size());
    profile.rig.jointNamesHash = jointNamesHash(names);
    // A name two joints share addresses neither: an entry for the first would match both on import.
    std::unordered_map<std::string, int> uses;
    for (const std::string& name : names)
        ++uses[name];
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (names[i].empty() || uses[names[i]] > 1) {
            if (skipped)
                skipped->push_back(int(i));
            continue;
        }
        const BoneAssignment& bone = mapping.bones[i];
        profile.bones.push_back({names[i], bone.type, bone.setByHand, bone.secondTier});
        if (bone.secondTier)
            profile.version = 2;
    }
    return profile;
}

std::string skippedJointsFinding(const Character& character, int skin, const std::vector<int>& skipped)
{
    if (skipped.empty())
        return {};
    const std::vector<std::string> names = jointNames(character, skin);
    std::string shared;
    int unnamed = 0;
    for (int joint : skipped) {
        const std::string& name = names[std::size_t(joint)];
        if (name.empty())
            ++unnamed;
        else if (shared.find("'" + name + "'") == std::string::npos)
            shared += (shared.empty() ? "'" : ", '") + name + "'";
    }
    std::string text =
        "exported profile: " + std::to_string(skipped.size()) + " joints without a unique name were left out";
    if (!shared.empty())
        text += " (names shared by several joints: " + shared + ")";
    if (unnamed > 0)
        text += " (" + std::to_string(unnamed) + " unnamed)";
    return text;
}

Result<void> validateMappingProfile(const MappingProfile& profile)
{
    if (profile.version < 1 || profile.version > kMappingProfileVersion)
        return makeError("version", "unsupported version " + std::to_string(profile.version));
    if (profile.rig.jointCount < 0)
        return makeError("rig.jointCount", "must not be negative");
    const std::string& hash = profile.rig.jointNamesHash;
    const bool hexDigits = hash.size() == 16 && hash.find_first_not_of("0123456789abcdef") == std::string::npos;
    if (!hexDigits)
        return makeError("rig.jointNamesHash", "expected 16 lower-case hex digits, found '" + hash + "'");

    std::unordered_map<std::string, std::size_t> names;
    std::array<int, kHumanBoneCount> typeOwner;
    typeOwner.fill(-1);
    for (std::size_t i = 0; i < profile.bones.size(); ++i) {
        const ProfileBone& bone = profile.bones[i];
        const std::string place = "bones[" + std::to_string(i) + "]";
        if (bone.name.empty())
            return makeError(place + ".name", "must not be empty");
        const auto [it, inserted] = names.emplace(bone.name, i);
        if (!inserted)
            return makeError(place + ".name", "duplicate bone name '" + bone.name + "' (also bones[" +
                                                  std::to_string(it->second) + "])");
        if (bone.type && bone.secondTier)
            return makeError(place + ".type", "has both a seed and a second-tier type");
        const std::optional<HumanBone> human = bone.human();
        if (!human)
            continue;
        if (tierOf(*human) == 2 && profile.version < 2)
            return makeError(place + ".type", "second-tier type '" + std::string(toString(*human)) +
                                                  "' needs version 2 (the profile says " +
                                                  std::to_string(profile.version) + ")");
        int& owner = typeOwner[std::size_t(toIndex(*human))];
        if (owner >= 0)
            return makeError(place + ".type", "duplicate type '" + std::string(toString(*human)) +
                                                  "' (already given to bones[" + std::to_string(owner) + "] '" +
                                                  profile.bones[std::size_t(owner)].name + "')");
        owner = int(i);
    }
    return {};
}

} // namespace rigscope
