#include <gtest/gtest.h>

#include "script/script_test_util.h"
#include "script/utterance.h"

namespace yuz {

namespace {
LevelTag tag(TagName n, bool begin, int amount) {
    return {n, begin, amount, {"s", 1, 1}};
}
}  // namespace

TEST(Levels, BeginStartsThenRaises) {
    TagState s;
    Diagnostics d;
    apply_level_tag(s, tag(TagName::Happiness, true, 3), d);
    EXPECT_EQ(s.level(Expression::Happiness), 3);
    apply_level_tag(s, tag(TagName::Happiness, true, 4), d);
    EXPECT_EQ(s.level(Expression::Happiness), 7);
    EXPECT_TRUE(d.items().empty());
}

TEST(Levels, RaisingPastTenClampsWithAWarning) {
    TagState s;
    Diagnostics d;
    apply_level_tag(s, tag(TagName::Anger, true, 8), d);
    apply_level_tag(s, tag(TagName::Anger, true, 5), d);
    EXPECT_EQ(s.level(Expression::Anger), 10);
    ASSERT_EQ(d.warning_count(), 1u);
    EXPECT_EQ(d.items()[0].message, "ANGER is at 8; raising it by 5 gives 13, clamped to 10");
}

TEST(Levels, EndLowersAndMinusOneRemoves) {
    TagState s;
    Diagnostics d;
    apply_level_tag(s, tag(TagName::Happiness, true, 3), d);
    apply_level_tag(s, tag(TagName::Happiness, false, 1), d);
    EXPECT_EQ(s.level(Expression::Happiness), 2);
    apply_level_tag(s, tag(TagName::Happiness, false, -1), d);
    EXPECT_EQ(s.level(Expression::Happiness), 0);
    apply_level_tag(s, tag(TagName::Fear, true, 2), d);
    apply_level_tag(s, tag(TagName::Fear, false, 2), d);
    EXPECT_EQ(s.level(Expression::Fear), 0);
    EXPECT_TRUE(d.items().empty());
}

TEST(Levels, LoweringPastZeroRemovesWithAWarning) {
    TagState s;
    Diagnostics d;
    apply_level_tag(s, tag(TagName::Sadness, true, 3), d);
    apply_level_tag(s, tag(TagName::Sadness, false, 5), d);
    EXPECT_EQ(s.level(Expression::Sadness), 0);
    ASSERT_EQ(d.warning_count(), 1u);
    EXPECT_EQ(d.items()[0].message, "SADNESS is at 3; lowering it by 5 removes it");
}

TEST(Levels, EndingWhatIsNotOnWarns) {
    TagState s;
    Diagnostics d;
    apply_level_tag(s, tag(TagName::Disgust, false, -1), d);
    apply_level_tag(s, tag(TagName::Eyebrow, false, 2), d);
    ASSERT_EQ(d.warning_count(), 2u);
    EXPECT_EQ(d.items()[0].message, "\\e{DISGUST -1}: DISGUST is not on");
    EXPECT_EQ(d.items()[1].message, "\\e{EYEBROW 2}: EYEBROW is not on");
    EXPECT_FALSE(d.has_errors());
}

TEST(Levels, OverlaysAreSetNotAccumulated) {
    TagState s;
    Diagnostics d;
    apply_level_tag(s, tag(TagName::Eyebrow, true, 8), d);
    apply_level_tag(s, tag(TagName::Eyebrow, true, 3), d);
    EXPECT_EQ(s.level(LevelOverlay::Eyebrow), 3);
    apply_level_tag(s, tag(TagName::Eyebrow, false, -1), d);
    EXPECT_EQ(s.level(LevelOverlay::Eyebrow), 0);
    apply_level_tag(s, tag(TagName::Smile, true, 5), d);
    apply_level_tag(s, tag(TagName::Smile, false, 2), d);
    EXPECT_EQ(s.level(LevelOverlay::Smile), 3);
    EXPECT_TRUE(d.items().empty());
}

}  // namespace yuz
