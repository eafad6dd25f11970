#include "core/common/printable_text.h"

#include <cstdint>
#include <cstdio>

namespace rigscope {

namespace {

bool isBidiControl(std::uint32_t c)
{
    return c == 0x061C || c == 0x200E || c == 0x200F || c == 0x2028 || c == 0x2029 || (c >= 0x202A && c <= 0x202E) ||
           (c >= 0x2066 && c <= 0x2069);
}

// The length of the UTF-8 sequence starting at text[i] and its code point; 0 when the bytes there are not
// a well-formed sequence (overlong forms, surrogates and values past U+10FFFF included).
std::size_t decodeUtf8(std::string_view text, std::size_t i, std::uint32_t& codePoint)
{
    const unsigned char lead = static_cast<unsigned char>(text[i]);
    std::size_t length = 0;
    std::uint32_t minimum = 0;
    if (lead < 0x80) {
        codePoint = lead;
        return 1;
    } else if ((lead & 0xE0) == 0xC0) {
        length = 2, minimum = 0x80, codePoint = lead & 0x1F;
    } else if ((lead & 0xF0) == 0xE0) {
        length = 3, minimum = 0x800, codePoint = lead & 0x0F;
    } else if ((lead & 0xF8) == 0xF0) {
        length = 4, minimum = 0x10000, codePoint = lead & 0x07;
    } else {
        return 0;
    }
    if (i + length > text.size())
        return 0;
    for (std::size_t k = 1; k < length; ++k) {
        const unsigned char next = static_cast<unsigned char>(text[i + k]);
        if ((next & 0xC0) != 0x80)
            return 0;
        codePoint = (codePoint << 6) | (next & 0x3F);
    }
    if (codePoint < minimum || codePoint > 0x10FFFF || (codePoint >= 0xD800 && codePoint <= 0xDFFF))
        return 0;
    return length;
}

} // namespace

std::string printableText(std::string_view text, std::size_t maxBytes)
{
    std::string out;
    std::size_t i = 0;
    while (i < text.size()) {
        std::uint32_t c = 0;
        const std::size_t length = decodeUtf8(text, i, c);
        char escaped[8];
        std::string_view piece;
        if (length == 0) {
            std::snprintf(escaped, sizeof escaped, "\\x%02x", unsigned(static_cast<unsigned char>(text[i])));
            piece = escaped;
        } else if (c < 0x20 || c == 0x7f) {
            std::snprintf(escaped, sizeof escaped, "\\x%02x", unsigned(c));
            piece = escaped;
        } else if ((c >= 0x80 && c <= 0x9F) || isBidiControl(c)) {
            std::snprintf(escaped, sizeof escaped, "\\u%04x", unsigned(c));
            piece = escaped;
        } else {
            piece = text.substr(i, length);
        }
        if (out.size() + piece.size() > maxBytes) {
            out += "...";
            break;
        }
        out += piece;
        i += length == 0 ? 1 : length;
    }
    return out;
}

QString printableText(const QString& text)
{
    const QByteArray utf8 = text.toUtf8();
    return QString::fromStdString(
        printableText(std::string_view(utf8.constData(), std::size_t(utf8.size())), std::size_t(-1)));
}

} // namespace rigscope
