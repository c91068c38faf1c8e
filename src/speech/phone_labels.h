#pragma once
// Phone labels as they come from espeak-ng (its Turkish mnemonics: E, @, W, tS, dZ, J, L, *, ...)
// or from a forced aligner (IPA: ɛ, ɯ, œ, tʃ, dʒ, ɟ, ɫ, ɾ, ...), read as the Turkish letters that
// can sound as them. Turkish is spoken as written (thesis 6.1), so a phone sequence lines up
// with the letters; this table is what lets an aligner match them.
//
// Where espeak's mnemonics and IPA disagree, IPA wins: `c` is the palatal k (as in `kedi`, also
// espeak's meaning), `j` is the glide y (and the ğ of `değil`), never the letters c and j.

#include <string>
#include <string_view>

namespace yuz {

struct PhoneReading {
    bool silence = false;     // a pause: "", "_", "sil", "sp", "spn", "<eps>", ...
    bool known = false;       // a phone (or pause) this table recognises
    bool long_vowel = false;  // marked long (":" or "ː"), as a vowel before ğ is
    std::u32string letters;   // the letters that can sound as this phone (empty for a glottal stop)
};

PhoneReading read_phone_label(std::string_view label);

// The IPA spelling of one of espeak-ng's phoneme mnemonics ("" for its pauses), so a TextGrid
// written from espeak's timing reads like an aligner's.
std::string ipa_from_espeak_phoneme(std::string_view mnemonic);

}  // namespace yuz
