#include "timeline/pose_keys.h"

#include <algorithm>

namespace yuz {

FaceState compose_face(const Pose& mouth, const TagState& tags, const Database& db) {
    FaceState s;
    add_pose(s, mouth);
    s.tongue = mouth.tongue;
    for (Expression e : all_expressions())
        if (const int level = tags.level(e); level > 0)
            add_pose(s, pose_at_level(db.expression(e), level));
    for (LevelOverlay o : {LevelOverlay::Smile, LevelOverlay::Eyebrow})
        if (const int level = tags.level(o); level > 0)
            add_pose(s, pose_at_level(db.overlay(o), level));
    s.gaze_yaw_degrees = tags.gaze_yaw_degrees;
    s.gaze_pitch_degrees = tags.gaze_pitch_degrees;
    s.pupil_diameter_mm = tags.pupil_diameter_mm;
    s.iris_diameter_mm = tags.iris_diameter_mm;
    return s;
}

Ticks segment_start(const Utterance& utterance, const LetterTimes& times, std::size_t index) {
    if (index == 0) return 0;
    std::size_t letter = 0;  // letters before `index`
    for (std::size_t k = 0; k < index && k < utterance.segments.size(); ++k)
        letter += utterance.segments[k].kind == SegmentKind::Letter;
    if (index < utterance.segments.size() && utterance.segments[index].kind == SegmentKind::Letter)
        return times.letters[letter].start;
    return letter == 0 ? 0 : times.letters[letter - 1].end();
}

std::vector<PoseKey> make_pose_keys(const Utterance& utterance, const Database& db,
                                    const AnimationDesc& settings, const LetterTimes& times) {
    check_letter_times(utterance, times);
    const Ticks approach = ticks_from_seconds(settings.letter_duration);
    std::vector<PoseKey> keys;
    const Pose rest;
    keys.push_back({KeyKind::Start, 0, compose_face(rest, TagState{}, db), TagState{}, {}, {}});

    Pose held = rest;  // the posture of the last letter (ğ and held pauses keep it)
    std::size_t letter = 0;
    const auto& segs = utterance.segments;
    for (std::size_t k = 0; k < segs.size(); ++k) {
        const Segment& s = segs[k];
        if (s.kind == SegmentKind::Letter) {
            if (auto cls = visual_class(s.letter)) held = db.posture(*cls);
            const LetterSpan& span = times.letters[letter++];
            keys.push_back({KeyKind::Letter, span.start, compose_face(held, s.state, db), s.state,
                            s.letter, s.loc});
            continue;
        }
        // A pause between letters `letter - 1` and `letter`: from the end of one to a letter's
        // approach before the next. Without silence between them there is no pause to show.
        const Ticks p0 = times.letters[letter - 1].end();
        const Ticks next = times.letters[letter].start;
        if (p0 >= next) continue;
        const Ticks p1 = std::max(p0, next - approach);
        const Pose& mouth = settings.pause == PauseBehaviour::Hold ? held : rest;
        const FaceState face = compose_face(mouth, s.state, db);
        keys.push_back({KeyKind::Pause, p0, face, s.state, {}, s.loc});
        if (p1 > p0) keys.push_back({KeyKind::Pause, p1, face, s.state, {}, s.loc});
        if (settings.pause == PauseBehaviour::Relax) held = rest;
    }
    Ticks end = times.end;
    if (!times.letters.empty()) end = std::max(end, times.letters.back().end());
    end = std::max(end, keys.back().time);
    keys.push_back({KeyKind::End,
                    end,
                    compose_face(rest, utterance.final_state, db),
                    utterance.final_state,
                    {},
                    {}});
    return keys;
}

}  // namespace yuz
