#pragma once
// Where nlohmann's parser gave up on a JSON text, as a place in the document ("nodes[0].translation[1]")
// and a byte offset. Its DOM parser reports a number too large for a double (1e400) as an out_of_range
// exception that carries neither, so after such a failure the text is parsed once more, by events that
// track the place; valid files never pay for this.

#include <cstddef>
#include <string>
#include <string_view>

namespace rigscope::io {

struct JsonFailurePlace {
    std::string place;    // "" when the failure is at the top level
    std::size_t byte = 0; // nlohmann's position: 1-based, the byte it stopped at (see textPosition)
    std::string token;    // the text it could not use, e.g. "1e400"
    bool numberOutOfRange = false;
};

// Parses `json` by events and describes the first failure; a text that parses gives a default value.
JsonFailurePlace locateJsonFailure(std::string_view json);

} // namespace rigscope::io
