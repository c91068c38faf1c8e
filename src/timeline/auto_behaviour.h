#pragma once
// Behaviour the face shows on its own ([animation.auto]), as its own pass over a timeline's
// inputs: blinks at pauses and at a natural rate where the script gives none, small gaze
// shifts (saccades of a few degrees, every second or two, back to centre), and eyebrow raises
// on questions and on sentence-stressed words. Seeded and
// deterministic: the same script, times and seed give the same blinks and shifts. Explicit tags
// win: no automatic blink comes near a scripted one or while a lid is held closed, and the
// automatic gaze rests while the script turns the eyes (a GAZE tag away from centre), and no
// automatic raise comes on a word where the script sets EYEBROW.

#include <cstdint>
#include <vector>

#include "core/ticks.h"
#include "script/utterance.h"
#include "timeline/animation_desc.h"
#include "timeline/blinks.h"
#include "timeline/letter_times.h"

namespace yuz {

// A natural blink rate is 15-20 a minute at rest (fewer while speaking): one every 3-4 s.
inline constexpr double kAutoBlinkMinInterval = 2.8;  // seconds between automatic blinks
inline constexpr double kAutoBlinkMaxInterval = 4.2;
// No automatic blink this close (seconds) to a scripted lid move.
inline constexpr double kAutoBlinkClearance = 1.5;
// A silence at least this long (seconds) between letters is a pause worth a blink.
inline constexpr double kAutoBlinkPause = 0.15;

// `scripted` with automatic blinks added (both lids: a close then an open) if
// settings.automatic.blinks; unchanged otherwise.
BlinkTracks add_auto_blinks(const BlinkTracks& scripted, const LetterTimes& times,
                            const AnimationDesc& settings);

// The eyes' automatic offset from where the tags point them: from `time` on, the gaze moves to
// (yaw, pitch) over kSaccadeDuration and stays there until the next shift.
struct GazeShift {
    Ticks time = 0;
    double yaw_degrees = 0, pitch_degrees = 0;
};
inline constexpr double kSaccadeDuration = 0.04;  // seconds: saccades are fast

// Shifts every 1-2 s, alternately away (up to 3 degrees of yaw, 2 of pitch) and back to centre,
// ending at centre; empty unless settings.automatic.gaze.
std::vector<GazeShift> auto_gaze_shifts(const LetterTimes& times, const AnimationDesc& settings);

// The automatic gaze offset at t.
void auto_gaze_at(const std::vector<GazeShift>& shifts, Ticks t, double& yaw, double& pitch);

// An automatic eyebrow raise: the EYEBROW overlay at `level`, eased in from `start` to `peak`,
// held to `release` and eased out by `end`.
struct BrowRaise {
    Ticks start = 0, peak = 0, release = 0, end = 0;
    int level = 0;
    FileLoc loc;  // the first letter of the word it marks
};
inline constexpr double kBrowRiseSeconds = 0.15;  // brows lift just ahead of the word
inline constexpr double kBrowFallSeconds = 0.35;  // and settle more slowly after it
inline constexpr int kQuestionBrowLevel = 6;
inline constexpr int kStressBrowLevel = 4;

// Raises in time order, never overlapping; empty unless settings.automatic.eyebrows. A phrase
// is the run of words up to a punctuation mark or the end. A question (?) raises the brows
// over its last word; an exclamation (!) over its sentence-stressed word; a statement (. or the
// end) over its stressed word one time in two (seeded). Turkish sentence stress falls on the
// word just before the verb, and the verb comes last: the stressed word is the phrase's
// second-last word (its only word if it has one). Phrases ending in a comma raise nothing.
std::vector<BrowRaise> auto_brow_raises(const Utterance& utterance, const LetterTimes& times,
                                        const AnimationDesc& settings);

// How far the raise is on at t: 0 before start and after end, 1 from peak to release, eased
// (cosine) between.
double brow_raise_weight(const BrowRaise& raise, Ticks t);

}  // namespace yuz
