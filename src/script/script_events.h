#pragma once
// A parsed script: letters, pauses and checked tags in the order they appear, each with its
// place in the source. Level arithmetic and timing happen later (utterance.h, timeline).

#include <variant>
#include <vector>

#include "core/file_loc.h"
#include "script/letters.h"
#include "script/tags.h"

namespace yuz {

struct LetterEvent {
    Letter letter;
    FileLoc loc;
};

// White space (punctuation = 0) or one of ! , . ?
struct PauseEvent {
    char punctuation = 0;
    FileLoc loc;
};

// \b{NAME n} or \e{NAME n} for an expression, SMILE or EYEBROW. amount is 1..10, or -1 (remove,
// only with \e).
struct LevelTag {
    TagName name;
    bool begin = true;
    int amount = 1;
    FileLoc loc;
};

// \b{EYEGAZE p1 p2}: degrees; positive yaw looks to the face's own left, positive pitch up.
struct GazeTag {
    double yaw_degrees = 0;
    double pitch_degrees = 0;
    FileLoc loc;
};

// \b{PUPILSIZE p1} / \b{IRISSIZE p1}: a diameter in millimetres.
struct EyeSizeTag {
    bool pupil = true;
    double diameter_mm = 0;
    FileLoc loc;
};

enum class BlinkEyes { Right, Left, Both };

// \b{BLINK p1 p2}: p1 0 = right eye, 1 = left eye; p2 0 open, 1 close, 2 open both, 3 close both.
struct BlinkTag {
    BlinkEyes eyes = BlinkEyes::Both;
    bool close = true;
    FileLoc loc;
};

using ScriptEvent = std::variant<LetterEvent, PauseEvent, LevelTag, GazeTag, EyeSizeTag, BlinkTag>;

struct ParsedScript {
    std::vector<ScriptEvent> events;
};

}  // namespace yuz
