#pragma once
// Animation settings of a scene ([animation] in scenes/README.md). They live with the timeline,
// which is what reads them; scene/scene_desc.h includes this header.

#include <cstdint>
#include <filesystem>
#include <string>

#include "core/file_loc.h"

namespace yuz {

// The inbetween schedules of 7.6.2: cosine ("acceleration", the thesis's default), sine
// ("deceleration"), linear.
enum class Interpolation { Cosine, Sine, Linear };

// What the mouth does during a pause: hold the letter before it, or relax to rest.
enum class PauseBehaviour { Hold, Relax };

// Behaviour the face shows on its own ([animation.auto]): blinks at pauses and at a natural
// rate, small gaze shifts, eyebrow raises on questions and stressed words. Seeded, so a clip is
// the same every time; explicit tags in the script always win.
struct AutoBehaviour {
    bool blinks = false;
    bool gaze = false;
    bool eyebrows = false;
    std::uint64_t seed = 0;
    bool any() const { return blinks || gaze || eyebrows; }
};

struct AnimationDesc {
    int fps = 25;
    double letter_duration = 0.12;  // seconds from one letter keyframe to the next
    double pause_duration = 0.24;   // seconds a word boundary or punctuation holds
    double lead_in = 0.2;           // seconds of neutral face before the first letter
    double lead_out = 0.4;          // seconds after the last letter
    Interpolation interpolation = Interpolation::Cosine;
    PauseBehaviour pause = PauseBehaviour::Relax;
    std::string coarticulation = "none";  // "none" (thesis) or "cohen-massaro"
    std::string timing = "fixed";         // "fixed" (thesis), "espeak" or "file"
    std::filesystem::path timing_file;    // timing = "file": a Praat TextGrid or Audacity labels
    std::filesystem::path audio;          // timing = "file": the recording the file times
    std::string voice = "tr";             // timing = "espeak": the espeak-ng voice
    double picture_lead_ms = 40;  // the mouth leads the sound (speech/lip_sync.h: BT.1359)
    AutoBehaviour automatic;      // [animation.auto]
    // Seconds a pause holds when its run holds a punctuation mark (! , . ?); pause_duration is
    // then for word boundaries only.
    double punctuation_pause_duration = 0.4;
    // Seconds an eyelid takes to close and to open (a blink closes fast and opens slower).
    double blink_close_duration = 0.12;
    double blink_open_duration = 0.2;
    // Where `timing` and `coarticulation` were set, for messages from the stages that use them.
    FileLoc timing_loc, coarticulation_loc, timing_file_loc, audio_loc, voice_loc,
        picture_lead_loc;
};

}  // namespace yuz
