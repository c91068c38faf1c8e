#include <gtest/gtest.h>

#include <fstream>

#include "speech/espeak_synthesizer.h"
#include "speech/phone_labels.h"
#include "speech/timing_file.h"
#include "speech/wav_file.h"
#include "speech_test_util.h"

namespace yuz {

namespace {
void write_text(const std::filesystem::path& p, const std::string& s) {
    std::ofstream(p, std::ios::binary) << s;
}
}  // namespace

// What a forced aligner would write for espeak-ng's own audio: its phones in IPA, with its times.
// Timing the script by that TextGrid must give exactly the letter times espeak-ng's events give.
TEST(TimingFile, TextGridOfTheSameTimesGivesTheSameLetterTiming) {
    const SpokenText text = test::words("merhaba nasılsın? yeni araban nasıl? dağ yoğurt değil");
    const auto dir = test::output_dir("timing_file");
    const SynthesizedSpeech speech = synthesize_speech(text, {});
    write_wav_mono16(dir / "speech.wav", speech.samples, speech.sample_rate);
    const SpeechTiming from_espeak = timing_from_synthesis(text, speech, dir / "speech.wav");

    TextGrid grid;
    grid.end = from_espeak.duration;
    TextGridTier words{"words", true, 0, grid.end, {{"", 0, grid.end, {}}}, {}};
    TextGridTier phones{"phones", true, 0, grid.end, {}, {}};
    Ticks t = 0;
    for (const auto& p : speech.phonemes) {
        if (p.start > t) phones.items.push_back({"", t, p.start, {}});
        phones.items.push_back({ipa_from_espeak_phoneme(p.label), p.start, p.end, {}});
        t = p.end;
    }
    if (t < grid.end) phones.items.push_back({"", t, grid.end, {}});
    grid.tiers = {words, phones};  // the phone tier is chosen although it comes second
    write_textgrid(dir / "speech.TextGrid", grid);

    const SpeechTiming from_grid =
        read_timing_file(text, dir / "speech.TextGrid", dir / "speech.wav");
    EXPECT_NE(from_grid.source.find("tier \"phones\" (phones)"), std::string::npos)
        << from_grid.source;
    EXPECT_EQ(from_grid.duration, from_espeak.duration);
    EXPECT_EQ(from_grid.audio, dir / "speech.wav");
    ASSERT_EQ(from_grid.letters.size(), from_espeak.letters.size());
    for (std::size_t i = 0; i < from_grid.letters.size(); ++i) {
        EXPECT_EQ(from_grid.letters[i].start, from_espeak.letters[i].start) << "letter " << i;
        EXPECT_EQ(from_grid.letters[i].duration, from_espeak.letters[i].duration) << "letter " << i;
    }
}

TEST(TimingFile, AudacityWordLabels) {
    const auto dir = test::output_dir("timing_file");
    write_text(dir / "words.txt", "0.1\t0.34\tBu\n0.4\t0.64\tev\n");
    const SpokenText text = test::words("bu ev");
    const SpeechTiming t = read_timing_file(text, dir / "words.txt", {});
    EXPECT_NE(t.source.find("(words)"), std::string::npos);
    test::expect_well_formed(t, 4);
    EXPECT_EQ(t.duration, ticks_from_seconds(0.64));  // no recording named: the labels' end
    EXPECT_EQ(t.letters[2].start, ticks_from_seconds(0.4));
}

TEST(TimingFile, AudacityPhoneLabelsAgainstARecording) {
    const auto dir = test::output_dir("timing_file");
    write_wav_mono16(dir / "one.wav", std::vector<std::int16_t>(22050, 0), 22050);
    write_text(dir / "phones.txt", "0.1\t0.2\tk\n0.2\t0.45\tɔ\n0.45\t0.6\tɫ\n");
    const SpeechTiming t =
        read_timing_file(test::words("kol"), dir / "phones.txt", dir / "one.wav");
    EXPECT_EQ(t.duration, kTicksPerSecond);
    EXPECT_EQ(t.letters[1].start, ticks_from_seconds(0.2));
    EXPECT_EQ(t.letters[1].phones, "ɔ");

    // A label past the end of the recording names its line.
    write_text(dir / "late.txt", "0.1\t0.2\tk\n0.2\t0.45\tɔ\n0.45\t1.6\tɫ\n");
    EXPECT_EQ(test::input_error_of(
                  [&] { read_timing_file(test::words("kol"), dir / "late.txt", dir / "one.wav"); }),
              (dir / "late.txt").string() +
                  ":3:10: the label ends at 1.600 s, after the audio's end at 1.000 s");
}

TEST(TimingFile, NamedTierMustExist) {
    const auto dir = test::output_dir("timing_file");
    TextGrid grid;
    grid.end = kTicksPerSecond;
    grid.tiers.push_back(TextGridTier{"words", true, 0, grid.end, {{"ev", 0, grid.end, {}}}, {}});
    write_textgrid(dir / "words.TextGrid", grid);
    TimingFileOptions o;
    o.tier = "phones";
    EXPECT_EQ(test::input_error_of(
                  [&] { read_timing_file(test::words("ev"), dir / "words.TextGrid", {}, o); }),
              (dir / "words.TextGrid").string() +
                  ": no interval tier named \"phones\" (tiers: \"words\")");
    o.tier = "words";
    const SpeechTiming t = read_timing_file(test::words("ev"), dir / "words.TextGrid", {}, o);
    EXPECT_EQ(t.letters.size(), 2u);
}

TEST(TimingFile, RecordingMustBeAWav) {
    const auto dir = test::output_dir("timing_file");
    write_text(dir / "not.wav", "hello, this is text");
    write_text(dir / "w.txt", "0\t0.5\tev\n");
    EXPECT_EQ(test::input_error_of(
                  [&] { read_timing_file(test::words("ev"), dir / "w.txt", dir / "not.wav"); }),
              (dir / "not.wav").string() + ": not a RIFF WAVE file");
}

}  // namespace yuz
