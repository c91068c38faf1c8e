#pragma once
// UTF-8 decoding that keeps each character's line and column (columns count code points), and
// reports malformed bytes instead of guessing: a script must name the place of every problem.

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

// The UTF-8 bytes of one code point.
std::string utf8_encode(char32_t c);

// How a character reads in a message: the character itself, or U+XXXX for controls.
std::string describe_char(char32_t c);

}  // namespace yuz
