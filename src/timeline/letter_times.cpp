#include "timeline/letter_times.h"

#include <fmt/core.h>

#include <stdexcept>

namespace yuz {

LetterTimes fixed_rate_letter_times(const Utterance& utterance, const AnimationDesc& settings) {
    const Ticks letter = ticks_from_seconds(settings.letter_duration);
    LetterTimes out;
    out.source = "fixed";
    Ticks t = ticks_from_seconds(settings.lead_in);
    for (const Segment& s : utterance.segments) {
        if (s.kind == SegmentKind::Pause) {
            // the previous letter ends at t; hold, then a letter's time to reach the next one
            t += ticks_from_seconds(s.punctuation() ? settings.punctuation_pause_duration
                                                  : settings.pause_duration) +
                 letter;
            continue;
        }
        out.letters.push_back({t, letter});
        t += letter;
    }
    const Ticks last =
        out.letters.empty() ? ticks_from_seconds(settings.lead_in) : out.letters.back().start;
    out.end = last + ticks_from_seconds(settings.lead_out);
    return out;
}

void check_letter_times(const Utterance& utterance, const LetterTimes& times) {
    if (times.letters.size() != utterance.letter_count())
        throw std::invalid_argument(fmt::format("letter times ({}) has {} letters, the script {}",
                                                times.source, times.letters.size(),
                                                utterance.letter_count()));
    Ticks prev_end = 0;
    for (std::size_t k = 0; k < times.letters.size(); ++k) {
        const LetterSpan& l = times.letters[k];
        if (l.start < prev_end || l.duration < 0)
            throw std::invalid_argument(
                fmt::format("letter times ({}): letter {} starts before the one before it ends",
                            times.source, k + 1));
        prev_end = l.end();
    }
}

}  // namespace yuz
