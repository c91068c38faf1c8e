// The example of the thesis's Results chapter, frame by frame.
#include <gtest/gtest.h>

#include "timeline/timeline.h"
#include "timeline/timeline_test_util.h"

namespace yuz {

using test::muscle;

namespace {
const char* kChapter8 =
    "\\b{BLINK 0 3}\\b{BLINK 0 2}\n"
    "\\b{HAPPINESS 3}merhaba nasIlIn ?\\e{HAPPINESS 1}\n"
    "\\b{BLINK 0 3}\\b{BLINK 0 2}\n"
    "\\b{EYEBROW 8}yeni araban nasIl\\e{EYEBROW -1}?\n"
    "\\b{BLINK 0 3}\\b{BLINK 0 2}\n";
}  // namespace

class Chapter8 : public ::testing::Test {
  protected:
    AnimationDesc a;
    Utterance u = test::utterance_of(kChapter8, ScriptEncoding::Ascii);
    LetterTimes times = fixed_rate_letter_times(u, a);
    Timeline t = build_timeline(u, test::shipped_database(), a, times);
};

TEST_F(Chapter8, OneKeyframePerLetterAtTheFixedRate) {
    const auto keys = t.letter_keys();
    std::string spoken;
    for (const auto& k : keys) spoken += letter_utf8(k.letter);
    EXPECT_EQ(spoken, "merhabanasılınyeniarabannasıl");
    ASSERT_EQ(keys.size(), 29u);
    EXPECT_EQ(keys[0].time, ticks_from_ms(200));
    EXPECT_EQ(keys[6].time, ticks_from_ms(200 + 6 * 120));
    // "merhaba nasılın": a word pause (hold 240 ms plus a letter each side)
    EXPECT_EQ(keys[7].time - keys[6].time, ticks_from_ms(120 + 240 + 120));
    // "nasılın ?" then "yeni": a punctuation pause of 400 ms
    EXPECT_EQ(keys[14].time - keys[13].time, ticks_from_ms(120 + 400 + 120));
    for (const auto& k : keys) EXPECT_EQ(k.time % t.ticks_per_frame(), 0);  // on frames at 25 fps
}

TEST_F(Chapter8, ExpressionLevelsFollowTheTags) {
    const auto keys = t.keys();
    auto at_letter = [&](int n) {
        int seen = 0;
        for (const auto& k : keys)
            if (k.kind == KeyKind::Letter && seen++ == n) return k;
        return keys.front();
    };
    // merhaba: HAPPINESS 3; yeni: HAPPINESS 3 - 1 = 2 and EYEBROW 8
    EXPECT_EQ(at_letter(0).tags.level(Expression::Happiness), 3);
    EXPECT_EQ(at_letter(13).tags.level(Expression::Happiness), 3);
    EXPECT_EQ(at_letter(14).tags.level(Expression::Happiness), 2);
    EXPECT_EQ(at_letter(14).tags.level(LevelOverlay::Eyebrow), 8);
    EXPECT_EQ(at_letter(28).tags.level(LevelOverlay::Eyebrow), 8);
    EXPECT_EQ(keys.back().tags.level(LevelOverlay::Eyebrow), 0);  // removed before the '?'
    // HAPPINESS 3 on 'm' (b m p has no Zygomatic Major): 0.5 + 0.5 * 3/10
    EXPECT_NEAR(muscle(at_letter(0).pose, "L_Zygomatic_Major"), 0.65, 1e-12);
    EXPECT_NEAR(muscle(at_letter(14).pose, "L_Zygomatic_Major"), 0.60, 1e-12);
    EXPECT_GT(muscle(at_letter(14).pose, "L_Frontalis_Inner"), 0.5);
    EXPECT_EQ(muscle(at_letter(13).pose, "L_Frontalis_Inner"), 0);
}

TEST_F(Chapter8, ThreeFullBlinks) {
    // a blink closes both lids fully and opens them again, at the start, in the pause after
    // the question and after the last letter
    const Ticks close = ticks_from_seconds(a.blink_close_duration);
    const Ticks open = ticks_from_seconds(a.blink_open_duration);
    const auto keys = t.letter_keys();
    const Ticks starts[] = {0, keys[13].time + ticks_from_seconds(a.letter_duration),
                            keys[28].time + ticks_from_seconds(a.letter_duration)};
    for (Ticks s : starts) {
        EXPECT_NEAR(t.state_at(s + close).blink_left, 1, 1e-12);
        EXPECT_NEAR(t.state_at(s + close).blink_right, 1, 1e-12);
        EXPECT_EQ(t.state_at(s + close + open).blink_left, 0);
    }
    // between blinks the eyes are open
    EXPECT_EQ(t.state_at(keys[5].time).blink_left, 0);
    // the clip lasts until the last blink is over
    EXPECT_EQ(t.duration(), starts[2] + close + open);
}

TEST_F(Chapter8, FramesNameTheirLetters) {
    const auto frames = t.frames();
    EXPECT_FALSE(frames[0].keyframe);
    EXPECT_FALSE(frames[0].letter);          // the neutral start key
    EXPECT_EQ(frames[1].letter, Letter::m);  // the next keyframe is 'm'
    EXPECT_TRUE(frames[5].keyframe);         // 200 ms
    EXPECT_EQ(frames[5].letter, Letter::m);
    int keyframes = 0;
    for (const auto& f : frames) keyframes += f.keyframe;
    EXPECT_EQ(keyframes, 29);
    // in the word pause after "merhaba" (a at 920 ms, hold 1040..1280 ms) there is no letter
    EXPECT_FALSE(frames[1100 / 40].letter);
}

}  // namespace yuz
