#pragma once
// The 29 letters of the Turkish alphabet and the visual classes of Table 6.2: letters in one
// class share a mouth posture. ğ has no posture of its own: it lengthens the vowel before it
// (SEED-NOTES ruling), so the face holds that posture.

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "script/encoding.h"

namespace yuz {

enum class Letter : unsigned char {
    a,
    b,
    c,
    cc,
    d,
    e,
    f,
    g,
    gg,
    h,
    ii,
    i,
    j,
    k,
    l,
    m,
    n,
    o,
    oo,
    p,
    r,
    s,
    ss,
    t,
    u,
    uu,
    v,
    y,
    z
};
// (cc = ç, gg = ğ, ii = dotless ı, oo = ö, ss = ş, uu = ü)
inline constexpr int kLetterCount = 29;

// Table 6.2 has 13 rows; its 13th ("see seventh row") adds no posture, so there are 12 classes.
enum class VisualClass : unsigned char { A, BMP, CCJ, DTN, EIY, FV, HKG, L, OO, R, SSZ, UU };
inline constexpr int kVisualClassCount = 12;

// Every letter in alphabetical order.
const std::array<Letter, kLetterCount>& all_letters();

// The letter in UTF-8 Turkish ("ş"), and in the thesis's ASCII ("S").
std::string letter_utf8(Letter l);
char letter_ascii(Letter l);

bool is_vowel(Letter l);

// The posture class of a letter; empty for ğ, which holds the posture before it.
std::optional<VisualClass> visual_class(Letter l);

// A class's name in data files: the first letter of its row ("a", "b", "c", "d", "e", "f", "h",
// "l", "o", "r", "s", "u"), and all its letters for messages ("b m p").
const char* visual_class_key(VisualClass c);
std::string visual_class_letters(VisualClass c);
std::optional<VisualClass> visual_class_from_key(std::string_view key);

// The letter a character spells in an encoding, if any. UTF-8 follows Turkish case rules
// (I -> ı, İ -> i) and reads â î û as a i u; ASCII is lowercase only plus C G I O U S.
std::optional<Letter> letter_from_char(char32_t c, ScriptEncoding encoding);

// Turkish lowercase of one character: I -> ı, İ -> i, Ç Ğ Ö Ş Ü -> ç ğ ö ş ü, A-Z -> a-z;
// anything else unchanged.
char32_t turkish_lowercase(char32_t c);

}  // namespace yuz
