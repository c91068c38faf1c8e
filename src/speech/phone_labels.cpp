#include "speech/phone_labels.h"

#include <algorithm>
#include <array>
#include <utility>

#include "script/letters.h"
#include "script/utf8.h"

namespace yuz {

namespace {

struct LabelLetters {
    std::u32string_view label;
    std::u32string_view letters;
};

// Base phone (marks stripped) -> letters. espeak-ng's Turkish mnemonics, IPA, and the
// unambiguous Turkish letters themselves.
constexpr std::array kPhones = {
    LabelLetters{U"a", U"a"},  LabelLetters{U"ɑ", U"a"},  LabelLetters{U"ɐ", U"a"},
    LabelLetters{U"e", U"e"},  LabelLetters{U"E", U"e"},  LabelLetters{U"ɛ", U"e"},
    LabelLetters{U"&", U"e"},  LabelLetters{U"æ", U"e"},  LabelLetters{U"ə", U"eı"},
    LabelLetters{U"@", U"ı"},  LabelLetters{U"ɯ", U"ı"},  LabelLetters{U"ı", U"ı"},
    LabelLetters{U"ɨ", U"ı"},  LabelLetters{U"ɤ", U"ı"},  LabelLetters{U"i", U"i"},
    LabelLetters{U"I", U"i"},  LabelLetters{U"ɪ", U"i"},  LabelLetters{U"o", U"o"},
    LabelLetters{U"O", U"o"},  LabelLetters{U"ɔ", U"o"},  LabelLetters{U"W", U"ö"},
    LabelLetters{U"œ", U"ö"},  LabelLetters{U"ö", U"ö"},  LabelLetters{U"ø", U"öü"},
    LabelLetters{U"u", U"u"},  LabelLetters{U"U", U"u"},  LabelLetters{U"ʊ", U"u"},
    LabelLetters{U"y", U"ü"},  LabelLetters{U"Y", U"ü"},  LabelLetters{U"ʏ", U"ü"},
    LabelLetters{U"ü", U"ü"},  LabelLetters{U"b", U"b"},  LabelLetters{U"β", U"b"},
    LabelLetters{U"dZ", U"c"}, LabelLetters{U"dʒ", U"c"}, LabelLetters{U"ʤ", U"c"},
    LabelLetters{U"tS", U"ç"}, LabelLetters{U"tʃ", U"ç"}, LabelLetters{U"ʧ", U"ç"},
    LabelLetters{U"ç", U"çh"}, LabelLetters{U"d", U"d"},  LabelLetters{U"f", U"f"},
    LabelLetters{U"ɸ", U"f"},  LabelLetters{U"g", U"g"},  LabelLetters{U"ɡ", U"g"},
    LabelLetters{U"J", U"g"},  LabelLetters{U"ɟ", U"g"},  LabelLetters{U"Q", U"ğ"},
    LabelLetters{U"ɣ", U"ğ"},  LabelLetters{U"ɰ", U"ğ"},  LabelLetters{U"ğ", U"ğ"},
    LabelLetters{U"j", U"yğ"}, LabelLetters{U"ʝ", U"yğ"}, LabelLetters{U"h", U"h"},
    LabelLetters{U"x", U"h"},  LabelLetters{U"ɦ", U"h"},  LabelLetters{U"χ", U"h"},
    LabelLetters{U"Z", U"j"},  LabelLetters{U"ʒ", U"j"},  LabelLetters{U"k", U"k"},
    LabelLetters{U"c", U"k"},  LabelLetters{U"q", U"k"},  LabelLetters{U"l", U"l"},
    LabelLetters{U"L", U"l"},  LabelLetters{U"ɫ", U"l"},  LabelLetters{U"ʎ", U"l"},
    LabelLetters{U"m", U"m"},  LabelLetters{U"ɱ", U"m"},  LabelLetters{U"n", U"n"},
    LabelLetters{U"N", U"n"},  LabelLetters{U"ŋ", U"n"},  LabelLetters{U"ɲ", U"n"},
    LabelLetters{U"p", U"p"},  LabelLetters{U"r", U"r"},  LabelLetters{U"R", U"r"},
    LabelLetters{U"*", U"r"},  LabelLetters{U"ɾ", U"r"},  LabelLetters{U"ɹ", U"r"},
    LabelLetters{U"s", U"s"},  LabelLetters{U"S", U"ş"},  LabelLetters{U"ʃ", U"ş"},
    LabelLetters{U"ş", U"ş"},  LabelLetters{U"t", U"t"},  LabelLetters{U"v", U"v"},
    LabelLetters{U"ʋ", U"v"},  LabelLetters{U"w", U"v"},  LabelLetters{U"z", U"z"},
    LabelLetters{U"ʔ", U""},   LabelLetters{U"?", U""},
};

constexpr std::array<std::pair<std::string_view, std::string_view>, 22> kEspeakToIpa = {{
    {"E", "ɛ"}, {"&", "æ"}, {"@", "ɯ"},   {"I", "ɪ"},   {"O", "ɔ"}, {"W", "œ"},
    {"U", "ʊ"}, {"Y", "ʏ"}, {"dZ", "dʒ"}, {"tS", "tʃ"}, {"J", "ɟ"}, {"Q", "ɣ"},
    {"Z", "ʒ"}, {"L", "ɫ"}, {"N", "ŋ"},   {"R", "r"},   {"*", "ɾ"}, {"S", "ʃ"},
    {"g", "ɡ"}, {"a", "a"}, {"e", "e"},   {"i", "i"},
}};

bool is_silence_word(std::string_view s) {
    std::string lower(s);
    std::transform(lower.begin(), lower.end(), lower.begin(), [](char c) {
        return static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    });
    for (std::string_view w : {"", "_", "__", "_:", "_!", "||", "#", "sil", "sp", "spn", "<eps>",
                               "<sil>", "pau", "silence", "<p:>", "<p>"}) {
        if (lower == w) return true;
    }
    return false;
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    return s;
}

}  // namespace

PhoneReading read_phone_label(std::string_view label) {
    PhoneReading r;
    label = trim(label);
    if (is_silence_word(label)) {
        r.silence = true;
        r.known = true;
        return r;
    }
    const auto decoded = decode_utf8_strict(label);
    if (!decoded) return r;
    std::u32string base;
    for (char32_t c : *decoded) {
        if (c == U':' || c == U'ː' || c == U'ˑ') {
            r.long_vowel = true;
        } else if (c == U'\'' || c == U',' || c == U'^' || c == U'#' || c == U'-' ||
                   (c >= U'0' && c <= U'9')) {
            // stress marks, espeak's palatal/variant marks, ARPAbet-style stress digits
        } else if (c >= 0x02B0 && c <= 0x02FF) {
            // spacing modifiers: stress ˈ ˌ, ʲ ʰ ʷ and the like
        } else if (c >= 0x0300 && c <= 0x036F) {
            // combining marks: tie bars (t͡ʃ), devoicing rings, syllabic marks
        } else {
            base.push_back(c);
        }
    }
    for (const auto& p : kPhones) {
        if (p.label == base) {
            r.known = true;
            r.letters = p.letters;
            return r;
        }
    }
    return r;
}

std::string ipa_from_espeak_phoneme(std::string_view mnemonic) {
    if (is_silence_word(trim(mnemonic))) return "";
    std::string base(mnemonic);
    std::string length;
    if (!base.empty() && base.back() == ':') {
        base.pop_back();
        length = "ː";
    }
    for (const auto& [from, to] : kEspeakToIpa) {
        if (from == base) return std::string(to) + length;
    }
    return base + length;
}

}  // namespace yuz
