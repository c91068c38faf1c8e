#pragma once
// What is said, and what the tags have set at each letter: the pass from parsed events to the
// segments the timeline times. Runs of white space and punctuation between letters become one
// pause; those before the first or after the last letter are the lead-in and lead-out. A tag
// takes effect at the next letter (7.5), so a pause shows the state of the letter before it.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "script/script_events.h"

namespace yuz {

// Everything the tags control, except blinks (which are timed events, see BlinkCommand).
struct TagState {
    std::array<int, kExpressionCount> expressions{};  // level 1..10, 0 = off
    std::array<int, kLevelOverlayCount> overlays{};   // SMILE, EYEBROW: level 1..10, 0 = off
    double gaze_yaw_degrees = 0;
    double gaze_pitch_degrees = 0;
    std::optional<double> pupil_diameter_mm;  // empty: the head's rest size
    std::optional<double> iris_diameter_mm;
    bool operator==(const TagState&) const = default;

    int level(Expression e) const { return expressions[static_cast<int>(e)]; }
    int level(LevelOverlay o) const { return overlays[static_cast<int>(o)]; }
};

// The level arithmetic of 7.1.2 on one tag. Expressions: \b starts at n or, if on, raises by n
// (clamped to 10 with a warning); \e lowers by n (reaching 0 or below removes it; below 0 warns)
// and -1 removes; \e of an expression that is off warns. SMILE and EYEBROW: \b sets the level
// (overlays are set, not accumulated, 7.1.2), \e lowers or removes like an expression.
void apply_level_tag(TagState& state, const LevelTag& tag, Diagnostics& diags);

enum class SegmentKind { Letter, Pause };

struct Segment {
    SegmentKind kind = SegmentKind::Letter;
    Letter letter = Letter::a;  // Letter segments
    std::string marks;          // Pause segments: the run's punctuation marks ("" if none)
    bool punctuation() const { return !marks.empty(); }
    FileLoc loc;
    TagState state;  // in effect at this segment
};

// A BLINK tag: it starts when segment `before_segment` starts (a pause: its start; a letter:
// its keyframe). 0 means before the first letter: it starts with the clip. segments.size()
// means after the last letter: it starts when the last letter ends.
struct BlinkCommand {
    BlinkEyes eyes = BlinkEyes::Both;
    bool close = true;
    std::size_t before_segment = 0;
    FileLoc loc;
};

struct Utterance {
    std::vector<Segment> segments;
    TagState final_state;              // after every tag: in effect at the lead-out
    std::string final_marks;           // punctuation after the last letter (the lead-out's)
    std::vector<BlinkCommand> blinks;  // in script order

    std::size_t letter_count() const;
};

Utterance make_utterance(const ParsedScript& script, Diagnostics& diags);

}  // namespace yuz
