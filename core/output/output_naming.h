#pragma once
// Where a batch's --output-dir DIR puts each output: a pure function of path strings, so that the rule can be
// tested and fuzzed without a file system (tests/fuzz/fuzz_output_names.cpp).
//
// The rule (README, "Many files at once"): a file given directly goes to DIR/NAME; a file found under a folder
// argument goes to DIR/<its path below that folder>; the extension is replaced by the output's. Nothing else:
// the result always lies inside DIR (no "..", no absolute part), whatever the input's spelling.

#include "core/common/result.h"

#include <string>
#include <string_view>
#include <vector>

namespace rigscope {

// DIR/<below with its extension replaced by `extension`>. `below`: the input's path below its folder argument,
// or its file name; "." components and repeated slashes are dropped. `extension` has no dot. An Error (file
// `below`) when `below` does not name a file inside DIR (empty, absolute, a ".." component) or `extension` is
// empty or holds a '/'. DIR keeps its spelling, without trailing slashes ("/" stays "/").
Result<std::string> outputPathInFolder(std::string_view dir, std::string_view below, std::string_view extension);

struct PlannedOutput {
    std::string input; // as given, for messages
    std::string below; // see outputPathInFolder
    std::string extension;
};

// The output path of every planned output, in order; an Error at the first output that cannot be named, or
// "A and B would both write OUT" (no file) for the first two that land on the same path.
Result<std::vector<std::string>> planOutputPaths(std::string_view dir, const std::vector<PlannedOutput>& outputs);

} // namespace rigscope
