#include "timeline/timeline.h"

#include <algorithm>
#include <cmath>

#include "timeline/interpolation.h"

namespace yuz {

Timeline::Timeline(std::vector<PoseKey> keys, BlinkTracks blinks, const AnimationDesc& settings,
                   std::string timing_source, std::optional<CoarticulatedMouth> mouth,
                   AutoMotion automatic)
    : keys_(std::move(keys)),
      blinks_(std::move(blinks)),
      interpolation_(settings.interpolation),
      fps_(settings.fps),
      ticks_per_frame_(yuz::ticks_per_frame(settings.fps)),
      duration_(std::max(keys_.empty() ? 0 : keys_.back().time, blinks_.end())),
      timing_source_(std::move(timing_source)),
      mouth_(std::move(mouth)),
      auto_(std::move(automatic)) {}

namespace {

AutoMotion auto_motion(const Utterance& utterance, const Database& db,
                       const AnimationDesc& settings, const LetterTimes& times) {
    AutoMotion m;
    m.gaze = auto_gaze_shifts(times, settings);
    m.brows = auto_brow_raises(utterance, times, settings);
    for (const BrowRaise& r : m.brows)
        m.brow_poses.push_back(pose_at_level(db.overlay(LevelOverlay::Eyebrow), r.level));
    return m;
}

}  // namespace

std::size_t Timeline::next_key(Ticks t) const {
    auto it = std::upper_bound(keys_.begin(), keys_.end(), t,
                               [](Ticks v, const PoseKey& k) { return v < k.time; });
    return static_cast<std::size_t>(it - keys_.begin());
}

void Timeline::use_rest_tongue(const TongueShape& rest) {
    for (PoseKey& k : keys_)
        if (!k.pose.tongue) k.pose.tongue = rest;
    if (mouth_)
        for (ArticulationTarget& target : mouth_->targets)
            if (!target.posture.tongue) target.posture.tongue = rest;
}

FaceState Timeline::state_at(Ticks t) const {
    FaceState s;
    const std::size_t n = next_key(t);
    // The keys' faces: whole (thesis mode) or without their mouth (coarticulation adds it).
    auto face = [&](std::size_t k) -> const FaceState& {
        return mouth_ ? mouth_->faces_without_mouth[k] : keys_[k].pose;
    };
    if (keys_.empty()) {
        s = FaceState{};
    } else if (n == 0) {
        s = face(0);
    } else if (n == keys_.size()) {
        s = face(keys_.size() - 1);
    } else {
        const PoseKey& a = keys_[n - 1];
        const PoseKey& b = keys_[n];
        const double u = static_cast<double>(t - a.time) / static_cast<double>(b.time - a.time);
        s = lerp(face(n - 1), face(n), pose_fraction(interpolation_, u));
    }
    if (mouth_) {
        const Pose mouth = coarticulated_pose(mouth_->model, mouth_->targets, t);
        add_pose(s, mouth);
        s.tongue = mouth.tongue;
    }
    // The automatic gaze plays only while the script keeps the eyes at centre.
    if (!auto_.gaze.empty() && s.gaze_yaw_degrees == 0 && s.gaze_pitch_degrees == 0)
        auto_gaze_at(auto_.gaze, t, s.gaze_yaw_degrees, s.gaze_pitch_degrees);
    for (std::size_t k = 0; k < auto_.brows.size(); ++k)
        if (const double w = brow_raise_weight(auto_.brows[k], t); w > 0)
            add_pose(s, auto_.brow_poses[k], w);
    s.blink_left = blinks_.left.at(t);
    s.blink_right = blinks_.right.at(t);
    return s;
}

int Timeline::frame_count() const {
    return static_cast<int>((duration_ + ticks_per_frame_ - 1) / ticks_per_frame_) + 1;
}

FrameSample Timeline::frame(int index) const {
    FrameSample f;
    f.frame = index;
    f.time = frame_time(index);
    f.state = state_at(f.time);
    if (!keys_.empty()) {
        // the key at this time if there is one, else the next key
        std::size_t k = next_key(f.time);
        if (k > 0 && keys_[k - 1].time == f.time) --k;
        const PoseKey& key = keys_[std::min(k, keys_.size() - 1)];
        f.tags = key.tags;
        if (k < keys_.size() && key.kind == KeyKind::Letter) f.letter = key.letter;
    }
    for (const PoseKey& key : keys_) {
        if (key.kind != KeyKind::Letter) continue;
        const Ticks nearest = (key.time + ticks_per_frame_ / 2) / ticks_per_frame_;
        if (nearest == index) f.keyframe = true;
    }
    return f;
}

std::vector<FrameSample> Timeline::frames() const {
    std::vector<FrameSample> out;
    const int n = frame_count();
    out.reserve(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) out.push_back(frame(k));
    return out;
}

std::vector<LetterKey> Timeline::letter_keys() const {
    std::vector<LetterKey> out;
    for (const PoseKey& k : keys_)
        if (k.kind == KeyKind::Letter) out.push_back({*k.letter, k.time, k.loc});
    return out;
}

Timeline build_timeline(const Utterance& utterance, const Database& db,
                        const AnimationDesc& settings, const LetterTimes& times) {
    return Timeline(make_pose_keys(utterance, db, settings, times),
                    add_auto_blinks(schedule_blinks(utterance, times, settings), times, settings),
                    settings, times.source, std::nullopt,
                    auto_motion(utterance, db, settings, times));
}

Timeline build_timeline(const Utterance& utterance, const Database& db,
                        const AnimationDesc& settings, const LetterTimes& times,
                        const CoarticulationModel& model) {
    std::vector<PoseKey> keys = make_pose_keys(utterance, db, settings, times);
    CoarticulatedMouth mouth{model, articulation_targets(model, utterance, times, db), {}};
    mouth.faces_without_mouth.reserve(keys.size());
    for (const PoseKey& k : keys) mouth.faces_without_mouth.push_back(compose_face(Pose{}, k.tags, db));
    BlinkTracks blinks =
        add_auto_blinks(schedule_blinks(utterance, times, settings), times, settings);
    return Timeline(std::move(keys), std::move(blinks), settings, times.source, std::move(mouth),
                    auto_motion(utterance, db, settings, times));
}

}  // namespace yuz
