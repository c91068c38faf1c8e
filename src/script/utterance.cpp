#include "script/utterance.h"

#include <fmt/core.h>

#include <algorithm>

namespace yuz {

namespace {

template <class... F>
struct Overloaded : F... {
    using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

int& level_slot(TagState& s, TagName name) {
    if (is_expression(name)) return s.expressions[static_cast<int>(name)];
    return s.overlays[name == TagName::Smile ? 0 : 1];
}

}  // namespace

void apply_level_tag(TagState& state, const LevelTag& tag, Diagnostics& diags) {
    const char* n = tag_name_str(tag.name);
    int& level = level_slot(state, tag.name);
    if (tag.begin) {
        if (level == 0 || !is_expression(tag.name)) {
            level = tag.amount;
            return;
        }
        const int raised = level + tag.amount;
        if (raised > kMaxLevel)
            diags.warning(tag.loc, fmt::format("{} is at {}; raising it by {} gives {}, clamped "
                                               "to {}",
                                               n, level, tag.amount, raised, kMaxLevel));
        level = std::min(raised, kMaxLevel);
        return;
    }
    if (level == 0) {
        diags.warning(tag.loc, fmt::format("\\e{{{} {}}}: {} is not on", n, tag.amount, n));
        return;
    }
    if (tag.amount == kRemoveLevel) {
        level = 0;
        return;
    }
    if (tag.amount > level)
        diags.warning(tag.loc, fmt::format("{} is at {}; lowering it by {} removes it", n, level,
                                           tag.amount));
    level = std::max(0, level - tag.amount);
}

std::size_t Utterance::letter_count() const {
    return static_cast<std::size_t>(std::count_if(
        segments.begin(), segments.end(), [](auto& s) { return s.kind == SegmentKind::Letter; }));
}

Utterance make_utterance(const ParsedScript& script, Diagnostics& diags) {
    Utterance u;
    TagState pending;    // every tag read so far
    TagState effective;  // as of the last letter
    bool seen_letter = false;
    // A run of pauses after a letter; it becomes a segment only if a letter follows.
    bool in_pause = false;
    Segment pause;
    std::vector<BlinkCommand> pause_blinks;

    for (const ScriptEvent& ev : script.events) {
        std::visit(Overloaded{
                       [&](const LetterEvent& e) {
                           if (in_pause) {
                               pause.state = effective;
                               u.segments.push_back(pause);
                               for (auto& b : pause_blinks) {
                                   b.before_segment = u.segments.size() - 1;
                                   u.blinks.push_back(b);
                               }
                               pause_blinks.clear();
                               in_pause = false;
                           }
                           effective = pending;
                           Segment s;
                           s.kind = SegmentKind::Letter;
                           s.letter = e.letter;
                           s.loc = e.loc;
                           s.state = effective;
                           u.segments.push_back(s);
                           seen_letter = true;
                       },
                       [&](const PauseEvent& e) {
                           if (!seen_letter) return;  // the lead-in
                           if (!in_pause) {
                               in_pause = true;
                               pause = Segment{};
                               pause.kind = SegmentKind::Pause;
                               pause.loc = e.loc;
                           }
                           if (e.punctuation) pause.marks.push_back(e.punctuation);
                       },
                       [&](const LevelTag& e) { apply_level_tag(pending, e, diags); },
                       [&](const GazeTag& e) {
                           pending.gaze_yaw_degrees = e.yaw_degrees;
                           pending.gaze_pitch_degrees = e.pitch_degrees;
                       },
                       [&](const EyeSizeTag& e) {
                           (e.pupil ? pending.pupil_diameter_mm : pending.iris_diameter_mm) =
                               e.diameter_mm;
                       },
                       [&](const BlinkTag& e) {
                           BlinkCommand b{e.eyes, e.close, u.segments.size(), e.loc};
                           if (in_pause)
                               pause_blinks.push_back(b);
                           else
                               u.blinks.push_back(b);
                       },
                   },
                   ev);
    }
    // A trailing run of pauses is the lead-out; its blinks start when the last letter ends.
    for (auto& b : pause_blinks) {
        b.before_segment = u.segments.size();
        u.blinks.push_back(b);
    }
    u.final_state = pending;
    if (in_pause) u.final_marks = pause.marks;
    return u;
}

}  // namespace yuz
