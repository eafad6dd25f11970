// libFuzzer target (e): a glTF file's VRM humanoid (VRM 1.0 VRMC_vrm or VRM 0.x), as `map` reads it:
// every node index the reader accepts must be a node of the file (tinygltf wraps big integers; the JSON
// preflight refuses them, issue 18 item 10), and mapping it onto the first skin must hold.

#include "core/io/character_import.h"
#include "core/io/gltf_document.h"
#include "core/profile/vrm_humanoid.h"
#include "tests/fuzz/fuzz_support.h"

#include <tiny_gltf.h>

#include <cstddef>
#include <cstdint>
#include <vector>

using namespace rigscope;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::vector<unsigned char> bytes(data, data + size);
    Result<GltfDocument> document = parseGltfDocument(fuzz::inputPath("gltf"), bytes, fuzz::fuzzReadOptions());
    if (!document)
        return 0;
    Result<std::optional<VrmHumanoid>> humanoid = readVrmHumanoid(*document);
    if (!humanoid) {
        if (humanoid.error().message.empty() || humanoid.error().place.empty())
            fuzz::defect("refused without a place or a message");
        return 0;
    }
    if (!*humanoid)
        return 0;
    const int nodes = int(document->model->nodes.size());
    for (const VrmHumanBoneEntry& entry : (*humanoid)->bones)
        if (entry.node < 0 || entry.node >= nodes)
            fuzz::defect("a VRM bone on node " + std::to_string(entry.node) + " of " + std::to_string(nodes));
    Result<Character> character = importCharacter(*document);
    if (!character || character->skins.empty())
        return 0;
    std::vector<std::string> findings;
    const BoneMapping mapping = mappingFromVrm(**humanoid, *character, 0, findings);
    if (mapping.bones.size() != character->skins[0].joints.size())
        fuzz::defect("the VRM mapping is not parallel to the skin's joints");
    return 0;
}
