#include "tests/fuzz/fuzz_support.h"

#include <unistd.h>

namespace rigscope::fuzz {

std::string inputPath(const char* extension)
{
    static const std::string folder = [] {
        const char* tmp = std::getenv("TMPDIR");
        std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/rigscope-fuzz-XXXXXX";
        if (::mkdtemp(pattern.data()) == nullptr)
            defect("cannot create a temporary folder");
        return pattern;
    }();
    return folder + "/input." + extension;
}

ReadOptions fuzzReadOptions()
{
    ReadOptions options;
    options.maxFileBytes = 1u << 20;
    options.maxJsonDepth = 64;
    return options;
}

} // namespace rigscope::fuzz
