#include "script/turkish_numbers.h"

#include <gtest/gtest.h>

namespace yuz {

TEST(TurkishNumbers, ReadsNumbersAsASpeakerWould) {
    EXPECT_EQ(turkish_number_words("0"), "sıfır");
    EXPECT_EQ(turkish_number_words("7"), "yedi");
    EXPECT_EQ(turkish_number_words("10"), "on");
    EXPECT_EQ(turkish_number_words("42"), "kırk iki");
    EXPECT_EQ(turkish_number_words("100"), "yüz");
    EXPECT_EQ(turkish_number_words("101"), "yüz bir");
    EXPECT_EQ(turkish_number_words("256"), "iki yüz elli altı");
    EXPECT_EQ(turkish_number_words("1000"), "bin");
    EXPECT_EQ(turkish_number_words("1998"), "bin dokuz yüz doksan sekiz");
    EXPECT_EQ(turkish_number_words("2000"), "iki bin");
    EXPECT_EQ(turkish_number_words("1000000"), "bir milyon");
    EXPECT_EQ(turkish_number_words("3000500"), "üç milyon beş yüz");
    EXPECT_EQ(turkish_number_words("1000001000"), "bir milyar bin");
}

TEST(TurkishNumbers, LeadingZeroReadsDigitByDigit) {
    EXPECT_EQ(turkish_number_words("007"), "sıfır sıfır yedi");
}

TEST(TurkishNumbers, RejectsWhatItCannotRead) {
    EXPECT_FALSE(turkish_number_words(""));
    EXPECT_FALSE(turkish_number_words("4a"));
    EXPECT_FALSE(turkish_number_words("1234567890123456"));  // 16 digits
    EXPECT_TRUE(turkish_number_words("999999999999999"));
}

}  // namespace yuz
