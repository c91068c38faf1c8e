#pragma once
// Behaviour the face shows on its own ([animation.auto]), as its own pass over a timeline's
// inputs: blinks at pauses and at a natural rate where the script gives none, and small gaze
// shifts (saccades of a few degrees, every second or two, back to centre). Seeded and
// deterministic: the same script, times and seed give the same blinks and shifts. Explicit tags
// win: no automatic blink comes near a scripted one or while a lid is held closed, and the
// automatic gaze rests while the script turns the eyes (a GAZE tag away from centre).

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

}  // namespace yuz
