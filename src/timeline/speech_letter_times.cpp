#include "timeline/speech_letter_times.h"

#include <algorithm>

namespace yuz {

LetterTimes letter_times_from_speech(const SpeechTiming& timing) {
    LetterTimes times;
    times.letters.reserve(timing.letters.size());
    for (const LetterTiming& l : timing.letters) times.letters.push_back({l.start, l.duration});
    times.end = timing.duration;
    if (!times.letters.empty()) times.end = std::max(times.end, times.letters.back().end());
    times.source = timing.source;
    return times;
}

}  // namespace yuz
