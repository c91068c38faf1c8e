#include "script/parser.h"

#include <gtest/gtest.h>

#include "script/script_test_util.h"

namespace yuz {

namespace {
ParsedScript parse(std::string_view text, Diagnostics& d) {
    return parse_script(text, {"s.txt", 1, 1}, ScriptEncoding::Utf8, d);
}
template <class T>
T only(std::string_view text) {
    Diagnostics d;
    auto p = parse(text, d);
    EXPECT_FALSE(d.has_errors()) << text << "\n" << test::joined(d);
    EXPECT_EQ(p.events.size(), 1u) << text;
    if (p.events.empty() || !std::holds_alternative<T>(p.events[0])) {
        ADD_FAILURE() << text << ": wrong event";
        return T{};
    }
    return std::get<T>(p.events[0]);
}
std::string error_of(std::string_view text) {
    Diagnostics d;
    parse(text, d);
    EXPECT_EQ(d.error_count(), 1u) << text << "\n" << test::joined(d);
    return d.items().empty() ? "" : d.items()[0].str();
}
}  // namespace

TEST(Parser, EveryExpressionTag) {
    const std::pair<const char*, TagName> names[] = {
        {"SURPRISE", TagName::Surprise},   {"DISGUST", TagName::Disgust},
        {"FEAR", TagName::Fear},           {"ANGER", TagName::Anger},
        {"HAPPINESS", TagName::Happiness}, {"SADNESS", TagName::Sadness},
        {"SMILE", TagName::Smile},         {"EYEBROW", TagName::Eyebrow}};
    for (auto [n, t] : names) {
        auto b = only<LevelTag>(std::string("\\b{") + n + " 7}");
        EXPECT_EQ(b.name, t);
        EXPECT_TRUE(b.begin);
        EXPECT_EQ(b.amount, 7);
        auto e = only<LevelTag>(std::string("\\e{") + n + " -1}");
        EXPECT_FALSE(e.begin);
        EXPECT_EQ(e.amount, -1);
        EXPECT_EQ(only<LevelTag>(std::string("\\e{") + n + " 2}").amount, 2);
    }
}

TEST(Parser, Eyegaze) {
    auto g = only<GazeTag>("\\b{EYEGAZE 10 -5.5}");
    EXPECT_EQ(g.yaw_degrees, 10);
    EXPECT_EQ(g.pitch_degrees, -5.5);
}

TEST(Parser, PupilAndIrisSizes) {
    auto p = only<EyeSizeTag>("\\b{PUPILSIZE 4.5}");
    EXPECT_TRUE(p.pupil);
    EXPECT_EQ(p.diameter_mm, 4.5);
    auto i = only<EyeSizeTag>("\\b{IRISSIZE 12}");
    EXPECT_FALSE(i.pupil);
    EXPECT_EQ(i.diameter_mm, 12);
}

TEST(Parser, BlinkCases) {
    auto b = only<BlinkTag>("\\b{BLINK 0 1}");
    EXPECT_EQ(b.eyes, BlinkEyes::Right);
    EXPECT_TRUE(b.close);
    b = only<BlinkTag>("\\b{BLINK 1 0}");
    EXPECT_EQ(b.eyes, BlinkEyes::Left);
    EXPECT_FALSE(b.close);
    b = only<BlinkTag>("\\b{BLINK 7 2}");  // p1 is "any number" when p2 affects both eyes
    EXPECT_EQ(b.eyes, BlinkEyes::Both);
    EXPECT_FALSE(b.close);
    b = only<BlinkTag>("\\b{BLINK 0 3}");
    EXPECT_EQ(b.eyes, BlinkEyes::Both);
    EXPECT_TRUE(b.close);
}

TEST(Parser, LettersAndPauses) {
    Diagnostics d;
    auto p = parse("ab, c", d);
    ASSERT_EQ(p.events.size(), 5u);
    EXPECT_TRUE(std::holds_alternative<LetterEvent>(p.events[0]));
    EXPECT_EQ(std::get<PauseEvent>(p.events[2]).punctuation, ',');
    EXPECT_EQ(std::get<PauseEvent>(p.events[3]).punctuation, 0);
}

TEST(Parser, EveryTagError) {
    EXPECT_EQ(error_of("\\b{HAPINESS 3}"),
              "s.txt:1:4: error: unknown tag 'HAPINESS' (did you mean HAPPINESS?)");
    EXPECT_EQ(error_of("\\b{happiness 3}"),
              "s.txt:1:4: error: unknown tag 'happiness' (did you mean HAPPINESS?)");
    EXPECT_EQ(error_of("\\b{WINK 3}"),
              "s.txt:1:4: error: unknown tag 'WINK' (did you mean BLINK?)");
    EXPECT_EQ(error_of("\\b{JOY 3}").substr(0, 37), "s.txt:1:4: error: unknown tag 'JOY' (");
    EXPECT_EQ(error_of("\\b{HAPPINESS 11}"),
              "s.txt:1:14: error: HAPPINESS level 11 is out of range: levels are whole numbers "
              "from 1 to 10");
    EXPECT_EQ(error_of("\\b{HAPPINESS 0}"),
              "s.txt:1:14: error: HAPPINESS level 0 is out of range: levels are whole numbers "
              "from 1 to 10");
    EXPECT_EQ(error_of("\\b{HAPPINESS 2.5}"),
              "s.txt:1:14: error: HAPPINESS level 2.5 is out of range: levels are whole numbers "
              "from 1 to 10");
    EXPECT_EQ(error_of("\\e{SADNESS -2}"),
              "s.txt:1:12: error: SADNESS level -2 is out of range: levels are whole numbers from "
              "1 to 10 (or -1 to remove)");
    EXPECT_EQ(error_of("\\b{FEAR -1}"),
              "s.txt:1:9: error: \\b{FEAR -1}: -1 removes an expression and belongs in \\e{FEAR "
              "-1}");
    EXPECT_EQ(error_of("\\b{ANGER}"),
              "s.txt:1:4: error: ANGER takes 1 parameter (a level from 1 to 10), got 0");
    EXPECT_EQ(error_of("\\b{ANGER 2 3}"),
              "s.txt:1:12: error: ANGER takes 1 parameter (a level from 1 to 10), got 2");
    EXPECT_EQ(error_of("\\b{ANGER x}"), "s.txt:1:10: error: ANGER level 'x' is not a number");
    EXPECT_EQ(error_of("\\b{ANGER 1e1}"), "s.txt:1:10: error: ANGER level '1e1' is not a number");
    EXPECT_EQ(error_of("\\b{EYEGAZE 10}"),
              "s.txt:1:4: error: EYEGAZE takes 2 parameters (a yaw and a pitch in degrees), got "
              "1");
    EXPECT_EQ(error_of("\\b{EYEGAZE 10 up}"),
              "s.txt:1:15: error: EYEGAZE pitch 'up' is not a number");
    EXPECT_EQ(error_of("\\b{EYEGAZE 50 0}"),
              "s.txt:1:12: error: EYEGAZE yaw 50 is out of range: it must be from -45 to 45 "
              "degrees");
    EXPECT_EQ(error_of("\\b{PUPILSIZE 12}"),
              "s.txt:1:14: error: PUPILSIZE diameter 12 is out of range: it must be from 1 to 9 "
              "mm");
    EXPECT_EQ(error_of("\\b{IRISSIZE 5}"),
              "s.txt:1:13: error: IRISSIZE diameter 5 is out of range: it must be from 8 to 14 mm");
    EXPECT_EQ(error_of("\\b{PUPILSIZE}"),
              "s.txt:1:4: error: PUPILSIZE takes 1 parameter (a diameter in millimetres), got 0");
    EXPECT_EQ(error_of("\\b{BLINK 0 4}"),
              "s.txt:1:12: error: BLINK action 4 is not 0 (open), 1 (close), 2 (open both) or 3 "
              "(close both)");
    EXPECT_EQ(error_of("\\b{BLINK 2 1}"),
              "s.txt:1:10: error: BLINK eye 2 is not 0 (right) or 1 (left)");
    EXPECT_EQ(error_of("\\b{BLINK 0}").substr(0, 42), "s.txt:1:4: error: BLINK takes 2 parameters");
    EXPECT_EQ(error_of("\\e{EYEGAZE 0 0}"),
              "s.txt:1:1: error: \\e{EYEGAZE} is not a tag: EYEGAZE is set with \\b and changed "
              "by setting it again");
    EXPECT_EQ(error_of("\\e{BLINK 0 2}").substr(0, 33), "s.txt:1:1: error: \\e{BLINK} is no");
}

TEST(Parser, ColumnsAfterTurkishLetters) {
    EXPECT_EQ(error_of("şöğüç \\b{SMILE 99}"),
              "s.txt:1:16: error: SMILE level 99 is out of range: levels are whole numbers from 1 "
              "to 10");
}

TEST(Parser, ReportsEveryProblemInOneScript) {
    Diagnostics d;
    parse("\\b{HAPPINESS 30}a\\b{FOO 1}b\\b{BLINK 0 9}c}\n\\e{EYEGAZE 1 1}", d);
    EXPECT_EQ(d.error_count(), 5u) << test::joined(d);
    EXPECT_EQ(d.items()[4].loc.line, 2);
}

}  // namespace yuz
