#pragma once
// The little Unicode the speech module needs for labels and words: UTF-8 to code points and
// back, and Turkish lowercasing (dotted and dotless i differ from the Latin rules).

#include <optional>
#include <string>
#include <string_view>

namespace yuz {

// The code points of `text`, or nothing if it is not well-formed UTF-8.
std::optional<std::u32string> decode_utf8_strict(std::string_view text);

std::string encode_utf8(std::u32string_view text);

// Turkish lowercase: I -> ı, İ -> i, Ç Ğ Ö Ş Ü -> ç ğ ö ş ü, A-Z -> a-z; others unchanged.
char32_t turkish_lowercase(char32_t c);

}  // namespace yuz
