#pragma once
// Eyelids as timed events (5.2.2): a BLINK tag starts a lid moving where it stands in the
// script (blinks belong at pauses), closing in blink_close_duration and opening in
// blink_open_duration, eased in and out. A lid already moving finishes first, so
// \b{BLINK 0 3}\b{BLINK 0 2} at one place is one full blink: the opening follows the closing.

#include <vector>

#include "core/ticks.h"
#include "script/utterance.h"
#include "timeline/animation_desc.h"
#include "timeline/letter_times.h"

namespace yuz {

struct LidMove {
    Ticks start = 0;
    Ticks duration = 0;
    double from = 0, to = 0;  // closure: 0 open, 1 closed
    Ticks end() const { return start + duration; }
};

// One eyelid: its moves in time order, never overlapping.
struct LidTrack {
    std::vector<LidMove> moves;
    double at(Ticks t) const;  // closure at time t
    Ticks end() const;         // when the last move is over (0 if none)
};

struct BlinkTracks {
    LidTrack left, right;  // the face's own left and right
    Ticks end() const;
};

BlinkTracks schedule_blinks(const Utterance& utterance, const LetterTimes& times,
                            const AnimationDesc& settings);

}  // namespace yuz
