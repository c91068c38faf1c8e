#pragma once
// Animation settings of a scene ([animation] in scenes/README.md). They live with the timeline,
// which is what reads them; scene/scene_desc.h includes this header.

#include <string>

#include "core/file_loc.h"

namespace yuz {

// The inbetween schedules of 7.6.2: cosine ("acceleration", the thesis's default), sine
// ("deceleration"), linear.
enum class Interpolation { Cosine, Sine, Linear };

// What the mouth does during a pause: hold the letter before it, or relax to rest.
enum class PauseBehaviour { Hold, Relax };

struct AnimationDesc {
    int fps = 25;
    double letter_duration = 0.12;  // seconds from one letter keyframe to the next
    double pause_duration = 0.24;   // seconds a word boundary or punctuation holds
    double lead_in = 0.2;           // seconds of neutral face before the first letter
    double lead_out = 0.4;          // seconds after the last letter
    Interpolation interpolation = Interpolation::Cosine;
    PauseBehaviour pause = PauseBehaviour::Relax;
    std::string coarticulation = "none";  // "none" (thesis) or a model name (speech issue)
    std::string timing = "fixed";         // "fixed" (thesis) or "espeak" / a timing file
    // Seconds a pause holds when its run holds a punctuation mark (! , . ?); pause_duration is
    // then for word boundaries only.
    double punctuation_pause_duration = 0.4;
    // Seconds an eyelid takes to close and to open (a blink closes fast and opens slower).
    double blink_close_duration = 0.12;
    double blink_open_duration = 0.2;
    // Where `timing` and `coarticulation` were set, for messages from the stages that use them.
    FileLoc timing_loc, coarticulation_loc;
};

}  // namespace yuz
