#include "core/profile/profile_apply.h"

#include <QString>

#include <array>
#include <map>
#include <unordered_map>

namespace rigscope {

namespace {

bool isSeparator(char c)
{
    return c == '_' || c == '-' || c == '.' || c == ' ' || c == ':';
}

// The first segment of a name: text up to and including its first separator, or empty.
std::string leadingSegment(const std::string& name)
{
    for (std::size_t i = 0; i + 1 < name.size(); ++i) { // a separator at the very end leaves nothing after it
        if (isSeparator(name[i]))
            return name.substr(0, i + 1);
    }
    return {};
}

std::string caseFolded(const std::string& name)
{
    return QString::fromStdString(name).toCaseFolded().toStdString();
}

std::string quoted(const std::string& name)
{
    return "'" + name + "'";
}

std::string quotedList(const std::vector<std::string>& names)
{
    std::string out;
    for (const std::string& name : names)
        out += (out.empty() ? "" : ", ") + quoted(name);
    return out;
}

// The four keys of every name, one vector per stage.
std::array<std::vector<std::string>, 4> stageKeys(const std::vector<std::string>& names)
{
    std::array<std::vector<std::string>, 4> keys;
    keys[0] = names;
    keys[1] = stripNamespaces(names);
    keys[2] = stripCommonPrefixes(keys[1]);
    for (const std::string& key : keys[2])
        keys[3].push_back(caseFolded(key));
    return keys;
}

} // namespace

const char* toString(ProfileMatchKind kind)
{
    switch (kind) {
    case ProfileMatchKind::Exact: return "exact";
    case ProfileMatchKind::Namespace: return "namespace";
    case ProfileMatchKind::Prefix: return "prefix";
    case ProfileMatchKind::CaseInsensitive: return "case-insensitive";
    }
    return "?";
}

std::vector<std::string> stripNamespaces(const std::vector<std::string>& names)
{
    std::vector<std::string> out;
    out.reserve(names.size());
    for (const std::string& name : names) {
        const std::size_t at = name.find_last_of(":|");
        out.push_back(at == std::string::npos ? name : name.substr(at + 1));
    }
    return out;
}

std::vector<std::string> stripCommonPrefixes(const std::vector<std::string>& names)
{
    std::vector<std::string> out = names;
    if (out.size() < 2)
        return out;
    // Peel one shared segment at a time ("CC_" then "Base_"); a handful of rounds covers every convention
    // seen, and bounding it keeps a pathological name list cheap.
    for (int round = 0; round < 4; ++round) {
        std::map<std::string, std::size_t> counts; // ordered, so ties resolve the same way on every run
        for (const std::string& name : out) {
            const std::string segment = leadingSegment(name);
            if (!segment.empty())
                ++counts[segment];
        }
        const std::string* best = nullptr;
        std::size_t bestCount = 0;
        for (const auto& [segment, count] : counts) {
            if (count > bestCount) {
                best = &segment;
                bestCount = count;
            }
        }
        if (!best || bestCount * 2 <= out.size())
            break;
        const std::string segment = *best;
        for (std::string& name : out) {
            if (name.size() > segment.size() && name.compare(0, segment.size(), segment) == 0)
                name.erase(0, segment.size());
        }
    }
    return out;
}

std::vector<std::string> ProfileApplyReport::findings() const
{
    std::vector<std::string> lines;
    lines.push_back("profile: " + std::to_string(applied.size()) + " entries applied, " +
                    std::to_string(unmatched.size()) + " matched no bone, " + std::to_string(conflicts.size()) +
                    " conflicts" + (sameRig ? "" : " (profile made on a different rig)"));
    if (!unmatched.empty())
        lines.push_back("profile entries that matched no bone: " + quotedList(unmatched));
    for (const std::string& conflict : conflicts)
        lines.push_back("profile conflict: " + conflict);
    return lines;
}

ProfileApplyReport applyMappingProfile(const MappingProfile& profile, const Character& character, BoneMapping& mapping)
{
    ProfileApplyReport report;
    const std::vector<std::string> jointNameList =
        character.skins.empty() ? std::vector<std::string>{} : jointNames(character, mapping.skin);
    assert(mapping.bones.size() == jointNameList.size());
    report.sameRig = profile.rig.jointCount == static_cast<int>(jointNameList.size()) &&
                     profile.rig.jointNamesHash == jointNamesHash(jointNameList);

    std::vector<std::string> entryNames;
    for (const ProfileBone& bone : profile.bones)
        entryNames.push_back(bone.name);
    const auto entryKeys = stageKeys(entryNames);
    const auto jointKeys = stageKeys(jointNameList);

    std::vector<int> entryJoint(profile.bones.size(), -1);
    std::vector<char> entryDone(profile.bones.size(), 0); // matched or in a conflict
    std::vector<char> jointDone(jointNameList.size(), 0);
    std::vector<ProfileMatchKind> entryKind(profile.bones.size(), ProfileMatchKind::Exact);

    for (int stage = 0; stage < 4; ++stage) {
        std::unordered_map<std::string, std::vector<int>> jointsByKey;
        std::unordered_map<std::string, std::vector<int>> entriesByKey;
        for (std::size_t j = 0; j < jointNameList.size(); ++j) {
            if (!jointDone[j] && !jointKeys[std::size_t(stage)][j].empty())
                jointsByKey[jointKeys[std::size_t(stage)][j]].push_back(int(j));
        }
        for (std::size_t e = 0; e < profile.bones.size(); ++e) {
            if (!entryDone[e] && !entryKeys[std::size_t(stage)][e].empty())
                entriesByKey[entryKeys[std::size_t(stage)][e]].push_back(int(e));
        }
        for (std::size_t e = 0; e < profile.bones.size(); ++e) {
            if (entryDone[e])
                continue;
            const std::string& key = entryKeys[std::size_t(stage)][e];
            const auto joints = jointsByKey.find(key);
            if (key.empty() || joints == jointsByKey.end())
                continue;
            const std::vector<int>& claimants = entriesByKey[key];
            if (joints->second.size() > 1) {
                std::vector<std::string> names;
                for (int j : joints->second)
                    names.push_back(jointNameList[std::size_t(j)]);
                report.conflicts.push_back("profile entry " + quoted(entryNames[e]) + " matches several bones (" +
                                           toString(ProfileMatchKind(stage)) + "): " + quotedList(names));
                entryDone[e] = 1;
            } else if (claimants.size() > 1) {
                // Reported once, for the first claimant; marking them all done skips the others.
                const int j = joints->second.front();
                std::vector<std::string> names;
                for (int c : claimants) {
                    names.push_back(entryNames[std::size_t(c)]);
                    entryDone[std::size_t(c)] = 1;
                }
                report.conflicts.push_back("bone " + quoted(jointNameList[std::size_t(j)]) +
                                           " is claimed by several profile entries (" +
                                           toString(ProfileMatchKind(stage)) + "): " + quotedList(names));
                jointDone[std::size_t(j)] = 1;
            } else {
                const int j = joints->second.front();
                entryJoint[e] = j;
                entryKind[e] = ProfileMatchKind(stage);
                entryDone[e] = 1;
                jointDone[std::size_t(j)] = 1;
            }
        }
    }

    // Types the profile hands out, so that a mapper-given copy on an unmatched bone can be cleared.
    std::array<int, kHumanBoneCount> typeJoint;
    typeJoint.fill(-1);
    for (std::size_t e = 0; e < profile.bones.size(); ++e) {
        const int j = entryJoint[e];
        if (j < 0) {
            if (!entryDone[e])
                report.unmatched.push_back(entryNames[e]);
            continue;
        }
        const ProfileBone& entry = profile.bones[e];
        BoneAssignment& bone = mapping.bones[std::size_t(j)];
        const std::optional<HumanBone> human = entry.human();
        bone.setHuman(human);
        bone.confidence = human ? 1.0f : 0.0f;
        bone.setByHand = entry.setByHand;
        if (human)
            typeJoint[std::size_t(toIndex(*human))] = j;
        report.applied.push_back({int(e), j, entryKind[e]});
    }
    std::vector<char> appliedJoint(jointNameList.size(), 0);
    for (const ProfileMatch& match : report.applied)
        appliedJoint[std::size_t(match.joint)] = 1;
    for (std::size_t j = 0; j < mapping.bones.size(); ++j) {
        BoneAssignment& bone = mapping.bones[j];
        const std::optional<HumanBone> human = bone.human();
        if (appliedJoint[j] || !human)
            continue;
        const int owner = typeJoint[std::size_t(toIndex(*human))];
        if (owner < 0)
            continue;
        report.conflicts.push_back("type '" + std::string(toString(*human)) + "' is given by the profile to " +
                                   quoted(jointNameList[std::size_t(owner)]) + "; cleared it from " +
                                   quoted(jointNameList[j]));
        bone = BoneAssignment{};
        report.clearedJoints.push_back(int(j));
    }
    return report;
}

} // namespace rigscope
