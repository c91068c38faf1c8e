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
#include "timeline/auto_behaviour.h"
#include "timeline/blinks.h"
#include "timeline/coarticulation.h"
#include "timeline/letter_times.h"
#include "timeline/pose_keys.h"

namespace yuz {

// Frames as users see them (file names, --frame, `yuz timeline`) are numbered from 1, as
// compositors expect of image sequences: clip frame n is Timeline::frame(n - kFirstClipFrame).
inline constexpr int kFirstClipFrame = 1;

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

// The mouth by coarticulation (timeline/coarticulation.h) instead of by interpolating the letter
// keys: the model and its targets, and each key's face without a mouth (its expressions,
// overlays and eyes), which are interpolated between keys as usual and the mouth added to.
struct CoarticulatedMouth {
    CoarticulationModel model;
    std::vector<ArticulationTarget> targets;
    std::vector<FaceState> faces_without_mouth;  // one per key
};

// What the face does on its own besides blinking (timeline/auto_behaviour.h): gaze shifts and
// eyebrow raises, each raise with the EYEBROW pose at its level.
struct AutoMotion {
    std::vector<GazeShift> gaze;
    std::vector<BrowRaise> brows;
    std::vector<Pose> brow_poses;  // one per raise
};

class Timeline {
  public:
    Timeline(std::vector<PoseKey> keys, BlinkTracks blinks, const AnimationDesc& settings,
             std::string timing_source, std::optional<CoarticulatedMouth> mouth = std::nullopt,
             AutoMotion automatic = {});

    // Letters and pauses with no tongue of their own take `rest`, the tongue of the head they
    // are said on, so the tongue moves to it and from it as the lips and jaw do. Without it a
    // neighbour's tongue carries over whole: d's raised tip stays up into a b while the jaw
    // closes, and passes through the upper teeth. (The timeline is built from the script
    // before the head is known; whoever has both calls this once.)
    void use_rest_tongue(const TongueShape& rest);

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
    bool coarticulated() const { return mouth_.has_value(); }
    const std::vector<GazeShift>& auto_gaze() const { return auto_.gaze; }
    const std::vector<BrowRaise>& auto_brows() const { return auto_.brows; }

  private:
    std::size_t next_key(Ticks t) const;  // the first key later than t (keys_.size() if none)

    std::vector<PoseKey> keys_;
    BlinkTracks blinks_;
    Interpolation interpolation_;
    int fps_;
    Ticks ticks_per_frame_;
    Ticks duration_;
    std::string timing_source_;
    std::optional<CoarticulatedMouth> mouth_;
    AutoMotion auto_;
};

// The whole pass: letter times -> keys -> blinks (the script's, then automatic ones),
// automatic gaze and eyebrow raises -> timeline.
Timeline build_timeline(const Utterance& utterance, const Database& db,
                        const AnimationDesc& settings, const LetterTimes& times);

// The same with the mouth from a coarticulation model (the keys keep the letters' postures, for
// reports; the frames' mouth comes from the model at each tick).
Timeline build_timeline(const Utterance& utterance, const Database& db,
                        const AnimationDesc& settings, const LetterTimes& times,
                        const CoarticulationModel& model);

}  // namespace yuz
