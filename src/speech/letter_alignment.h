#pragma once
// From labelled audio to letter times. Phones are lined up with the letters by a minimum-cost
// alignment (Turkish is spoken as written, so nearly every letter meets one phone it can sound
// as); words are matched one to one and their letters share the word's time.
//
// Every letter gets a time, even the silent ones: a letter that meets no phone (ğ after a vowel,
// which only lengthens it; a doubled consonant spoken once) takes a share of its neighbour in
// the same word, so ğ holds the end of the vowel before it.

#include <vector>

#include "core/file_loc.h"
#include "speech/speech_timing.h"
#include "speech/spoken_text.h"

namespace yuz {

enum class UnknownPhones {
    Error,  // a label the phone table does not know is an InputError at its place (files)
    Extra,  // it is heard but matches no letter (the synthesizer's own events)
};

// Times every letter of `text` from `phones` (in time order; pauses allowed). `where` names the
// source for errors that have no better place (no phones at all).
std::vector<LetterTiming> time_letters_from_phones(const SpokenText& text,
                                                   const std::vector<TimedLabel>& phones,
                                                   UnknownPhones unknown, const FileLoc& where);

// Times every letter from one label per word of `text` (pauses allowed between them); the
// letters of a word split its interval, vowels a little longer than consonants.
std::vector<LetterTiming> time_letters_from_words(const SpokenText& text,
                                                  const std::vector<TimedLabel>& words,
                                                  const FileLoc& where);

// Whether the labels that are not pauses spell the words of `text`, in order (Turkish case
// rules; punctuation inside a label ignored).
bool labels_spell_words(const SpokenText& text, const std::vector<TimedLabel>& labels);

}  // namespace yuz
