#pragma once
// UTF-8 decoding that keeps each character's line and column (columns count code points), and
// reports malformed bytes instead of guessing: a script must name the place of every problem.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/file_loc.h"

namespace yuz {

struct DecodedChar {
    char32_t code = 0;  // U+FFFD for a malformed sequence
    bool valid = true;  // false: the bytes at this place are not UTF-8
    FileLoc loc;
};

// Decodes `text`, whose first character sits at `origin` (line/column; later lines start at
// column 1). Overlong forms, surrogates, values past U+10FFFF and truncated sequences are
// invalid; each malformed sequence gives one invalid character and decoding goes on.
std::vector<DecodedChar> decode_utf8(std::string_view text, const FileLoc& origin);

// The code points of `text`, or nothing if any of it is not well-formed UTF-8 (for short
// strings such as labels and words, where a place inside them is not worth reporting).
std::optional<std::u32string> decode_utf8_strict(std::string_view text);

// The UTF-8 bytes of one code point, and of a string of them.
std::string utf8_encode(char32_t c);
std::string utf8_encode(std::u32string_view text);

// How a character reads in a message: the character itself, or U+XXXX for controls.
std::string describe_char(char32_t c);

}  // namespace yuz
