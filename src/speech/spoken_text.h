#pragma once
// The words yuz says, as the script module hands them over: Turkish letters only (numbers
// already spelled out as number words), grouped into words, each with the punctuation that
// follows it (punctuation shapes the synthesizer's pauses and intonation). Letters are numbered
// in reading order across all words; every timing result is indexed by that number, so tags,
// which the script attaches to the next letter (thesis 7.5), keep their place without marks.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "core/file_loc.h"

namespace yuz {

struct SpokenWord {
    std::u32string letters;  // lowercase Turkish letters: a b c ç d e f g ğ h ı i j k l m n o ö p r
                             // s ş t u ü v y z
    std::string punctuation;  // what follows the word: "", ",", ".", "?" or "!" (or several)
};

struct SpokenText {
    std::vector<SpokenWord> words;

    std::size_t letter_count() const;
    std::u32string letters() const;            // all letters in reading order
    std::vector<int> word_of_letters() const;  // for each letter, the index of its word
};

// The 29 letters of the Turkish alphabet (thesis 7.2), lowercase.
inline constexpr std::u32string_view kTurkishLetters = U"abcçdefgğhıijklmnoöprsştuüvyz";
bool is_turkish_letter(char32_t c);
bool is_turkish_vowel(char32_t c);

// A letter string as UTF-8.
std::string utf8_from_letters(std::u32string_view letters);

// The text handed to the synthesizer: words separated by spaces, punctuation kept.
std::string synthesizer_text(const SpokenText& text);

// Plain Turkish text (UTF-8, no tags, no digits) split into words, with Turkish lowercasing
// (I -> ı, İ -> i). Anything else is an InputError at its place (`origin` is the first character).
SpokenText spoken_text_from_utf8(std::string_view text, const FileLoc& origin);

}  // namespace yuz
