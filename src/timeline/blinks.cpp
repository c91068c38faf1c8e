#include "timeline/blinks.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "timeline/pose_keys.h"

namespace yuz {

double LidTrack::at(Ticks t) const {
    double value = 0;
    for (const LidMove& m : moves) {
        if (t < m.start) break;
        if (t >= m.end()) {
            value = m.to;
            continue;
        }
        const double u = static_cast<double>(t - m.start) / static_cast<double>(m.duration);
        // Eased in and out: a lid starts and stops smoothly.
        const double f = 0.5 - 0.5 * std::cos(u * std::numbers::pi);
        return m.from + (m.to - m.from) * f;
    }
    return value;
}

Ticks LidTrack::end() const {
    return moves.empty() ? 0 : moves.back().end();
}

Ticks BlinkTracks::end() const {
    return std::max(left.end(), right.end());
}

BlinkTracks schedule_blinks(const Utterance& utterance, const LetterTimes& times,
                            const AnimationDesc& settings) {
    BlinkTracks tracks;
    const Ticks close = std::max<Ticks>(1, ticks_from_seconds(settings.blink_close_duration));
    const Ticks open = std::max<Ticks>(1, ticks_from_seconds(settings.blink_open_duration));
    struct Lid {
        LidTrack* track;
        double state = 0;   // where the lid ends up after its queued moves
        Ticks free_at = 0;  // when its last queued move is over
    };
    Lid left{&tracks.left}, right{&tracks.right};
    for (const BlinkCommand& b : utterance.blinks) {
        const Ticks at = segment_start(utterance, times, b.before_segment);
        const double target = b.close ? 1.0 : 0.0;
        for (Lid* lid : {&left, &right}) {
            const bool affected =
                b.eyes == BlinkEyes::Both || (b.eyes == BlinkEyes::Left) == (lid == &left);
            if (!affected || lid->state == target) continue;
            const LidMove m{std::max(at, lid->free_at), b.close ? close : open, lid->state, target};
            lid->track->moves.push_back(m);
            lid->state = target;
            lid->free_at = m.end();
        }
    }
    return tracks;
}

}  // namespace yuz
