#include "core/session/opened_character.h"

#include "core/io/character_import.h"

namespace rigscope {

OpenedCharacter::OpenedCharacter(GltfDocument file_, Character character_)
    : file(std::move(file_)), character(std::move(character_)), evaluation(character),
      bindPoseCheck(checkRestBindPose(evaluation))
{
}

BoneMapping OpenedCharacter::resolveMapping(const MappingRequest& request) const
{
    return rigscope::resolveMapping(character, declaredMapping, request);
}

Result<OpenedFile> openCharacterFile(const std::string& path, std::stop_token stop, const OpenProgress& progress,
                                     const MappingRequest& request)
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
    Result<DeclaredMapping> declared = readDeclaredMapping(opened->file, opened->character, 0);
    if (!declared)
        return declared.error();
    opened->declaredMapping = std::move(*declared);
    if (stop.stop_requested())
        return cancelled();
    report(4, "mapping the bones");
    OpenedFile result;
    result.mapping = opened->resolveMapping(request);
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
