#include <gtest/gtest.h>

#include "core/error.h"
#include "schedule/frame_range.h"

namespace yuz {

TEST(FrameRange, ParsesSinglesRangesAndLists) {
    EXPECT_EQ(parse_frame_ranges("3", 1, 10), (std::vector<int>{3}));
    EXPECT_EQ(parse_frame_ranges("2-4", 1, 10), (std::vector<int>{2, 3, 4}));
    EXPECT_EQ(parse_frame_ranges("8-9,1-2,2", 1, 10), (std::vector<int>{1, 2, 8, 9}));
}

TEST(FrameRange, RejectsWhatIsWrong) {
    EXPECT_THROW(parse_frame_ranges("", 1, 10), UsageError);
    EXPECT_THROW(parse_frame_ranges("5-2", 1, 10), UsageError);
    EXPECT_THROW(parse_frame_ranges("0-3", 1, 10), UsageError);
    EXPECT_THROW(parse_frame_ranges("9-11", 1, 10), UsageError);
    EXPECT_THROW(parse_frame_ranges("a-3", 1, 10), UsageError);
    EXPECT_THROW(parse_frame_ranges("1,,2", 1, 10), UsageError);
    try {
        parse_frame_ranges("9-11", 1, 10);
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("1-10"), std::string::npos) << e.what();
    }
}

}  // namespace yuz
