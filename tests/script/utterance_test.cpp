#include "script/utterance.h"

#include <gtest/gtest.h>

#include "script/parser.h"
#include "script/script_test_util.h"

namespace yuz {

namespace {
Utterance utter(std::string_view text, Diagnostics& d, ScriptEncoding enc = ScriptEncoding::Utf8) {
    return make_utterance(parse_script(text, {"s.txt", 1, 1}, enc, d), d);
}
std::string shape(const Utterance& u) {
    std::string s;
    for (const auto& seg : u.segments)
        s += seg.kind == SegmentKind::Letter ? letter_utf8(seg.letter)
                                             : std::string(seg.punctuation() ? "|" : "_");
    return s;
}
}  // namespace

TEST(Utterance, RunsOfPausesMergeAndEdgesAreDropped) {
    Diagnostics d;
    const auto u = utter("  ab  c , d.\n", d);
    EXPECT_EQ(shape(u), "ab_c|d");
    EXPECT_EQ(u.letter_count(), 4u);
}

TEST(Utterance, ATagTakesEffectAtTheNextLetter) {
    Diagnostics d;
    const auto u = utter("ab \\b{HAPPINESS 3}c\\e{HAPPINESS -1} d", d);
    ASSERT_EQ(shape(u), "ab_c_d");
    EXPECT_EQ(u.segments[1].state.level(Expression::Happiness), 0);
    EXPECT_EQ(u.segments[2].state.level(Expression::Happiness), 0);  // the pause before 'c'
    EXPECT_EQ(u.segments[3].state.level(Expression::Happiness), 3);  // 'c'
    EXPECT_EQ(u.segments[4].state.level(Expression::Happiness), 3);  // the pause after 'c'
    EXPECT_EQ(u.segments[5].state.level(Expression::Happiness), 0);  // 'd'
}

TEST(Utterance, OverlaysSetTheirState) {
    Diagnostics d;
    const auto u = utter("\\b{EYEGAZE 10 -5}\\b{PUPILSIZE 6}\\b{IRISSIZE 12}\\b{SMILE 4}a", d);
    ASSERT_EQ(u.segments.size(), 1u);
    const auto& s = u.segments[0].state;
    EXPECT_EQ(s.gaze_yaw_degrees, 10);
    EXPECT_EQ(s.gaze_pitch_degrees, -5);
    EXPECT_EQ(s.pupil_diameter_mm, 6.0);
    EXPECT_EQ(s.iris_diameter_mm, 12.0);
    EXPECT_EQ(s.level(LevelOverlay::Smile), 4);
}

TEST(Utterance, TagsAfterTheLastLetterReachTheFinalState) {
    Diagnostics d;
    const auto u = utter("\\b{EYEBROW 8}ab\\e{EYEBROW -1}?", d);
    EXPECT_EQ(u.segments.back().state.level(LevelOverlay::Eyebrow), 8);
    EXPECT_EQ(u.final_state.level(LevelOverlay::Eyebrow), 0);
}

TEST(Utterance, BlinksArePlacedAtTheirSegments) {
    Diagnostics d;
    const auto u = utter(
        "\\b{BLINK 0 3}\\b{BLINK 0 2}\nab ?\\b{BLINK 0 3}\\b{BLINK 0 2} c\\b{BLINK 1 1}d?\n"
        "\\b{BLINK 0 3}",
        d);
    ASSERT_EQ(shape(u), "ab|cd");
    ASSERT_EQ(u.blinks.size(), 6u);
    EXPECT_EQ(u.blinks[0].before_segment, 0u);  // before the first letter: with the clip
    EXPECT_EQ(u.blinks[1].before_segment, 0u);
    EXPECT_EQ(u.blinks[2].before_segment, 2u);  // inside the pause: at the pause
    EXPECT_EQ(u.blinks[3].before_segment, 2u);
    EXPECT_EQ(u.blinks[4].before_segment, 4u);  // between c and d: at d
    EXPECT_EQ(u.blinks[4].eyes, BlinkEyes::Left);
    EXPECT_EQ(u.blinks[5].before_segment, 5u);  // after the last letter
}

TEST(Utterance, TheChapter8Example) {
    Diagnostics d;
    const auto u = utter(
        "\\b{BLINK 0 3}\\b{BLINK 0 2}\n\\b{HAPPINESS 3}merhaba nasIlIn ?\\e{HAPPINESS 1}\n"
        "\\b{BLINK 0 3}\\b{BLINK 0 2}\n\\b{EYEBROW 8}yeni araban nasIl\\e{EYEBROW -1}?\n"
        "\\b{BLINK 0 3}\\b{BLINK 0 2}\n",
        d, ScriptEncoding::Ascii);
    EXPECT_TRUE(d.items().empty()) << test::joined(d);
    EXPECT_EQ(shape(u), "merhaba_nasılın|yeni_araban_nasıl");
    EXPECT_EQ(u.letter_count(), 29u);
    EXPECT_EQ(u.segments[0].state.level(Expression::Happiness), 3);
    const auto& y = u.segments[16];  // 'y' of yeni
    EXPECT_EQ(letter_utf8(y.letter), "y");
    EXPECT_EQ(y.state.level(Expression::Happiness), 2);
    EXPECT_EQ(y.state.level(LevelOverlay::Eyebrow), 8);
    EXPECT_EQ(u.final_state.level(LevelOverlay::Eyebrow), 0);
    EXPECT_EQ(u.final_state.level(Expression::Happiness), 2);
    ASSERT_EQ(u.blinks.size(), 6u);
    EXPECT_EQ(u.blinks[2].before_segment, 15u);
    EXPECT_EQ(u.blinks[5].before_segment, u.segments.size());
}

}  // namespace yuz
