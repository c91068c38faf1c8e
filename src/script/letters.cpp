#include "script/letters.h"

namespace yuz {

namespace {

struct LetterInfo {
    Letter letter;
    const char* utf8;
    char ascii;
    char32_t lower;  // lowercase code point
    char32_t upper;  // uppercase code point (Turkish rules)
    bool vowel;
};

constexpr std::array<LetterInfo, kLetterCount> kLetters{{
    {Letter::a, "a", 'a', U'a', U'A', true},   {Letter::b, "b", 'b', U'b', U'B', false},
    {Letter::c, "c", 'c', U'c', U'C', false},  {Letter::cc, "ç", 'C', U'ç', U'Ç', false},
    {Letter::d, "d", 'd', U'd', U'D', false},  {Letter::e, "e", 'e', U'e', U'E', true},
    {Letter::f, "f", 'f', U'f', U'F', false},  {Letter::g, "g", 'g', U'g', U'G', false},
    {Letter::gg, "ğ", 'G', U'ğ', U'Ğ', false}, {Letter::h, "h", 'h', U'h', U'H', false},
    {Letter::ii, "ı", 'I', U'ı', U'I', true},  {Letter::i, "i", 'i', U'i', U'İ', true},
    {Letter::j, "j", 'j', U'j', U'J', false},  {Letter::k, "k", 'k', U'k', U'K', false},
    {Letter::l, "l", 'l', U'l', U'L', false},  {Letter::m, "m", 'm', U'm', U'M', false},
    {Letter::n, "n", 'n', U'n', U'N', false},  {Letter::o, "o", 'o', U'o', U'O', true},
    {Letter::oo, "ö", 'O', U'ö', U'Ö', true},  {Letter::p, "p", 'p', U'p', U'P', false},
    {Letter::r, "r", 'r', U'r', U'R', false},  {Letter::s, "s", 's', U's', U'S', false},
    {Letter::ss, "ş", 'S', U'ş', U'Ş', false}, {Letter::t, "t", 't', U't', U'T', false},
    {Letter::u, "u", 'u', U'u', U'U', true},   {Letter::uu, "ü", 'U', U'ü', U'Ü', true},
    {Letter::v, "v", 'v', U'v', U'V', false},  {Letter::y, "y", 'y', U'y', U'Y', false},
    {Letter::z, "z", 'z', U'z', U'Z', false},
}};

const LetterInfo& info(Letter l) {
    return kLetters[static_cast<int>(l)];
}

}  // namespace

const std::array<Letter, kLetterCount>& all_letters() {
    static const std::array<Letter, kLetterCount> letters = [] {
        std::array<Letter, kLetterCount> a{};
        for (int k = 0; k < kLetterCount; ++k) a[k] = kLetters[k].letter;
        return a;
    }();
    return letters;
}

std::string letter_utf8(Letter l) {
    return info(l).utf8;
}
char letter_ascii(Letter l) {
    return info(l).ascii;
}
bool is_vowel(Letter l) {
    return info(l).vowel;
}

std::optional<VisualClass> visual_class(Letter l) {
    using L = Letter;
    using V = VisualClass;
    switch (l) {
        case L::a:
            return V::A;
        case L::b:
        case L::m:
        case L::p:
            return V::BMP;
        case L::c:
        case L::cc:
        case L::j:
            return V::CCJ;
        case L::d:
        case L::t:
        case L::n:
            return V::DTN;
        case L::e:
        case L::i:
        case L::ii:
        case L::y:
            return V::EIY;
        case L::f:
        case L::v:
            return V::FV;
        case L::h:
        case L::k:
        case L::g:
            return V::HKG;
        case L::l:
            return V::L;
        case L::o:
        case L::oo:
            return V::OO;
        case L::r:
            return V::R;
        case L::s:
        case L::ss:
        case L::z:
            return V::SSZ;
        case L::u:
        case L::uu:
            return V::UU;
        case L::gg:
            return std::nullopt;
    }
    return std::nullopt;
}

const char* visual_class_key(VisualClass c) {
    static constexpr const char* keys[kVisualClassCount] = {"a", "b", "c", "d", "e", "f",
                                                            "h", "l", "o", "r", "s", "u"};
    return keys[static_cast<int>(c)];
}

std::string visual_class_letters(VisualClass c) {
    std::string s;
    for (Letter l : all_letters()) {
        if (visual_class(l) != c) continue;
        if (!s.empty()) s += ' ';
        s += letter_utf8(l);
    }
    return s;
}

std::optional<VisualClass> visual_class_from_key(std::string_view key) {
    for (int k = 0; k < kVisualClassCount; ++k) {
        const auto c = static_cast<VisualClass>(k);
        if (key == visual_class_key(c)) return c;
    }
    return std::nullopt;
}

std::optional<Letter> letter_from_char(char32_t c, ScriptEncoding encoding) {
    if (encoding == ScriptEncoding::Ascii) {
        if (c >= 0x80) return std::nullopt;
        for (const auto& li : kLetters)
            if (static_cast<char32_t>(static_cast<unsigned char>(li.ascii)) == c) return li.letter;
        return std::nullopt;
    }
    // Circumflexed vowels of loanwords (kâğıt, fakîr, sükûn) are the plain vowels.
    switch (c) {
        case U'â':
        case U'Â':
            return Letter::a;
        case U'î':
        case U'Î':
            return Letter::i;
        case U'û':
        case U'Û':
            return Letter::u;
        default:
            break;
    }
    for (const auto& li : kLetters)
        if (li.lower == c || li.upper == c) return li.letter;
    return std::nullopt;
}

char32_t turkish_lowercase(char32_t c) {
    for (const auto& li : kLetters)
        if (li.upper == c) return li.lower;
    if (c >= U'A' && c <= U'Z') return c - U'A' + U'a';  // q w x: not Turkish, still Latin
    return c;
}

}  // namespace yuz
