#pragma once
// When each letter is said: the timeline's input, so the thesis's fixed letter rate is one
// source among others (a speech module supplies times measured from audio the same way).

#include <string>
#include <vector>

#include "core/ticks.h"
#include "script/utterance.h"
#include "timeline/animation_desc.h"

namespace yuz {

// One letter: its keyframe (the posture reached) at `start`; it is over at start + duration.
// A later letter starts at or after that end; a gap is silence (a pause, if the script has one
// there).
struct LetterSpan {
    Ticks start = 0;
    Ticks duration = 0;
    Ticks end() const { return start + duration; }
};

struct LetterTimes {
    std::vector<LetterSpan> letters;  // one per letter of the utterance, in order
    Ticks end = 0;                    // the face is back at rest (with its expressions) here
    std::string source;               // "fixed", or what measured the times
};

// The thesis's fixed rate: the first letter after lead_in, one letter every letter_duration;
// a pause holds pause_duration (punctuation_pause_duration if its run has punctuation) with a
// letter_duration on each side to reach and leave it; the rest comes lead_out after the last
// letter's keyframe.
LetterTimes fixed_rate_letter_times(const Utterance& utterance, const AnimationDesc& settings);

// Whether `times` fits `utterance` (one span per letter, starts in order, no overlaps);
// throws std::invalid_argument naming the first problem.
void check_letter_times(const Utterance& utterance, const LetterTimes& times);

}  // namespace yuz
