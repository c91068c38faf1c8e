#pragma once
// When each letter is heard: the common result of every timing source (espeak-ng's phoneme
// events, a Praat TextGrid, an Audacity label track), which the timeline consumes in place of
// the thesis's fixed letter rate. Times are audio times in ticks from the clip's first sample;
// the picture's lead over the sound is applied separately (speech/lip_sync.h).

#include <filesystem>
#include <string>
#include <vector>

#include "core/file_loc.h"
#include "core/ticks.h"

namespace yuz {

struct LetterTiming {
    Ticks start = 0;
    Ticks duration = 0;  // > 0; the next letter starts at start + duration or later (a pause)
    std::string phones;  // the phone labels heard as this letter, space-separated ("" when the
                         // letter is silent and shares its neighbour's time, as ğ after a vowel)
    Ticks end() const { return start + duration; }
};

struct SpeechTiming {
    std::string source;  // "espeak-ng (voice tr)", "textgrid x.TextGrid tier phones", ...
    std::vector<LetterTiming> letters;  // one per letter of the SpokenText, in reading order
    Ticks duration = 0;                 // the whole clip: the audio's length
    std::filesystem::path audio;        // the WAV the times belong to (empty if none)
};

// A labelled stretch of audio: one interval of an aligner's phone or word tier, or one of
// espeak-ng's phonemes (which ends where the next begins).
struct TimedLabel {
    std::string label;
    Ticks start = 0;
    Ticks end = 0;
    FileLoc loc;  // where the label is written (empty for espeak-ng's events)
};

}  // namespace yuz
