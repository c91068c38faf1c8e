#include "speech/spoken_text.h"

#include <fmt/format.h>

#include "core/error.h"
#include "script/letters.h"
#include "script/utf8.h"

namespace yuz {

std::size_t SpokenText::letter_count() const {
    std::size_t n = 0;
    for (const auto& w : words) n += w.letters.size();
    return n;
}

std::u32string SpokenText::letters() const {
    std::u32string all;
    for (const auto& w : words) all += w.letters;
    return all;
}

std::vector<int> SpokenText::word_of_letters() const {
    std::vector<int> index;
    for (std::size_t w = 0; w < words.size(); ++w) {
        index.insert(index.end(), words[w].letters.size(), static_cast<int>(w));
    }
    return index;
}

bool is_turkish_letter(char32_t c) {
    return kTurkishLetters.find(c) != std::u32string_view::npos;
}

bool is_turkish_vowel(char32_t c) {
    return std::u32string_view(U"aeıioöuü").find(c) != std::u32string_view::npos;
}

std::string utf8_from_letters(std::u32string_view letters) {
    return utf8_encode(letters);
}

namespace {

char32_t turkish_uppercase(char32_t c) {
    switch (c) {
        case U'i':
            return U'İ';
        case U'ı':
            return U'I';
        case U'ç':
            return U'Ç';
        case U'ğ':
            return U'Ğ';
        case U'ö':
            return U'Ö';
        case U'ş':
            return U'Ş';
        case U'ü':
            return U'Ü';
        default:
            return c >= U'a' && c <= U'z' ? c - U'a' + U'A' : c;
    }
}

}  // namespace

std::string synthesizer_text(const SpokenText& text) {
    // espeak-ng reads "." before a lowercase word as an abbreviation, not a sentence end (no
    // pause, no falling tone): a word after . ! ? starts with a capital, as written Turkish does.
    std::string out;
    bool sentence_start = false;
    for (const auto& w : text.words) {
        if (!out.empty()) out += ' ';
        std::u32string letters = w.letters;
        if (sentence_start && !letters.empty()) letters[0] = turkish_uppercase(letters[0]);
        out += utf8_encode(letters);
        out += w.punctuation;
        sentence_start = w.punctuation.find_first_of(".!?") != std::string::npos;
    }
    return out;
}

SpokenText spoken_text_from_utf8(std::string_view text, const FileLoc& origin) {
    // Decode byte by byte position so an error names the character's column.
    SpokenText out;
    bool in_word = false;
    FileLoc loc = origin;
    if (loc.line == 0) loc.line = 1;
    if (loc.column == 0) loc.column = 1;
    std::size_t i = 0;
    while (i < text.size()) {
        std::size_t len = 1;
        const auto b0 = static_cast<unsigned char>(text[i]);
        if (b0 >= 0xF0)
            len = 4;
        else if (b0 >= 0xE0)
            len = 3;
        else if (b0 >= 0xC0)
            len = 2;
        const auto decoded = decode_utf8_strict(text.substr(i, len));
        if (!decoded || decoded->size() != 1) throw InputError(loc, "not valid UTF-8");
        const char32_t c = turkish_lowercase((*decoded)[0]);
        if (is_turkish_letter(c)) {
            if (!in_word) out.words.emplace_back();
            out.words.back().letters.push_back(c);
            in_word = true;
        } else if (c == U',' || c == U'.' || c == U'?' || c == U'!') {
            if (out.words.empty()) throw InputError(loc, "punctuation before the first word");
            out.words.back().punctuation.push_back(static_cast<char>(c));
            in_word = false;
        } else if (c == U' ' || c == U'\t' || c == U'\n' || c == U'\r') {
            in_word = false;
        } else {
            throw InputError(loc,
                             fmt::format("'{}' is not a Turkish letter, punctuation mark or space",
                                         utf8_encode(std::u32string(1, (*decoded)[0]))));
        }
        if (c == U'\n') {
            ++loc.line;
            loc.column = 1;
        } else {
            ++loc.column;
        }
        i += len;
    }
    return out;
}

}  // namespace yuz
