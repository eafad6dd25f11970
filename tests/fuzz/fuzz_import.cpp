// libFuzzer target (a): import + validation. Any bytes, as a .glb or as a .gltf (the first byte picks),
// through readGltfDocument's checks, tinygltf and importCharacter's semantic validation. Success or an
// Error with a message are both fine; a crash, a sanitizer report, a hang or an empty message is a defect.

#include "core/io/character_import.h"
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
    if (!document) {
        if (document.error().message.empty())
            fuzz::defect("refused without a message");
        return 0;
    }
    Result<Character> character = importCharacter(*document);
    if (!character && character.error().message.empty())
        fuzz::defect("import refused without a message");
    return 0;
}
