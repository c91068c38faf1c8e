#include "script/letters.h"

#include <gtest/gtest.h>

#include <set>

namespace yuz {

TEST(Letters, TheThesisAsciiAlphabetIsComplete) {
    // 7.2: "a b c C d e f g G h I i j k l m n o O p r s S t u U v y z"
    const std::string ascii = "abcCdefgGhIijklmnoOprsStuUvyz";
    ASSERT_EQ(ascii.size(), 29u);
    std::set<Letter> seen;
    for (char c : ascii) {
        auto l = letter_from_char(static_cast<char32_t>(c), ScriptEncoding::Ascii);
        ASSERT_TRUE(l) << c;
        EXPECT_EQ(letter_ascii(*l), c);
        seen.insert(*l);
    }
    EXPECT_EQ(seen.size(), 29u);
    for (char c : std::string("qwxABDEFHJKLMNPRTVYZ"))
        EXPECT_FALSE(letter_from_char(static_cast<char32_t>(c), ScriptEncoding::Ascii)) << c;
}

TEST(Letters, AsciiSubstitutionsAreTheTurkishLetters) {
    const std::pair<char, const char*> subs[] = {{'C', "ç"}, {'G', "ğ"}, {'I', "ı"},
                                                 {'O', "ö"}, {'U', "ü"}, {'S', "ş"}};
    for (auto [a, u] : subs)
        EXPECT_EQ(letter_utf8(*letter_from_char(static_cast<char32_t>(a), ScriptEncoding::Ascii)),
                  u);
}

TEST(Letters, Utf8FollowsTurkishCaseRules) {
    auto u = [](char32_t c) { return letter_utf8(*letter_from_char(c, ScriptEncoding::Utf8)); };
    EXPECT_EQ(u(U'I'), "ı");  // dotless capital is dotless
    EXPECT_EQ(u(U'İ'), "i");  // dotted capital is dotted
    EXPECT_EQ(u(U'i'), "i");
    EXPECT_EQ(u(U'ı'), "ı");
    EXPECT_EQ(u(U'Ş'), "ş");
    EXPECT_EQ(u(U'S'), "s");
    EXPECT_EQ(u(U'Ğ'), "ğ");
    EXPECT_EQ(u(U'â'), "a");
    EXPECT_FALSE(letter_from_char(U'q', ScriptEncoding::Utf8));
    EXPECT_FALSE(letter_from_char(U'é', ScriptEncoding::Utf8));
}

TEST(Letters, TurkishLowercase) {
    EXPECT_EQ(turkish_lowercase(U'I'), U'ı');
    EXPECT_EQ(turkish_lowercase(U'İ'), U'i');
    for (auto [up, low] : {std::pair{U'Ç', U'ç'}, {U'Ğ', U'ğ'}, {U'Ö', U'ö'}, {U'Ş', U'ş'},
                           {U'Ü', U'ü'}, {U'Q', U'q'}, {U'A', U'a'}})
        EXPECT_EQ(turkish_lowercase(up), low);
    EXPECT_EQ(turkish_lowercase(U'ş'), U'ş');
    EXPECT_EQ(turkish_lowercase(U'?'), U'?');
}

TEST(Letters, VisualClassesAreTable62) {
    auto cls = [](char32_t c) { return visual_class(*letter_from_char(c, ScriptEncoding::Utf8)); };
    EXPECT_EQ(cls(U'a'), VisualClass::A);
    for (char32_t c : {U'b', U'm', U'p'}) EXPECT_EQ(cls(c), VisualClass::BMP);
    for (char32_t c : {U'c', U'ç', U'j'}) EXPECT_EQ(cls(c), VisualClass::CCJ);
    for (char32_t c : {U'd', U't', U'n'}) EXPECT_EQ(cls(c), VisualClass::DTN);
    for (char32_t c : {U'e', U'i', U'ı', U'y'}) EXPECT_EQ(cls(c), VisualClass::EIY);
    for (char32_t c : {U'f', U'v'}) EXPECT_EQ(cls(c), VisualClass::FV);
    for (char32_t c : {U'h', U'k', U'g'}) EXPECT_EQ(cls(c), VisualClass::HKG);
    EXPECT_EQ(cls(U'l'), VisualClass::L);
    for (char32_t c : {U'o', U'ö'}) EXPECT_EQ(cls(c), VisualClass::OO);
    EXPECT_EQ(cls(U'r'), VisualClass::R);
    for (char32_t c : {U's', U'ş', U'z'}) EXPECT_EQ(cls(c), VisualClass::SSZ);
    for (char32_t c : {U'u', U'ü'}) EXPECT_EQ(cls(c), VisualClass::UU);
    EXPECT_FALSE(cls(U'ğ'));  // lengthens the vowel before it
    // every class has letters and a key that reads back
    for (int k = 0; k < kVisualClassCount; ++k) {
        const auto c = static_cast<VisualClass>(k);
        EXPECT_FALSE(visual_class_letters(c).empty());
        EXPECT_EQ(visual_class_from_key(visual_class_key(c)), c);
    }
    EXPECT_EQ(visual_class_letters(VisualClass::EIY), "e ı i y");
}

}  // namespace yuz
