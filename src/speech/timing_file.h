#pragma once
// Letter times from a recorded WAV and a timing file for it: a Praat TextGrid or an Audacity
// label track, with phone or word labels, as a forced aligner (e.g. the Montreal Forced Aligner)
// writes them. The file's kind is recognised from its contents.

#include <filesystem>
#include <string>
#include <vector>

#include "speech/speech_timing.h"
#include "speech/spoken_text.h"
#include "speech/textgrid.h"

namespace yuz {

enum class TimingLabels { Auto, Phones, Words };

struct TimingFileOptions {
    TimingLabels labels = TimingLabels::Auto;  // Auto: words if the labels spell the script's words
    std::string tier;  // TextGrid tier to use; empty: a tier named like "phones", else "words",
                       // else the first
};

// Letter times from labels; `duration` is the clip's length (the audio's). A label past the
// end of the audio is an InputError at its place.
SpeechTiming timing_from_labels(const SpokenText& text, const std::vector<TimedLabel>& labels,
                                TimingLabels kind, Ticks duration, std::string source,
                                const FileLoc& where);

// The tier of `grid` that `options` selects (an InputError naming the tiers if there is none).
const TextGridTier& select_textgrid_tier(const TextGrid& grid, const TimingFileOptions& options,
                                         const std::string& file);

// Reads `timing_file` (TextGrid or Audacity labels) and times `text` by it. `wav` is the
// recording the file describes: its length is the clip's; if empty, the file's end is used.
SpeechTiming read_timing_file(const SpokenText& text, const std::filesystem::path& timing_file,
                              const std::filesystem::path& wav,
                              const TimingFileOptions& options = {});

}  // namespace yuz
