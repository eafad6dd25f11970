#include "core/session/opened_character.h"

#include "core/io/character_import.h"
#include "core/profile/vrm_humanoid.h"

namespace rigscope {

namespace {

// A VRM declares its humanoid: that is the mapping the artist edits and writes back (as rigscope-cli map uses
// it), not the mapper's reading of the names. A malformed humanoid leaves the mapper's mapping, with a finding.
void useDeclaredHumanoid(const GltfDocument& file, const Character& character, BoneMapping& mapping)
{
    if (character.skins.empty())
        return;
    Result<std::optional<VrmHumanoid>> humanoid = readVrmHumanoid(file);
    if (!humanoid) {
        mapping.findings.push_back("the file's VRM humanoid was not used: " + humanoid.error().toString());
        return;
    }
    if (!*humanoid)
        return;
    std::vector<std::string> notes;
    BoneMapping declared = mappingFromVrm(**humanoid, character, mapping.skin, notes);
    declared.algorithm = mapping.algorithm;
    declared.findings.push_back("the file's own VRM humanoid is the mapping");
    declared.findings.insert(declared.findings.end(), notes.begin(), notes.end());
    mapping = std::move(declared);
}

} // namespace

OpenedCharacter::OpenedCharacter(GltfDocument file_, Character character_)
    : file(std::move(file_)), character(std::move(character_)), evaluation(character)
{
    FrameEvaluator evaluator(evaluation);
    PosedFrame rest = evaluator.makeFrame();
    evaluator.evaluate(nullptr, 0.0f, rest);
    bindPoseCheck = checkBindPose(evaluation, rest);
}

Result<OpenedFile> openCharacterFile(const std::string& path, std::stop_token stop, const OpenProgress& progress,
                                     MappingAlgorithm algorithm)
{
    const auto report = [&](int stage, const char* what) {
        if (progress)
            progress(stage, what);
    };
    const auto cancelled = [&] { return Error{path, {}, "opening cancelled"}; };
    report(1, "reading");
    Result<GltfDocument> document = readGltfDocument(path);
    if (!document.ok())
        return document.error();
    if (stop.stop_requested())
        return cancelled();
    report(2, "importing");
    Result<Character> character = importCharacter(*document);
    if (!character.ok()) {
        Error error = character.error();
        if (error.file.empty())
            error.file = path;
        return error;
    }
    if (stop.stop_requested())
        return cancelled();
    report(3, "preparing the evaluation data");
    auto opened = std::make_shared<OpenedCharacter>(std::move(document).value(), std::move(character).value());
    if (stop.stop_requested())
        return cancelled();
    report(4, "mapping the bones");
    OpenedFile result;
    result.mapping = mapBones(opened->character, algorithm, 0);
    useDeclaredHumanoid(opened->file, opened->character, result.mapping);
    result.character = std::move(opened);
    if (stop.stop_requested())
        return cancelled();
    return result;
}

OpenedFile openCharacter(Character character, MappingAlgorithm algorithm)
{
    OpenedFile result;
    auto opened = std::make_shared<OpenedCharacter>(GltfDocument{}, std::move(character));
    result.mapping = mapBones(opened->character, algorithm, 0);
    result.character = std::move(opened);
    return result;
}

} // namespace rigscope
