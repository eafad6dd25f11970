// libFuzzer target (c): mapping profile import, every version the parser accepts (PROFILE_FORMAT.md).
// A profile that parses must serialise and parse back to the same profile.

#include "core/profile/profile_json.h"
#include "tests/fuzz/fuzz_support.h"

#include <cstddef>
#include <cstdint>

using namespace rigscope;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const QByteArray json(reinterpret_cast<const char*>(data), qsizetype(size));
    Result<MappingProfile> profile = parseMappingProfile(json, "input.json");
    if (!profile) {
        if (profile.error().message.empty())
            fuzz::defect("refused without a message");
        return 0;
    }
    const QByteArray written = serializeMappingProfile(*profile);
    Result<MappingProfile> again = parseMappingProfile(written, "written.json");
    if (!again)
        fuzz::defect("a written profile does not parse: " + again.error().toString());
    if (serializeMappingProfile(*again) != written)
        fuzz::defect("a profile does not survive a round trip");
    return 0;
}
