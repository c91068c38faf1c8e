#include <gtest/gtest.h>

#include "speech/audacity_labels.h"
#include "speech_test_util.h"

namespace yuz {

TEST(AudacityLabels, ReadsLabelsAndSkipsSpectralLines) {
    const auto labels = parse_audacity_labels(
        "0.100000\t0.340000\tbu\n\\\t100.0\t4000.0\n0.400000\t0.640000\tev\r\n\n0.7\t0.7\n",
        "l.txt");
    ASSERT_EQ(labels.size(), 3u);
    EXPECT_EQ(labels[0].label, "bu");
    EXPECT_EQ(labels[0].start, ticks_from_seconds(0.1));
    EXPECT_EQ(labels[0].end, ticks_from_seconds(0.34));
    EXPECT_EQ(labels[0].loc.str(), "l.txt:1:19");
    EXPECT_EQ(labels[1].label, "ev");  // the CR of a Windows line ending is not part of it
    EXPECT_EQ(labels[1].loc.line, 3);
    EXPECT_EQ(labels[2].label, "");  // a point label without text
}

TEST(AudacityLabels, MalformedLinesNameTheirPlace) {
    auto error_of = [](const char* text) {
        return test::input_error_of([&] { parse_audacity_labels(text, "l.txt"); });
    };
    EXPECT_EQ(error_of("0.1 0.2 bu\n"),
              "l.txt:1:1: expected start<TAB>end<TAB>label (an Audacity label track)");
    EXPECT_EQ(error_of("0.1\tzero\tbu\n"), "l.txt:1:5: the end 'zero' is not a number of seconds");
    EXPECT_EQ(error_of("0.1\t0.2\tbu\n0.5\t0.3\tev\n"),
              "l.txt:2:5: the label ends before it starts");
    EXPECT_EQ(error_of("0.1\t0.5\tbu\n0.3\t0.6\tev\n"),
              "l.txt:2:1: the label starts before the previous one ends (labels must be in time "
              "order without overlaps)");
    EXPECT_EQ(error_of("-1\t0.5\tbu\n"), "l.txt:1:1: the start is negative");
}

}  // namespace yuz
