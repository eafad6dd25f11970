#include "core/common/printable_text.h"

#include "core/common/utf8.h"

#include <cstdint>
#include <cstdio>

namespace rigscope {

namespace {

bool isBidiControl(std::uint32_t c)
{
    return c == 0x061C || c == 0x200E || c == 0x200F || c == 0x2028 || c == 0x2029 || (c >= 0x202A && c <= 0x202E) ||
           (c >= 0x2066 && c <= 0x2069);
}

} // namespace

std::string printableText(std::string_view text, std::size_t maxBytes)
{
    std::string out;
    std::size_t i = 0;
    while (i < text.size()) {
        std::uint32_t c = 0;
        const std::size_t length = decodeUtf8(text, i, c);
        char escaped[16];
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
