#pragma once
// Keyframes of the face (7.6.1): one per letter, its posture plus the expressions and overlays
// in effect there; a pause's two keys (its start and end) hold the letter before it or the rest
// mouth; a neutral key at time 0 and a rest key at the end. Blinks are timed separately.

#include <optional>
#include <vector>

#include "core/file_loc.h"
#include "core/ticks.h"
#include "database/database.h"
#include "script/utterance.h"
#include "state/face_state.h"
#include "timeline/animation_desc.h"
#include "timeline/letter_times.h"

namespace yuz {

enum class KeyKind { Start, Letter, Pause, End };

struct PoseKey {
    KeyKind kind = KeyKind::Letter;
    Ticks time = 0;
    FaceState pose;                // without blinks
    TagState tags;                 // the tag state this key shows
    std::optional<Letter> letter;  // Letter keys
    FileLoc loc;                   // Letter keys: where the letter is written
};

// The face a tag state and a mouth posture make: posture + every expression at its level +
// SMILE and EYEBROW at theirs; gaze and eye sizes from the tags.
FaceState compose_face(const Pose& mouth, const TagState& tags, const Database& db);

// Keys in time order (times never decrease). `times` must fit the utterance.
std::vector<PoseKey> make_pose_keys(const Utterance& utterance, const Database& db,
                                    const AnimationDesc& settings, const LetterTimes& times);

// When segment `index` of the utterance starts (a pause: when the letter before it ends);
// 0 before the first letter, the last letter's end after the last.
Ticks segment_start(const Utterance& utterance, const LetterTimes& times, std::size_t index);

}  // namespace yuz
