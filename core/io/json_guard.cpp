#include "core/io/json_guard.h"

namespace rigscope::io {

Result<void> checkJsonNesting(std::string_view json, std::uint32_t maxDepth)
{
    std::uint32_t depth = 0;
    bool inString = false;
    bool escaped = false;
    for (std::size_t i = 0; i < json.size(); ++i) {
        const char c = json[i];
        if (inString) {
            if (escaped)
                escaped = false;
            else if (c == '\\')
                escaped = true;
            else if (c == '"')
                inString = false;
            continue;
        }
        switch (c) {
        case '"': inString = true; break;
        case '{':
        case '[':
            if (++depth > maxDepth)
                return makeError("JSON", "nesting deeper than " + std::to_string(maxDepth) + " levels at byte " +
                                             std::to_string(i));
            break;
        case '}':
        case ']':
            if (depth == 0)
                return makeError("JSON", "unbalanced '" + std::string(1, c) + "' at byte " + std::to_string(i));
            --depth;
            break;
        default: break;
        }
    }
    if (inString)
        return makeError("JSON", "unterminated string");
    if (depth != 0)
        return makeError("JSON", "text ends inside an object or array");
    return {};
}

} // namespace rigscope::io
