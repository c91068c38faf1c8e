#include "timeline/letter_times.h"

#include <gtest/gtest.h>

#include "timeline/timeline_test_util.h"

namespace yuz {

TEST(LetterTimes, FixedRate) {
    AnimationDesc a;  // 0.12 s letters, 0.24 s word pause, 0.4 s punctuation, 0.2 s lead-in
    const auto u = test::utterance_of("ab cd, e");
    const auto t = fixed_rate_letter_times(u, a);
    EXPECT_EQ(t.source, "fixed");
    ASSERT_EQ(t.letters.size(), 5u);
    EXPECT_EQ(t.letters[0].start, ticks_from_ms(200));
    EXPECT_EQ(t.letters[1].start, ticks_from_ms(320));
    EXPECT_EQ(t.letters[1].duration, ticks_from_ms(120));
    // b ends at 440 ms, the pause holds 240 ms, c is reached 120 ms later
    EXPECT_EQ(t.letters[2].start, ticks_from_ms(800));
    EXPECT_EQ(t.letters[3].start, ticks_from_ms(920));
    EXPECT_EQ(t.letters[4].start, ticks_from_ms(920 + 120 + 400 + 120));
    EXPECT_EQ(t.end, t.letters[4].start + ticks_from_ms(400));
}

TEST(LetterTimes, ChecksAgainstTheUtterance) {
    const auto u = test::utterance_of("ab");
    LetterTimes t{{{0, 10}}, 100, "test"};
    EXPECT_THROW(check_letter_times(u, t), std::invalid_argument);
    t.letters = {{0, 10}, {5, 10}};
    EXPECT_THROW(check_letter_times(u, t), std::invalid_argument);
    t.letters = {{0, 10}, {10, 10}};
    EXPECT_NO_THROW(check_letter_times(u, t));
}

}  // namespace yuz
