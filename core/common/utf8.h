#pragma once
// Reading UTF-8 one code point at a time, for code that must treat some characters apart (escaping them
// for a terminal or a file format) without a QString round trip.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace rigscope {

// The length of the UTF-8 sequence starting at text[i] (i < text.size()) and its code point; 0 when the
// bytes there are not a well-formed sequence (overlong forms, surrogates and values past U+10FFFF included).
std::size_t decodeUtf8(std::string_view text, std::size_t i, std::uint32_t& codePoint);

// Appends `codePoint` (at most U+10FFFF, not a surrogate) to `out` as UTF-8.
void appendUtf8(std::string& out, std::uint32_t codePoint);

// Whether every byte of `text` belongs to a well-formed UTF-8 sequence.
bool isValidUtf8(std::string_view text);

} // namespace rigscope
