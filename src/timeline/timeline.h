#pragma once
// The animation timeline: keyframes of the face, inbetweens by the schedule of 7.6.2, blinks on
// their own tracks, all on integer time. state_at() gives the face at any tick (for frames and
// for motion-blur time steps inside a shutter); frame() describes one frame of the clip.

#include <optional>
#include <string>
#include <vector>

#include "core/ticks.h"
#include "database/database.h"
#include "script/utterance.h"
#include "state/face_state.h"
#include "timeline/animation_desc.h"
#include "timeline/blinks.h"
#include "timeline/letter_times.h"
#include "timeline/pose_keys.h"

namespace yuz {

struct FrameSample {
    int frame = 0;
    Ticks time = 0;
    std::optional<Letter> letter;  // the letter whose keyframe is current or next; none in a pause
    bool keyframe = false;         // a letter's keyframe falls on this frame (the nearest frame)
    TagState tags;                 // the tag state of the key that is current or next
    FaceState state;
};

struct LetterKey {
    Letter letter;
    Ticks time = 0;
    FileLoc loc;
};

class Timeline {
  public:
    Timeline(std::vector<PoseKey> keys, BlinkTracks blinks, const AnimationDesc& settings,
             std::string timing_source);

    // The face at any time (before 0: the first key; after the end: the last).
    FaceState state_at(Ticks t) const;

    int fps() const { return fps_; }
    Ticks ticks_per_frame() const { return ticks_per_frame_; }
    Ticks duration() const { return duration_; }  // the last key or the last blink, if later
    int frame_count() const;                      // frames 0.. cover [0, duration]
    Ticks frame_time(int frame) const { return frame * ticks_per_frame_; }
    FrameSample frame(int frame) const;
    std::vector<FrameSample> frames() const;

    const std::vector<PoseKey>& keys() const { return keys_; }
    std::vector<LetterKey> letter_keys() const;
    const BlinkTracks& blinks() const { return blinks_; }
    const std::string& timing_source() const { return timing_source_; }
    Interpolation interpolation() const { return interpolation_; }

  private:
    std::size_t next_key(Ticks t) const;  // the first key later than t (keys_.size() if none)

    std::vector<PoseKey> keys_;
    BlinkTracks blinks_;
    Interpolation interpolation_;
    int fps_;
    Ticks ticks_per_frame_;
    Ticks duration_;
    std::string timing_source_;
};

// The whole pass: letter times -> keys -> blinks -> timeline.
Timeline build_timeline(const Utterance& utterance, const Database& db,
                        const AnimationDesc& settings, const LetterTimes& times);

}  // namespace yuz
