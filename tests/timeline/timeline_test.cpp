#include "timeline/timeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "timeline/interpolation.h"
#include "timeline/timeline_test_util.h"

namespace yuz {

using test::muscle;

namespace {
Timeline timeline_of(std::string_view text, const AnimationDesc& a = {}) {
    const auto u = test::utterance_of(text);
    return build_timeline(u, test::shipped_database(), a, fixed_rate_letter_times(u, a));
}
const PoseKey& letter_key(const Timeline& t, std::size_t n) {
    std::size_t seen = 0;
    for (const auto& k : t.keys())
        if (k.kind == KeyKind::Letter && seen++ == n) return k;
    throw std::out_of_range("letter key");
}
}  // namespace

TEST(Timeline, KeyframesShowTheirLetterPostures) {
    const auto t = timeline_of("ab");
    const auto& db = test::shipped_database();
    const PoseKey& a = letter_key(t, 0);
    EXPECT_EQ(a.time, ticks_from_ms(200));
    EXPECT_EQ(t.state_at(a.time).jaw_degrees, db.posture(VisualClass::A).jaw_degrees);
    const PoseKey& b = letter_key(t, 1);
    EXPECT_EQ(muscle(t.state_at(b.time), "Orbicularis_Oris_Upper"),
              db.posture(VisualClass::BMP).muscles.at("Orbicularis_Oris_Upper"));
    // neutral at the start, at rest at the end
    EXPECT_EQ(t.state_at(0).jaw_degrees, 0);
    EXPECT_EQ(t.state_at(t.duration()).jaw_degrees, 0);
    EXPECT_TRUE(t.state_at(t.duration()).muscles.empty() ||
                muscle(t.state_at(t.duration()), "Orbicularis_Oris_Upper") == 0);
}

TEST(Timeline, InbetweensFollowTheCosineScheduleAtUniformFrames) {
    AnimationDesc a;
    a.fps = 50;  // 20 ms frames: five frames from a (200 ms) to b (320 ms) ... six intervals
    const auto t = timeline_of("ab", a);
    const PoseKey& ka = letter_key(t, 0);
    const PoseKey& kb = letter_key(t, 1);
    const double ja = ka.pose.jaw_degrees, jb = kb.pose.jaw_degrees;
    for (int f = 10; f <= 16; ++f) {
        const Ticks time = t.frame_time(f);
        const double u = static_cast<double>(time - ka.time) / (kb.time - ka.time);
        const double pose = 2 / std::numbers::pi * std::acos(1 - u);
        EXPECT_NEAR(t.frame(f).state.jaw_degrees, ja + (jb - ja) * pose, 1e-9) << f;
    }
}

TEST(Timeline, SineAndLinearSchedules) {
    for (Interpolation s : {Interpolation::Sine, Interpolation::Linear}) {
        AnimationDesc a;
        a.interpolation = s;
        const auto t = timeline_of("ab", a);
        const PoseKey& ka = letter_key(t, 0);
        const PoseKey& kb = letter_key(t, 1);
        const Ticks mid = ka.time + (kb.time - ka.time) / 4;
        const double want =
            s == Interpolation::Sine ? 2 / std::numbers::pi * std::asin(0.25) : 0.25;
        EXPECT_NEAR(t.state_at(mid).jaw_degrees,
                    ka.pose.jaw_degrees + (kb.pose.jaw_degrees - ka.pose.jaw_degrees) * want, 1e-9);
    }
}

TEST(Timeline, StateAtAnyTickIsContinuousForMotionBlur) {
    const auto t = timeline_of("merhaba");
    double prev = t.state_at(0).jaw_degrees;
    const Ticks step = ticks_from_ms(1);
    double worst = 0;
    for (Ticks x = step; x < t.duration(); x += step) {
        const double j = t.state_at(x).jaw_degrees;
        worst = std::max(worst, std::abs(j - prev));
        prev = j;
    }
    EXPECT_LT(worst, 1.0);  // degrees per millisecond: no jumps
}

TEST(Timeline, GgHoldsTheVowelBeforeIt) {
    const auto t = timeline_of("dağ");
    EXPECT_EQ(letter_key(t, 2).letter, Letter::gg);
    EXPECT_EQ(letter_key(t, 2).pose, letter_key(t, 1).pose);
}

TEST(Timeline, PausesRelaxOrHold) {
    AnimationDesc relax;
    const auto r = timeline_of("a a", relax);
    AnimationDesc hold;
    hold.pause = PauseBehaviour::Hold;
    const auto h = timeline_of("a a", hold);
    const Ticks middle = ticks_from_ms(200 + 120 + 120);  // inside the 240 ms hold
    EXPECT_EQ(r.state_at(middle).jaw_degrees, 0);
    EXPECT_EQ(h.state_at(middle).jaw_degrees,
              test::shipped_database().posture(VisualClass::A).jaw_degrees);
    EXPECT_FALSE(r.frame(static_cast<int>(middle / r.ticks_per_frame())).letter);
}

TEST(Timeline, ExpressionsAddToThePostureAtTheirLevel) {
    const auto t = timeline_of("\\b{HAPPINESS 3}b\\b{HAPPINESS 4}b\\e{HAPPINESS -1}b");
    EXPECT_NEAR(muscle(letter_key(t, 0).pose, "L_Zygomatic_Major"), 0.65, 1e-12);
    EXPECT_NEAR(muscle(letter_key(t, 1).pose, "L_Zygomatic_Major"), 0.85, 1e-12);
    EXPECT_NEAR(muscle(letter_key(t, 2).pose, "L_Zygomatic_Major"), 0.0, 1e-12);
    EXPECT_NEAR(letter_key(t, 1).pose.jaw_degrees, 1.4, 1e-12);  // b's 0 + 2 * 7/10
}

TEST(Timeline, OverlaysDriveEyes) {
    const auto t = timeline_of("\\b{EYEGAZE 20 -10}\\b{PUPILSIZE 6}\\b{IRISSIZE 12}a");
    const FaceState s = letter_key(t, 0).pose;
    EXPECT_EQ(s.gaze_yaw_degrees, 20);
    EXPECT_EQ(s.gaze_pitch_degrees, -10);
    EXPECT_EQ(s.pupil_diameter_mm, 6.0);
    EXPECT_EQ(s.iris_diameter_mm, 12.0);
}

TEST(Timeline, AFullBlinkClosesThenOpens) {
    AnimationDesc a;
    const auto t = timeline_of("ab\\b{BLINK 0 3}\\b{BLINK 0 2} cd", a);
    const Ticks start = letter_key(t, 1).time + ticks_from_seconds(a.letter_duration);
    const Ticks closed = start + ticks_from_seconds(a.blink_close_duration);
    const Ticks open = closed + ticks_from_seconds(a.blink_open_duration);
    EXPECT_EQ(t.state_at(start).blink_left, 0);
    EXPECT_NEAR(t.state_at(closed).blink_left, 1, 1e-12);
    EXPECT_NEAR(t.state_at(closed).blink_right, 1, 1e-12);
    EXPECT_NEAR(t.state_at(closed + ticks_from_seconds(a.blink_open_duration) / 2).blink_left, 0.5,
                1e-9);
    EXPECT_EQ(t.state_at(open).blink_left, 0);
}

TEST(Timeline, OneEyeClosedForAWord) {
    // 7.1.2: say "merhaba" with the left eye closed
    const auto t = timeline_of("\\b{BLINK 1 1}merhaba\\b{BLINK 1 0} nasılsın");
    const Ticks mid = letter_key(t, 4).time;
    EXPECT_NEAR(t.state_at(mid).blink_left, 1, 1e-12);
    EXPECT_EQ(t.state_at(mid).blink_right, 0);
    EXPECT_EQ(t.state_at(t.duration()).blink_left, 0);
}

TEST(Timeline, TakesLetterTimesFromAnySource) {
    const auto u = test::utterance_of("ab");
    AnimationDesc a;
    LetterTimes times{
        {{ticks_from_ms(310), ticks_from_ms(90)}, {ticks_from_ms(455), ticks_from_ms(70)}},
        ticks_from_ms(900),
        "audio"};
    const auto t = build_timeline(u, test::shipped_database(), a, times);
    EXPECT_EQ(t.timing_source(), "audio");
    ASSERT_EQ(t.letter_keys().size(), 2u);
    EXPECT_EQ(t.letter_keys()[0].time, ticks_from_ms(310));
    EXPECT_EQ(t.letter_keys()[1].time, ticks_from_ms(455));
    EXPECT_EQ(t.duration(), ticks_from_ms(900));
    // the nearest frames (25 fps: 40 ms) are marked as keyframes: 310 -> 8, 455 -> 11
    EXPECT_TRUE(t.frame(8).keyframe);
    EXPECT_TRUE(t.frame(11).keyframe);
    EXPECT_FALSE(t.frame(9).keyframe);
}

TEST(Timeline, DeterministicAndFramesCoverTheClip) {
    const auto a = timeline_of("merhaba \\b{BLINK 0 3}dünya");
    const auto b = timeline_of("merhaba \\b{BLINK 0 3}dünya");
    ASSERT_EQ(a.frame_count(), b.frame_count());
    for (int f = 0; f < a.frame_count(); ++f) EXPECT_EQ(a.frame(f).state, b.frame(f).state);
    EXPECT_GE(a.frame_time(a.frame_count() - 1), a.duration());
    EXPECT_LT(a.frame_time(a.frame_count() - 2), a.duration());
}

}  // namespace yuz
