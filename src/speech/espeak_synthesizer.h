#pragma once
// Speech audio from espeak-ng, with its phoneme events as the timing.
//
// espeak-ng keeps all its state in globals and carries some of it from one utterance to the
// next: the same text synthesized twice in one process differs after a few hundred samples.
// So each synthesis forks a child that starts espeak-ng afresh (reseeding the C library's rand(),
// which espeak-ng uses for noise), synthesizes, and sends the samples and events back over a
// pipe; the parent never starts espeak-ng itself. Same text and options, same samples and
// times, whatever ran before; and two clips can be synthesized at once, each in its own child.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "speech/speech_timing.h"
#include "speech/spoken_text.h"

namespace yuz {

struct EspeakOptions {
    std::string voice = "tr";    // an espeak-ng voice name; "mb-tr1" or "mb-tr2" need MBROLA
    bool prefer_mbrola = false;  // use an installed Turkish MBROLA voice instead of `voice`
    int words_per_minute =
        150;         // espeak-ng's default is 175; a little slower reads better on a face
    int pitch = 50;  // 0..100
};

struct SynthesizedSpeech {
    std::vector<std::int16_t> samples;  // mono
    int sample_rate = 0;
    std::string voice;                 // the voice actually used
    std::vector<TimedLabel> phonemes;  // espeak-ng's mnemonics; each ends where the next begins
};

// The Turkish MBROLA voices ("mb-tr1", "mb-tr2") whose espeak-ng voice file, MBROLA database and
// `mbrola` program are all installed; usually none (MBROLA is never required).
std::vector<std::string> installed_mbrola_turkish_voices();

// Synthesizes `text`. Throws std::runtime_error if espeak-ng cannot start, lacks the voice or
// fails.
SynthesizedSpeech synthesize_speech(const SpokenText& text, const EspeakOptions& options);

// Letter times from a synthesis of `text` (its phoneme events lined up with the letters).
SpeechTiming timing_from_synthesis(const SpokenText& text, const SynthesizedSpeech& speech,
                                   const std::filesystem::path& audio);

// Synthesizes `text`, writes the audio to `wav` (mono 16-bit PCM, atomically) and times it.
SpeechTiming synthesize_to_wav(const SpokenText& text, const EspeakOptions& options,
                               const std::filesystem::path& wav);

}  // namespace yuz
