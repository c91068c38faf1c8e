#include <gtest/gtest.h>

#include "speech/textgrid.h"
#include "speech_test_util.h"

namespace yuz {

namespace {
const char* kLong = R"(File type = "ooTextFile"
Object class = "TextGrid"

xmin = 0
xmax = 0.9
tiers? <exists>
size = 2
item []:
    item [1]:
        class = "IntervalTier"
        name = "words"
        xmin = 0
        xmax = 0.9
        intervals: size = 2
        intervals [1]:
            xmin = 0
            xmax = 0.3
            text = ""
        intervals [2]:
            xmin = 0.3
            xmax = 0.9
            text = "kol"
    item [2]:
        class = "TextTier"
        name = "stress"
        xmin = 0
        xmax = 0.9
        points: size = 1
        points [1]:
            number = 0.45
            mark = "say ""o"""
)";

const char* kShort = R"(File type = "ooTextFile"
Object class = "TextGrid"

0
0.9
<exists>
1
"IntervalTier"
"phones"
0
0.9
4
0
0.3
""
0.3
0.4
"k"
0.4
0.75
"ɔ"
0.75
0.9
"ɫ"
)";

std::string error_of(const std::string& text) {
    return test::input_error_of([&] { parse_textgrid(text, "g.TextGrid"); });
}
}  // namespace

TEST(TextGrid, LongFormat) {
    const TextGrid g = parse_textgrid(kLong, "g.TextGrid");
    EXPECT_EQ(g.start, 0);
    EXPECT_EQ(g.end, ticks_from_seconds(0.9));
    ASSERT_EQ(g.tiers.size(), 2u);
    EXPECT_EQ(g.tiers[0].name, "words");
    ASSERT_EQ(g.tiers[0].items.size(), 2u);
    EXPECT_EQ(g.tiers[0].items[1].label, "kol");
    EXPECT_EQ(g.tiers[0].items[1].start, ticks_from_seconds(0.3));
    EXPECT_EQ(g.tiers[0].items[1].loc.str(), "g.TextGrid:22:20");
    EXPECT_FALSE(g.tiers[1].intervals);
    EXPECT_EQ(g.tiers[1].items[0].label, "say \"o\"");
    EXPECT_EQ(g.tiers[1].items[0].start, ticks_from_seconds(0.45));
}

TEST(TextGrid, ShortFormat) {
    const TextGrid g = parse_textgrid(kShort, "g.TextGrid");
    ASSERT_EQ(g.tiers.size(), 1u);
    EXPECT_EQ(g.tiers[0].name, "phones");
    ASSERT_EQ(g.tiers[0].items.size(), 4u);
    EXPECT_EQ(g.tiers[0].items[2].label, "ɔ");
    EXPECT_EQ(g.tiers[0].items[3].end, ticks_from_seconds(0.9));
    EXPECT_EQ(g.tiers[0].items[3].loc.str(), "g.TextGrid:24:1");
}

// Praat writes UTF-16 when a label is not ASCII.
TEST(TextGrid, Utf16) {
    const std::string utf8 = kShort;
    std::u16string units;
    std::u32string cps;
    for (std::size_t i = 0; i < utf8.size();) {  // tiny decoder for the test's BMP text
        const auto c = static_cast<unsigned char>(utf8[i]);
        if (c < 0x80)
            units.push_back(c), i += 1;
        else
            units.push_back(static_cast<char16_t>(((c & 0x1F) << 6) | (utf8[i + 1] & 0x3F))),
                i += 2;
    }
    std::string bytes = "\xFF\xFE";
    for (char16_t u : units)
        bytes.push_back(static_cast<char>(u & 0xFF)), bytes.push_back(static_cast<char>(u >> 8));
    const TextGrid g = parse_textgrid(bytes, "g.TextGrid");
    EXPECT_EQ(g.tiers[0].items[3].label, "ɫ");
}

TEST(TextGrid, WriteThenReadGivesTheSameTicks) {
    TextGrid g;
    g.end = Ticks{98765} * 32000;  // samples at 22050 Hz
    TextGridTier tier;
    tier.name = "phones";
    tier.end = g.end;
    const Ticks a = Ticks{1234} * 32000, b = Ticks{5000} * 32000;
    tier.items = {{"", 0, a, {}}, {"tʃ", a, b, {}}, {"a\"b", b, g.end, {}}};
    g.tiers.push_back(tier);
    const auto path = test::output_dir("textgrid") / "roundtrip.TextGrid";
    write_textgrid(path, g);
    const TextGrid r = read_textgrid(path);
    ASSERT_EQ(r.tiers.size(), 1u);
    EXPECT_EQ(r.end, g.end);
    ASSERT_EQ(r.tiers[0].items.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(r.tiers[0].items[i].label, g.tiers[0].items[i].label);
        EXPECT_EQ(r.tiers[0].items[i].start, g.tiers[0].items[i].start);
        EXPECT_EQ(r.tiers[0].items[i].end, g.tiers[0].items[i].end);
    }
}

TEST(TextGrid, MalformedFilesNameTheirPlace) {
    std::string s = kShort;
    EXPECT_EQ(error_of(s.replace(s.find("\"TextGrid\""), 10, "\"Sound\"")),
              "g.TextGrid:2:16: object class \"Sound\" is not a TextGrid");
    s = kShort;
    EXPECT_EQ(error_of(s.replace(s.find("0.4\n0.75"), 3, "0.2")),
              "g.TextGrid:19:1: the interval starts before the previous one ends");
    s = kShort;
    EXPECT_EQ(error_of(s.replace(s.find("0.75\n0.9"), 4, "0.3x")),
              "g.TextGrid:22:1: '0.3x' is not a number");
    s = kShort;
    EXPECT_EQ(error_of(s.substr(0, s.find("\"ɫ\""))),
              "g.TextGrid:24:1: expected the interval's text, found the end of the file");
    s = kShort;
    EXPECT_EQ(error_of(s.replace(s.find("\"ɫ\""), 4, "\"ɫ")),
              "g.TextGrid:24:1: string is never closed (missing '\"')");
    s = kLong;
    EXPECT_EQ(error_of(s.replace(s.find("xmax = 0.3"), 10, "xmax = 1.3")),
              "g.TextGrid:17:20: the interval ends after its tier");
    EXPECT_EQ(error_of("File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n0 1 <maybe>"),
              "g.TextGrid:3:5: <maybe> should be <exists> or <absent>");
    EXPECT_EQ(error_of("hello"),
              "g.TextGrid:1:6: expected \"ooTextFile\" (the file type), found the end of the file");
}

}  // namespace yuz
