#pragma once
// Letter times measured from speech (speech/speech_timing.h: espeak-ng's phoneme events, a
// TextGrid, Audacity labels) as the timeline's input. The one place a SpeechTiming becomes
// LetterTimes, so every audio source reaches the timeline the same way.

#include "speech/speech_timing.h"
#include "timeline/letter_times.h"

namespace yuz {

// One span per letter (the same start and duration), the end at the audio's length (or at the
// last letter's end, if that is later), and the timing's source. Apply the picture's lead
// (speech/lip_sync.h picture_timing) first: these are the times the picture shows.
LetterTimes letter_times_from_speech(const SpeechTiming& timing);

}  // namespace yuz
