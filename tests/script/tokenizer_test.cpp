#include "script/tokenizer.h"

#include <gtest/gtest.h>

#include "script/script_test_util.h"

namespace yuz {

namespace {
std::vector<Token> tok(std::string_view text, Diagnostics& d,
                       ScriptEncoding enc = ScriptEncoding::Utf8) {
    return tokenize(text, {"s.txt", 1, 1}, enc, d);
}
std::string spelled(const std::vector<Token>& tokens) {
    std::string s;
    for (const auto& t : tokens) {
        switch (t.kind) {
            case TokenKind::Letter:
                s += letter_utf8(t.letter);
                break;
            case TokenKind::Space:
                s += '_';
                break;
            case TokenKind::Punctuation:
                s += t.punctuation;
                break;
            case TokenKind::Tag:
                s += std::string("<") + t.verb + ">";
                break;
        }
    }
    return s;
}
}  // namespace

TEST(Tokenizer, LettersSpacesPunctuationAndTags) {
    Diagnostics d;
    const auto t = tok("\\b{HAPPINESS 3}merhaba nasılsın?", d);
    EXPECT_FALSE(d.has_errors()) << test::joined(d);
    EXPECT_EQ(spelled(t), "<b>merhaba_nasılsın?");
    ASSERT_EQ(t[0].words.size(), 2u);
    EXPECT_EQ(t[0].words[0].text, "HAPPINESS");
    EXPECT_EQ(t[0].words[1].text, "3");
    EXPECT_EQ(t[0].words[1].loc.column, 14);
    EXPECT_EQ(t[1].loc.column, 16);  // 'm'
}

TEST(Tokenizer, AsciiEncodingSpellsTurkishLetters) {
    Diagnostics d;
    EXPECT_EQ(spelled(tok("nasIlsIn Seker GUzel Cocuk dOrt", d, ScriptEncoding::Ascii)),
              "nasılsın_şeker_ğüzel_çocuk_dört");
    EXPECT_FALSE(d.has_errors());
}

TEST(Tokenizer, Utf8UppercaseFollowsTurkishCase) {
    Diagnostics d;
    EXPECT_EQ(spelled(tok("İstanbul IRMAK Şeker", d)), "istanbul_ırmak_şeker");
    EXPECT_FALSE(d.has_errors());
}

TEST(Tokenizer, InvalidLetterInAsciiSaysUtf8WouldAcceptIt) {
    Diagnostics d;
    tok("Merhaba şu", d, ScriptEncoding::Ascii);
    ASSERT_EQ(d.error_count(), 2u) << test::joined(d);
    EXPECT_EQ(d.items()[0].str(),
              "s.txt:1:1: error: 'M' is not a letter in the ASCII encoding (the thesis's ASCII "
              "encoding takes lowercase letters, with C G I O U S for ç ğ ı ö ü ş); the UTF-8 "
              "encoding would read it as 'm'");
    EXPECT_EQ(d.items()[1].str(),
              "s.txt:1:9: error: 'ş' is not valid in the ASCII encoding (write 'S' for ş); the "
              "UTF-8 encoding accepts it");
}

TEST(Tokenizer, NonTurkishLetterSaysNeitherEncodingTakesIt) {
    Diagnostics d;
    tok("wxq é;", d);
    ASSERT_EQ(d.error_count(), 5u);
    EXPECT_EQ(d.items()[0].message,
              "'w' is not a Turkish letter (the ASCII encoding does not accept it either)");
    EXPECT_EQ(d.items()[3].loc.column, 5);
    EXPECT_EQ(d.items()[4].message,
              "';' is not a letter, a punctuation mark (! , . ?), white space or a tag (the ASCII "
              "encoding does not accept it either)");
}

TEST(Tokenizer, AsciiLookingUtf8ScriptGetsOneWarning) {
    Diagnostics d;
    const auto t = tok("konuSmak GUzel", d);
    EXPECT_FALSE(d.has_errors());
    ASSERT_EQ(d.warning_count(), 1u);
    EXPECT_EQ(d.items()[0].loc.column, 5);
    EXPECT_NE(d.items()[0].message.find("--ascii"), std::string::npos);
    EXPECT_EQ(spelled(t), "konusmak_guzel");
}

TEST(Tokenizer, DigitsBecomeNumberWords) {
    Diagnostics d;
    const auto t = tok("42 yaş", d);
    EXPECT_FALSE(d.has_errors());
    EXPECT_EQ(spelled(t), "kırk_iki_yaş");
    EXPECT_TRUE(t[0].from_digits);
    EXPECT_EQ(t[5].loc.column, 1);  // every word of the number points at the digits
}

TEST(Tokenizer, TooLongNumberIsAnError) {
    Diagnostics d;
    tok("a 12345678901234567 b", d);
    ASSERT_EQ(d.error_count(), 1u);
    EXPECT_EQ(d.items()[0].loc.column, 3);
}

TEST(Tokenizer, TagErrorsNameTheirPlace) {
    struct Case {
        const char* text;
        int column;
        const char* message;
    };
    const Case cases[] = {
        {"ab}", 3, "stray '}' outside a tag (a tag is \\b{...} or \\e{...})"},
        {"a{b", 2, "stray '{' outside a tag (a tag is \\b{...} or \\e{...})"},
        {"a\\x{HAPPINESS 3}", 3, "unknown tag verb 'x': a tag begins with \\b or \\e"},
        {"a\\{HAPPINESS 3}", 2, "tag without a verb: write \\b{...} to begin or \\e{...} to end"},
        {"a\\bHAPPINESS", 4, "expected '{' after \\b"},
        {"a\\b{HAPPINESS 3", 2, "unterminated tag: missing '}'"},
        {"a\\b{HAPPINESS 3\nb", 2, "unterminated tag: missing '}'"},
        {"a\\b{}", 2, "empty tag \\b{}: name an expression or overlay"},
        {"a\\e{   }", 2, "empty tag \\e{}: name an expression or overlay"},
        {"a\\b{HAP{PINESS 3}", 8, "'{' inside a tag (tags do not nest)"},
        {"a\\", 2, "'\\' at the end of the script: a tag is \\b{...} or \\e{...}"},
        {"a\xFF"
         "b",
         2, "invalid UTF-8 byte sequence"},
        {"a\\b{HAPPINESS \xC3}", 15, "invalid UTF-8 byte sequence"},
    };
    for (const auto& c : cases) {
        Diagnostics d;
        tok(c.text, d);
        ASSERT_EQ(d.error_count(), 1u) << c.text << "\n" << test::joined(d);
        EXPECT_EQ(d.items()[0].loc.column, c.column) << c.text;
        EXPECT_EQ(d.items()[0].message, c.message) << c.text;
    }
}

TEST(Tokenizer, GoesOnAfterErrorsToReportThemAll) {
    Diagnostics d;
    const auto t = tok("a} \\b{X\nb; c\xFF", d);
    EXPECT_EQ(d.error_count(), 4u) << test::joined(d);
    EXPECT_EQ(spelled(t), "a__b_c");
}

TEST(Tokenizer, ColumnsCountCharacters) {
    Diagnostics d;
    tok("şşş}", d);
    ASSERT_EQ(d.error_count(), 1u);
    EXPECT_EQ(d.items()[0].loc.column, 4);
}

}  // namespace yuz
