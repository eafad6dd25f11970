// libFuzzer target (d): the engine mapping formats, Unity HumanTemplate (.ht, YAML) and Godot BoneMap
// (.tres), told apart by content as importMappingFile does. A mapping that parses is written back by our
// own writer onto a rig whose joints carry the parsed names, and must parse again to the same bones and
// names (as the format spells them), unless the writer said what it left out (issue 18, item 11).

#include "core/profile/engine_mappings.h"
#include "tests/fuzz/fuzz_support.h"

#include <cstddef>
#include <cstdint>
#include <map>

using namespace rigscope;

namespace {

using Named = std::map<HumanBone, std::string>;

Named namesOf(const MappingProfile& profile)
{
    Named named;
    for (const ProfileBone& entry : profile.bones)
        if (entry.human())
            named[*entry.human()] = entry.name;
    return named;
}

// One joint per parsed entry, named as the entry, mapped to its bone.
void rigOf(const MappingProfile& profile, Character& character, BoneMapping& mapping)
{
    Skin skin;
    for (const ProfileBone& entry : profile.bones) {
        Node node;
        node.name = entry.name;
        skin.joints.push_back(int(character.nodes.size()));
        character.nodes.push_back(node);
        BoneAssignment bone;
        bone.setHuman(entry.human());
        mapping.bones.push_back(bone);
    }
    character.skins.push_back(skin);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const QByteArray text(reinterpret_cast<const char*>(data), qsizetype(size));
    const bool godot = text.trimmed().startsWith("[gd_resource");
    Result<MappingProfile> profile =
        godot ? parseGodotBoneMap(text, "input.tres") : parseUnityHumanTemplate(text, "input.ht");
    if (!profile) {
        if (profile.error().message.empty())
            fuzz::defect("refused without a message");
        return 0;
    }
    Character character;
    BoneMapping mapping;
    rigOf(*profile, character, mapping);
    const EngineMappingText written =
        godot ? serializeGodotBoneMap(character, mapping) : serializeUnityHumanTemplate(character, mapping, "fuzz");
    Result<MappingProfile> again =
        godot ? parseGodotBoneMap(written.text, "written.tres") : parseUnityHumanTemplate(written.text, "written.ht");
    if (!again)
        fuzz::defect("a written mapping does not parse: " + again.error().toString());
    Named expected = namesOf(*profile);
    if (godot)
        for (auto& [bone, name] : expected)
            name = godotBoneName(name);
    const Named got = namesOf(*again);
    for (const auto& [bone, name] : got)
        if (expected.count(bone) == 0 || expected.at(bone) != name)
            fuzz::defect("a written name reads back differently");
    if (got.size() != expected.size() && written.findings.empty())
        fuzz::defect("bones were left out without a finding");
    return 0;
}
