#include <gtest/gtest.h>

#include "speech/letter_alignment.h"
#include "speech_test_util.h"

namespace yuz {

namespace {
// Phones back to back, `ms` milliseconds each, starting at 0.
std::vector<TimedLabel> phones(const std::vector<std::pair<std::string, int>>& seq) {
    std::vector<TimedLabel> out;
    Ticks t = 0;
    for (const auto& [label, ms] : seq) {
        out.push_back(TimedLabel{label, t, t + ticks_from_ms(ms),
                                 FileLoc{"p", 1, static_cast<int>(out.size()) + 1}});
        t += ticks_from_ms(ms);
    }
    return out;
}
const FileLoc kWhere{"test", 0, 0};
}  // namespace

TEST(LetterAlignment, OnePhonePerLetter) {
    const SpokenText text = test::words("kol");
    const auto t = time_letters_from_phones(text, phones({{"k", 80}, {"O", 120}, {"L", 90}}),
                                            UnknownPhones::Error, kWhere);
    ASSERT_EQ(t.size(), 3u);
    EXPECT_EQ(t[0].start, 0);
    EXPECT_EQ(t[0].duration, ticks_from_ms(80));
    EXPECT_EQ(t[1].start, ticks_from_ms(80));
    EXPECT_EQ(t[1].phones, "O");
    EXPECT_EQ(t[2].end(), ticks_from_ms(290));
}

// ğ lengthens the vowel before it: it holds the second half of that vowel's time.
TEST(LetterAlignment, SoftGShareTheLongVowel) {
    const SpokenText text = test::words("dağ");
    const auto t = time_letters_from_phones(text, phones({{"d", 60}, {"a:", 200}, {"_:", 100}}),
                                            UnknownPhones::Error, kWhere);
    ASSERT_EQ(t.size(), 3u);
    EXPECT_EQ(t[1].phones, "a:");
    EXPECT_EQ(t[2].phones, "");
    EXPECT_EQ(t[1].start, ticks_from_ms(60));
    EXPECT_EQ(t[2].start, ticks_from_ms(160));
    EXPECT_EQ(t[2].end(), ticks_from_ms(260));  // the pause after the word is nobody's
}

// Between front vowels ğ sounds as a glide, and then it has its own phone.
TEST(LetterAlignment, SoftGAsGlide) {
    const SpokenText text = test::words("değil");
    const auto t = time_letters_from_phones(
        text, phones({{"d", 50}, {"e", 90}, {"j", 40}, {"I", 90}, {"l", 60}}), UnknownPhones::Error,
        kWhere);
    EXPECT_EQ(t[2].phones, "j");
    EXPECT_EQ(t[2].duration, ticks_from_ms(40));
}

// A synthesizer that spells a lone consonant ("b" -> "be") or drops a letter still times all.
TEST(LetterAlignment, ExtraAndMissingPhones) {
    const SpokenText text = test::words("b dikkat");
    const auto t = time_letters_from_phones(text,
                                            phones({{"b", 60},
                                                    {"E", 100},
                                                    {"_", 50},
                                                    {"d", 50},
                                                    {"I", 80},
                                                    {"k:", 120},
                                                    {"a", 90},
                                                    {"t", 70}}),
                                            UnknownPhones::Error, kWhere);
    ASSERT_EQ(t.size(), 7u);
    EXPECT_EQ(t[0].phones, "b E");  // the spelled-out vowel belongs to b
    EXPECT_EQ(t[0].end(), ticks_from_ms(160));
    EXPECT_EQ(t[3].phones, "k:");  // the geminate is one long k ...
    EXPECT_EQ(t[4].phones, "");    // ... the second k shares it
    EXPECT_EQ(t[4].end(), t[5].start);
    Ticks previous = 0;
    for (const auto& l : t) {
        EXPECT_GT(l.duration, 0);
        EXPECT_GE(l.start, previous);
        previous = l.end();
    }
}

TEST(LetterAlignment, UnknownPhoneIsAnErrorAtItsPlace) {
    const SpokenText text = test::words("ev");
    const auto bad = phones({{"e", 80}, {"θ", 80}});
    EXPECT_EQ(test::input_error_of([&] {
                  time_letters_from_phones(text, bad, UnknownPhones::Error, kWhere);
              }).substr(0, 6),
              "p:1:2:");
    // From the synthesizer an unknown phone is just heard, and belongs to a neighbour.
    const auto t = time_letters_from_phones(text, bad, UnknownPhones::Extra, kWhere);
    EXPECT_EQ(t.size(), 2u);
}

TEST(LetterAlignment, NoPhonesAtAll) {
    EXPECT_NE(test::input_error_of([&] {
                  time_letters_from_phones(test::words("ev"), phones({{"sil", 100}}),
                                           UnknownPhones::Error, kWhere);
              }),
              "");
}

TEST(LetterAlignment, WordsSplitAmongTheirLetters) {
    const SpokenText text = test::words("bu ev");
    std::vector<TimedLabel> w = {{"", 0, ticks_from_ms(100), {}},
                                 {"Bu", ticks_from_ms(100), ticks_from_ms(340), {"w", 2, 1}},
                                 {"ev", ticks_from_ms(400), ticks_from_ms(640), {"w", 3, 1}}};
    EXPECT_TRUE(labels_spell_words(text, w));
    const auto t = time_letters_from_words(text, w, kWhere);
    ASSERT_EQ(t.size(), 4u);
    EXPECT_EQ(t[0].start, ticks_from_ms(100));
    EXPECT_EQ(t[0].duration, ticks_from_ms(100));  // b : u = 5 : 7 of 240 ms
    EXPECT_EQ(t[1].end(), ticks_from_ms(340));
    EXPECT_EQ(t[2].start, ticks_from_ms(400));
    w[2].label = "el";
    EXPECT_FALSE(labels_spell_words(text, w));
    EXPECT_EQ(test::input_error_of([&] { time_letters_from_words(text, w, kWhere); }).substr(0, 6),
              "w:3:1:");
}

}  // namespace yuz
