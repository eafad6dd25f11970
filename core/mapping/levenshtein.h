#pragma once
// Edit distance as the seed engine computed it in JavaScript: over UTF-16 code units, case-sensitive,
// unit cost for insertion, deletion and substitution.

#include <string>
#include <string_view>

namespace rigscope {

// UTF-8 to UTF-16 code units, as a JavaScript string holds the text. Invalid UTF-8 sequences become
// U+FFFD (one code unit per offending byte), so no input is rejected.
std::u16string toUtf16(std::string_view utf8);

// Levenshtein distance between two UTF-16 strings. O(|a|·|b|) time, O(min) memory.
int levenshteinDistance(std::u16string_view a, std::u16string_view b);

} // namespace rigscope
