#include "script/utf8.h"

#include <gtest/gtest.h>

namespace yuz {

TEST(Utf8, ColumnsCountCharactersNotBytes) {
    const auto chars = decode_utf8("aşb\nçd", {"s.txt", 1, 1});
    ASSERT_EQ(chars.size(), 6u);
    EXPECT_EQ(chars[1].code, U'ş');
    EXPECT_EQ(chars[2].loc.column, 3);  // 'b' follows a two-byte 'ş'
    EXPECT_EQ(chars[4].loc.line, 2);
    EXPECT_EQ(chars[5].loc.column, 2);
}

TEST(Utf8, OriginShiftsOnlyTheFirstLine) {
    const auto chars = decode_utf8("ab\nc", {"scene.toml", 7, 9});
    EXPECT_EQ(chars[1].loc.line, 7);
    EXPECT_EQ(chars[1].loc.column, 10);
    EXPECT_EQ(chars[3].loc.line, 8);
    EXPECT_EQ(chars[3].loc.column, 1);
}

TEST(Utf8, MalformedSequencesAreInvalidAndDecodingGoesOn) {
    // a lone continuation byte, an overlong '/', a surrogate, a truncated sequence at the end
    const std::string text =
        "a\x80"
        "b\xC0\xAF"
        "c\xED\xA0\x80"
        "d\xE2\x82";
    const auto chars = decode_utf8(text, {"s", 1, 1});
    std::vector<bool> valid;
    std::u32string codes;
    for (const auto& c : chars) {
        valid.push_back(c.valid);
        codes += c.code;
    }
    // 0xC0 cannot lead a sequence; 0xAF is then a stray continuation byte.
    EXPECT_EQ(chars.front().code, U'a');
    EXPECT_EQ(std::count(valid.begin(), valid.end(), true), 4);
    EXPECT_NE(codes.find(U'd'), std::u32string::npos);
    EXPECT_FALSE(chars.back().valid);
}

TEST(Utf8, EncodeRoundTrips) {
    for (char32_t c : {U'a', U'ş', U'İ', U'€', U'😀'}) {
        const auto back = decode_utf8(utf8_encode(c), {"s", 1, 1});
        ASSERT_EQ(back.size(), 1u);
        EXPECT_EQ(back[0].code, c);
    }
}

TEST(Utf8, StrictDecodingOfAWholeString) {
    EXPECT_EQ(decode_utf8_strict("çok güzel"), std::u32string(U"çok güzel"));
    EXPECT_EQ(utf8_encode(std::u32string_view(U"ığdır")), "ığdır");
    EXPECT_FALSE(decode_utf8_strict("ab\xC3"));      // truncated
    EXPECT_FALSE(decode_utf8_strict("\xE0\x80\x80"));  // overlong
}

}  // namespace yuz
