#pragma once
// Text from a file (a name, a URI, a finding quoting one) as it may be shown to a person: in a terminal, an
// escape or carriage return would rewrite what is on screen (forge a "warnings: none" line), a NUL ends a
// C string early, and a bidirectional override makes the rest of the line read in another order. The CLI's
// tables and messages and the GUI's tables, dialogs and status texts all pass names through here; JSON
// output does not (JSON escaping is the rule there).

#include <QString>

#include <cstddef>
#include <string>
#include <string_view>

namespace rigscope {

// `text` (UTF-8) with the characters that act on the display escaped: C0 controls and DEL as \xNN, C1
// controls (U+0080..U+009F) and the Unicode bidirectional formatting characters (U+061C, U+200E, U+200F,
// U+2028, U+2029, U+202A..U+202E, U+2066..U+2069) as \uNNNN, and bytes that are not UTF-8 as \xNN; every
// other character as it is. Cut to at most `maxBytes` bytes of output (never inside a character or an
// escape) followed by "..." when it was longer.
std::string printableText(std::string_view text, std::size_t maxBytes = 200);

// The same for text already in a QString (the GUI's labels and tables), with no length limit.
QString printableText(const QString& text);

} // namespace rigscope
