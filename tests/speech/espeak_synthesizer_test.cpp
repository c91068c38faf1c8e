#include <gtest/gtest.h>

#include <thread>

#include "speech/espeak_synthesizer.h"
#include "speech/phone_labels.h"
#include "speech/wav_file.h"
#include "speech_test_util.h"

namespace yuz {

namespace {
// Words holding all 29 letters, most of them several times and in several places.
const char* kAllLetters =
    "abla cam çiçek dede fil gel dağ hoş ılık jale kol lale mum nane ölüm pul renk su şeker tuz "
    "uzun üzüm var yol zil";
}  // namespace

TEST(EspeakSynthesizer, EveryTurkishLetterGetsItsOwnPhone) {
    const SpokenText text = test::words(kAllLetters);
    const SynthesizedSpeech speech = synthesize_speech(text, {});
    EXPECT_EQ(speech.voice, "tr");
    const SpeechTiming t = timing_from_synthesis(text, speech, {});
    test::expect_well_formed(t, text.letter_count());

    const std::u32string letters = text.letters();
    std::u32string seen;
    for (std::size_t i = 0; i < letters.size(); ++i) {
        const char32_t l = letters[i];
        if (seen.find(l) == std::u32string::npos) seen.push_back(l);
        const std::string& phones = t.letters[i].phones;
        if (l == U'ğ') {
            // ğ after a vowel is silent: it holds the end of the lengthened vowel before it
            EXPECT_EQ(phones, "");
            EXPECT_EQ(t.letters[i].start, t.letters[i - 1].end());
            continue;
        }
        const std::string first = phones.substr(0, phones.find(' '));
        EXPECT_NE(read_phone_label(first).letters.find(l), std::u32string::npos)
            << "letter " << i << " (" << utf8_from_letters(std::u32string(1, l)) << ") heard as '"
            << phones << "'";
    }
    EXPECT_EQ(seen.size(), kTurkishLetters.size());
}

TEST(EspeakSynthesizer, ClipLengthIsTheAudioLength) {
    const SpokenText text = test::words("merhaba nasılsın? yeni araban nasıl?");
    const auto wav = test::output_dir("espeak") / "merhaba.wav";
    const SpeechTiming t = synthesize_to_wav(text, {}, wav);
    test::expect_well_formed(t, text.letter_count());
    EXPECT_EQ(t.audio, wav);
    const WavInfo info = read_wav_info(wav);
    EXPECT_EQ(info.channels, 1);
    EXPECT_EQ(info.bits_per_sample, 16);
    EXPECT_EQ(info.sample_rate, 22050);
    EXPECT_GT(info.frames, info.sample_rate);  // over a second of speech
    // The clip runs as many 25 fps frames as cover the audio: within one frame of it.
    const Ticks frame = ticks_per_frame(25);
    const Ticks frames = (t.duration + frame - 1) / frame;
    EXPECT_EQ(t.duration, info.duration());
    EXPECT_LT(frames * frame - info.duration(), frame);
    // The words are heard in the audio's middle, not squeezed at one end.
    EXPECT_LT(t.letters.back().end(), info.duration());
    EXPECT_GT(t.letters.back().end(), info.duration() * 3 / 4);
    EXPECT_LT(t.letters.front().start, info.duration() / 10);
}

// A question's pause: the words after "?" start after a gap no letter fills.
TEST(EspeakSynthesizer, PunctuationMakesAPause) {
    const SpokenText text = test::words("merhaba. nasılsın");
    const SpeechTiming t = timing_from_synthesis(text, synthesize_speech(text, {}), {});
    const Ticks gap = t.letters[7].start - t.letters[6].end();
    EXPECT_GT(gap, ticks_from_ms(100));
}

TEST(EspeakSynthesizer, DeterministicAcrossCallsAndThreads) {
    const SpokenText text = test::words("bugün hava çok güzel");
    const SynthesizedSpeech a = synthesize_speech(text, {});
    SynthesizedSpeech b, c;
    std::thread t1([&] { b = synthesize_speech(text, {}); });
    std::thread t2([&] { c = synthesize_speech(test::words("başka bir cümle"), {}); });
    t1.join();
    t2.join();
    EXPECT_EQ(a.samples, b.samples);
    const auto ta = timing_from_synthesis(text, a, {}), tb = timing_from_synthesis(text, b, {});
    ASSERT_EQ(ta.letters.size(), tb.letters.size());
    for (std::size_t i = 0; i < ta.letters.size(); ++i) {
        EXPECT_EQ(ta.letters[i].start, tb.letters[i].start);
        EXPECT_EQ(ta.letters[i].duration, tb.letters[i].duration);
    }
    EXPECT_NE(c.samples, a.samples);
}

TEST(EspeakSynthesizer, SlowerSpeechIsLonger) {
    const SpokenText text = test::words("yavaş konuş");
    EspeakOptions slow;
    slow.words_per_minute = 100;
    EXPECT_GT(synthesize_speech(text, slow).samples.size(),
              synthesize_speech(text, {}).samples.size() * 5 / 4);
}

TEST(EspeakSynthesizer, UnknownVoiceIsAnError) {
    EspeakOptions o;
    o.voice = "no-such-voice";
    EXPECT_THROW(synthesize_speech(test::words("ev"), o), std::runtime_error);
}

// MBROLA is optional: asking for it without it installed falls back to espeak-ng's own voice.
TEST(EspeakSynthesizer, MbrolaOnlyWhenInstalled) {
    EspeakOptions o;
    o.prefer_mbrola = true;
    const auto voices = installed_mbrola_turkish_voices();
    const SynthesizedSpeech s = synthesize_speech(test::words("ev"), o);
    EXPECT_EQ(s.voice, voices.empty() ? std::string("tr") : voices.front());
}

}  // namespace yuz
