#include "core/session/opened_character.h"

#include "core/io/character_import.h"
#include "core/profile/vrm_humanoid.h"

namespace rigscope {

OpenedCharacter::OpenedCharacter(GltfDocument file_, Character character_)
    : file(std::move(file_)), character(std::move(character_)), evaluation(character)
{
    FrameEvaluator evaluator(evaluation);
    PosedFrame rest = evaluator.makeFrame();
    evaluator.evaluate(nullptr, 0.0f, rest);
    bindPoseCheck = checkBindPose(evaluation, rest);
}

BoneMapping openingMapping(const OpenedCharacter& opened, MappingAlgorithm algorithm, int skin)
{
    BoneMapping mapping = mapBones(opened.character, algorithm, skin);
    if (!opened.hasFile() || skin < 0 || skin >= int(opened.character.skins.size()))
        return mapping;
    // A VRM declares its humanoid: that is the mapping the artist edits and writes back (as rigscope-cli map
    // uses it), not the mapper's reading of the names.
    Result<std::optional<VrmHumanoid>> humanoid = readVrmHumanoid(opened.file);
    if (!humanoid) {
        mapping.findings.push_back("the file's VRM humanoid was not used: " + humanoid.error().toString());
        return mapping;
    }
    if (!*humanoid)
        return mapping;
    std::vector<std::string> notes;
    BoneMapping declared = mappingFromVrm(**humanoid, opened.character, skin, notes);
    declared.algorithm = algorithm;
    declared.findings.push_back("the file's own VRM humanoid is the mapping");
    declared.findings.insert(declared.findings.end(), notes.begin(), notes.end());
    return declared;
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
    result.mapping = openingMapping(*opened, algorithm);
    result.character = std::move(opened);
    if (stop.stop_requested())
        return cancelled();
    return result;
}

OpenedFile openCharacter(Character character, MappingAlgorithm algorithm)
{
    OpenedFile result;
    auto opened = std::make_shared<OpenedCharacter>(GltfDocument{}, std::move(character));
    result.mapping = openingMapping(*opened, algorithm);
    result.character = std::move(opened);
    return result;
}

} // namespace rigscope
