#pragma once
// Tokens of a script (thesis 7.2, 7.4): letters, white space, punctuation marks and tags. Each
// carries where it came from, so every later message can name line and column.

#include <string>
#include <vector>

#include "core/file_loc.h"
#include "script/letters.h"

namespace yuz {

enum class TokenKind { Letter, Space, Punctuation, Tag };

// One word inside a tag's braces, e.g. "HAPPINESS" or "3".
struct TagWord {
    std::string text;
    FileLoc loc;
};

struct Token {
    TokenKind kind = TokenKind::Space;
    FileLoc loc;
    Letter letter = Letter::a;   // Letter
    char punctuation = 0;        // Punctuation: one of ! , . ?
    bool from_digits = false;    // Letter/Space made by reading digits as number words
    char verb = 0;               // Tag: 'b' or 'e'
    std::vector<TagWord> words;  // Tag: the words between the braces
    FileLoc close_loc;           // Tag: the closing brace
};

}  // namespace yuz
