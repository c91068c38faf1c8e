#include <gtest/gtest.h>

#include "script/parser.h"
#include "script/utterance.h"
#include "speech/espeak_synthesizer.h"
#include "speech/script_words.h"
#include "speech_test_util.h"

namespace yuz {

// The script's letters, numbers spelled as the script module reads them, tags ignored (even
// inside a word), punctuation kept for the synthesizer; letter k is the utterance's k-th letter.
TEST(ScriptWords, WordsOfATaggedScriptWithDigits) {
    Diagnostics diags;
    const ParsedScript script =
        parse_script("\\b{HAPPINESS 3}mer\\b{EYEBROW 8}haba, 42 kişi?\\e{HAPPINESS -1}",
                     FileLoc{"s", 1, 1}, ScriptEncoding::Utf8, diags);
    ASSERT_FALSE(diags.has_errors());
    const SpokenText text = spoken_text_from_script(script);
    EXPECT_EQ(synthesizer_text(text), "merhaba, kırk iki kişi?");
    const Utterance utterance = make_utterance(script, diags);
    EXPECT_EQ(text.letter_count(), utterance.letter_count());

    const SpeechTiming t = timing_from_synthesis(text, synthesize_speech(text, {}), {});
    test::expect_well_formed(t, utterance.letter_count());
}

// After a sentence ends the next word is capitalized for the synthesizer, else espeak-ng reads
// "." as an abbreviation and makes no pause.
TEST(ScriptWords, SentenceEndsReachTheSynthesizer) {
    EXPECT_EQ(synthesizer_text(test::words("merhaba. ılık iyi! evet")), "merhaba. Ilık iyi! Evet");
}

}  // namespace yuz
