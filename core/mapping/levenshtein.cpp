#include "core/mapping/levenshtein.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace rigscope {

namespace {

// Length of the UTF-8 sequence started by a lead byte, 0 for a byte that cannot start one.
int sequenceLength(unsigned char lead)
{
    if (lead < 0x80)
        return 1;
    if (lead >= 0xC2 && lead <= 0xDF)
        return 2;
    if (lead >= 0xE0 && lead <= 0xEF)
        return 3;
    if (lead >= 0xF0 && lead <= 0xF4)
        return 4;
    return 0;
}

} // namespace

std::u16string toUtf16(std::string_view utf8)
{
    std::u16string out;
    out.reserve(utf8.size());
    std::size_t i = 0;
    while (i < utf8.size()) {
        const auto lead = static_cast<unsigned char>(utf8[i]);
        const int length = sequenceLength(lead);
        if (length == 1) {
            out.push_back(static_cast<char16_t>(lead));
            ++i;
            continue;
        }
        bool valid = length > 0 && i + static_cast<std::size_t>(length) <= utf8.size();
        std::uint32_t code = 0;
        if (valid) {
            code = lead & (0x7Fu >> length);
            for (int k = 1; k < length; ++k) {
                const auto next = static_cast<unsigned char>(utf8[i + static_cast<std::size_t>(k)]);
                if ((next & 0xC0) != 0x80) {
                    valid = false;
                    break;
                }
                code = (code << 6) | (next & 0x3Fu);
            }
            // Overlong forms, surrogates and values past U+10FFFF are not valid UTF-8.
            const std::uint32_t minimum[] = {0, 0, 0x80, 0x800, 0x10000};
            if (valid && (code < minimum[length] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)))
                valid = false;
        }
        if (!valid) {
            out.push_back(u'\uFFFD');
            ++i;
            continue;
        }
        if (code >= 0x10000) {
            code -= 0x10000;
            out.push_back(static_cast<char16_t>(0xD800 + (code >> 10)));
            out.push_back(static_cast<char16_t>(0xDC00 + (code & 0x3FF)));
        } else {
            out.push_back(static_cast<char16_t>(code));
        }
        i += static_cast<std::size_t>(length);
    }
    return out;
}

int levenshteinDistance(std::u16string_view a, std::u16string_view b)
{
    if (a.size() < b.size())
        std::swap(a, b);
    // One row over the shorter string.
    std::vector<int> row(b.size() + 1);
    std::iota(row.begin(), row.end(), 0);
    for (std::size_t i = 1; i <= a.size(); ++i) {
        int diagonal = row[0];
        row[0] = static_cast<int>(i);
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const int above = row[j];
            const int substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
            row[j] = std::min({above + 1, row[j - 1] + 1, substitution});
            diagonal = above;
        }
    }
    return row[b.size()];
}

} // namespace rigscope
