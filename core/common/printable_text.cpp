#include "core/common/printable_text.h"

#include <cstdio>

namespace rigscope {

std::string printableText(std::string_view text, std::size_t maxBytes)
{
    std::string out;
    for (unsigned char c : text) {
        if (out.size() >= maxBytes) {
            out += "...";
            break;
        }
        if (c < 0x20 || c == 0x7f) {
            char escaped[8];
            std::snprintf(escaped, sizeof escaped, "\\x%02x", c);
            out += escaped;
        } else {
            out.push_back(char(c));
        }
    }
    return out;
}

} // namespace rigscope
