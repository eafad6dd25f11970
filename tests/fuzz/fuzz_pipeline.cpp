// libFuzzer target (b): what `map`, `bounds` and `optimize` do to one file, in a row: import, both
// mappers, one bounds frame (the middle of the first clip, or the rest pose), lossy keyframe reduction,
// the optimized export serialised to memory, and that output read back. RigScope refusing its own output
// is a defect too (the "scenes":[null] class).

#include "core/evaluation/frame_evaluator.h"
#include "core/io/gltf_writer.h"
#include "core/io/character_import.h"
#include "core/mapping/bone_mapping.h"
#include "core/optimize/keyframe_optimizer.h"
#include "core/optimize/optimized_export.h"
#include "tests/fuzz/fuzz_support.h"

#include <cstddef>
#include <cstdint>
#include <vector>

using namespace rigscope;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::vector<unsigned char> bytes(data, data + size);
    const std::string path = fuzz::inputPath(size > 0 && data[0] == 'g' ? "glb" : "gltf");
    Result<GltfDocument> document = parseGltfDocument(path, bytes, fuzz::fuzzReadOptions());
    if (!document)
        return 0;
    Result<Character> character = importCharacter(*document);
    if (!character)
        return 0;

    if (!character->skins.empty()) {
        (void)mapBones(*character, MappingAlgorithm::Smart, 0);
        (void)mapBones(*character, MappingAlgorithm::Meep, 0);
    }
    {
        const CharacterEvaluation evaluation(*character);
        FrameEvaluator evaluator(evaluation);
        PosedFrame frame = evaluator.makeFrame();
        const Clip* clip = character->clips.empty() ? nullptr : &character->clips[0];
        (void)evaluator.evaluate(clip, clip ? 0.5f * clip->duration() : 0.0f, frame);
    }

    OptimizeOptions options;
    options.mode = OptimizeMode::Lossy;
    KeyframeOptimizer optimizer(options);
    const std::vector<std::vector<int>> componentBytes = outputComponentBytes(*document, *character);
    (void)optimizer.optimizeCharacter(*character, componentBytes);

    Result<GltfDocument> optimized = buildOptimizedDocument(*document, *character);
    if (!optimized)
        return 0; // an unsupported extension, refused by design
    Result<std::string> written = io::serializeGltfModel(*optimized->model, true, fuzz::inputPath("glb"));
    if (!written)
        fuzz::defect("cannot serialise the optimized document: " + written.error().toString());
    const std::vector<unsigned char> again(written->begin(), written->end());
    Result<GltfDocument> reread = parseGltfDocument(fuzz::inputPath("glb"), again, fuzz::fuzzReadOptions());
    if (!reread)
        fuzz::defect("RigScope refuses its own output: " + reread.error().toString());
    return 0;
}
