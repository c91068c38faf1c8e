#include <gtest/gtest.h>

#include "speech/phone_labels.h"
#include "speech/spoken_text.h"

namespace yuz {

namespace {
bool reads_as(std::string_view label, char32_t letter) {
    return read_phone_label(label).letters.find(letter) != std::u32string::npos;
}
}  // namespace

// For each of the 29 letters, the phones espeak-ng's Turkish voice and an IPA aligner use for it.
TEST(PhoneLabels, EveryTurkishLetterHasEspeakAndIpaPhones) {
    struct Case {
        char32_t letter;
        std::vector<std::string> espeak, ipa;
    };
    const std::vector<Case> cases = {
        {U'a', {"a", "a:"}, {"a", "aː", "ɑ"}},
        {U'b', {"b"}, {"b"}},
        {U'c', {"dZ"}, {"dʒ", "d͡ʒ"}},
        {U'ç', {"tS"}, {"tʃ", "t͡ʃ"}},
        {U'd', {"d"}, {"d"}},
        {U'e', {"E", "e", "&"}, {"ɛ", "e", "æ"}},
        {U'f', {"f"}, {"f"}},
        {U'g', {"g", "J"}, {"ɡ", "ɟ"}},
        {U'ğ', {"Q", "j"}, {"ɣ", "ɰ", "j"}},
        {U'h', {"h"}, {"h", "x"}},
        {U'ı', {"@"}, {"ɯ"}},
        {U'i', {"I", "i"}, {"ɪ", "i"}},
        {U'j', {"Z"}, {"ʒ"}},
        {U'k', {"k", "c"}, {"k", "c", "kʲ"}},
        {U'l', {"l", "L"}, {"l", "ɫ", "ʎ"}},
        {U'm', {"m"}, {"m"}},
        {U'n', {"n", "N"}, {"n", "ŋ"}},
        {U'o', {"o", "O"}, {"o", "ɔ"}},
        {U'ö', {"W", "W:"}, {"œ", "ø"}},
        {U'p', {"p"}, {"p", "pʰ"}},
        {U'r', {"R", "*"}, {"r", "ɾ", "ɾ̥"}},
        {U's', {"s"}, {"s"}},
        {U'ş', {"S"}, {"ʃ"}},
        {U't', {"t"}, {"t", "tʰ"}},
        {U'u', {"U", "u"}, {"ʊ", "u"}},
        {U'ü', {"Y", "y"}, {"ʏ", "y"}},
        {U'v', {"v"}, {"v", "ʋ"}},
        {U'y', {"j"}, {"j"}},
        {U'z', {"z"}, {"z"}},
    };
    ASSERT_EQ(cases.size(), kTurkishLetters.size());
    for (const auto& c : cases) {
        for (const auto& p : c.espeak) EXPECT_TRUE(reads_as(p, c.letter)) << "espeak " << p;
        for (const auto& p : c.ipa) EXPECT_TRUE(reads_as(p, c.letter)) << "ipa " << p;
    }
    // Distinct letters are not confused: the mnemonic of ç is not the one of c.
    EXPECT_FALSE(reads_as("tS", U'c'));
    EXPECT_FALSE(reads_as("dZ", U'ç'));
    EXPECT_FALSE(reads_as("c", U'c'));  // IPA c is the palatal k
    EXPECT_FALSE(reads_as("o", U'u'));
}

TEST(PhoneLabels, PausesStressAndLength) {
    for (const char* pause : {"", "_", "_:", "sil", "SIL", "sp", "spn", "<eps>"}) {
        EXPECT_TRUE(read_phone_label(pause).silence) << pause;
    }
    EXPECT_TRUE(read_phone_label("ˈa").letters == U"a");
    EXPECT_TRUE(read_phone_label("'E").letters == U"e");
    EXPECT_TRUE(read_phone_label("a:").long_vowel);
    EXPECT_TRUE(read_phone_label("oː").long_vowel);
    EXPECT_FALSE(read_phone_label("a").long_vowel);
    EXPECT_TRUE(read_phone_label("ʔ").known);
    EXPECT_TRUE(read_phone_label("ʔ").letters.empty());
    EXPECT_FALSE(read_phone_label("θ").known);
    EXPECT_FALSE(read_phone_label("merhaba").known);
}

TEST(PhoneLabels, EspeakMnemonicsBecomeIpa) {
    EXPECT_EQ(ipa_from_espeak_phoneme("tS"), "tʃ");
    EXPECT_EQ(ipa_from_espeak_phoneme("@"), "ɯ");
    EXPECT_EQ(ipa_from_espeak_phoneme("a:"), "aː");
    EXPECT_EQ(ipa_from_espeak_phoneme("_:"), "");
    // Every IPA spelling reads as the same letters as the mnemonic it came from.
    for (const char* m : {"a", "E", "&", "@", "I", "O", "W", "U", "Y", "dZ", "tS",
                          "J", "Q", "Z", "L", "R", "*", "S", "c", "j", "N"}) {
        EXPECT_EQ(read_phone_label(ipa_from_espeak_phoneme(m)).letters, read_phone_label(m).letters)
            << m;
    }
}

}  // namespace yuz
