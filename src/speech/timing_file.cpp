#include "speech/timing_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "speech/audacity_labels.h"
#include "speech/letter_alignment.h"
#include "speech/wav_file.h"

namespace yuz {

namespace {

std::string lowercase_ascii(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](char c) {
        return static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    });
    return s;
}

// A tick or two of rounding between a file's seconds and the audio's samples is no error; a
// label more than a millisecond past the audio's end is.
constexpr Ticks kEndTolerance = kTicksPerSecond / 1000;

}  // namespace

SpeechTiming timing_from_labels(const SpokenText& text, const std::vector<TimedLabel>& labels,
                                TimingLabels kind, Ticks duration, std::string source,
                                const FileLoc& where) {
    for (const auto& l : labels) {
        if (l.end > duration + kEndTolerance) {
            throw InputError(
                l.loc, fmt::format("the label ends at {:.3f} s, after the audio's end at {:.3f} s",
                                   seconds_from_ticks(l.end), seconds_from_ticks(duration)));
        }
    }
    if (kind == TimingLabels::Auto) {
        kind = labels_spell_words(text, labels) ? TimingLabels::Words : TimingLabels::Phones;
    }
    SpeechTiming t;
    t.source = std::move(source) + (kind == TimingLabels::Words ? " (words)" : " (phones)");
    t.duration = duration;
    if (text.letter_count() > 0) {
        t.letters = kind == TimingLabels::Words
                        ? time_letters_from_words(text, labels, where)
                        : time_letters_from_phones(text, labels, UnknownPhones::Error, where);
    }
    for (auto& l : t.letters) {  // within tolerance: clip to the audio
        if (l.end() > duration) l.duration = std::max<Ticks>(1, duration - l.start);
    }
    return t;
}

const TextGridTier& select_textgrid_tier(const TextGrid& grid, const TimingFileOptions& options,
                                         const std::string& file) {
    std::vector<const TextGridTier*> candidates;
    for (const auto& tier : grid.tiers) {
        if (tier.intervals) candidates.push_back(&tier);
    }
    auto names = [&] {
        std::string list;
        for (const auto& tier : grid.tiers)
            list += (list.empty() ? "\"" : ", \"") + tier.name + "\"";
        return list.empty() ? std::string("none") : list;
    };
    if (!options.tier.empty()) {
        for (const auto* tier : candidates) {
            if (tier->name == options.tier) return *tier;
        }
        throw InputError(
            FileLoc{file, 0, 0},
            fmt::format("no interval tier named \"{}\" (tiers: {})", options.tier, names()));
    }
    if (candidates.empty())
        throw InputError(FileLoc{file, 0, 0}, fmt::format("no interval tier (tiers: {})", names()));
    for (const char* wanted : {"phone", "word"}) {
        for (const auto* tier : candidates) {
            if (lowercase_ascii(tier->name).find(wanted) != std::string::npos) return *tier;
        }
    }
    return *candidates.front();
}

SpeechTiming read_timing_file(const SpokenText& text, const std::filesystem::path& timing_file,
                              const std::filesystem::path& wav, const TimingFileOptions& options) {
    std::ifstream in(timing_file, std::ios::binary);
    if (!in) throw InputError(fmt::format("{}: cannot open the timing file", timing_file.string()));
    std::ostringstream buffer;
    buffer << in.rdbuf();
    const std::string bytes = buffer.str();
    const std::string file = timing_file.string();
    const FileLoc where{file, 0, 0};

    // Praat files say "ooTextFile" near the start (in UTF-8 or UTF-16: look for the letters).
    std::string head;
    for (char c : bytes.substr(0, 200)) {
        if (c != '\0') head.push_back(c);
    }
    const bool is_textgrid = head.find("ooTextFile") != std::string::npos;

    std::vector<TimedLabel> labels;
    Ticks file_end = 0;
    std::string source;
    if (is_textgrid) {
        const TextGrid grid = parse_textgrid(bytes, file);
        const TextGridTier& tier = select_textgrid_tier(grid, options, file);
        labels = tier.items;
        file_end = grid.end;
        source = fmt::format("textgrid {} tier \"{}\"", file, tier.name);
    } else {
        labels = parse_audacity_labels(bytes, file);
        for (const auto& l : labels) file_end = std::max(file_end, l.end);
        source = fmt::format("audacity labels {}", file);
    }
    SpeechTiming t;
    if (wav.empty()) {
        t = timing_from_labels(text, labels, options.labels, file_end, source, where);
    } else {
        const WavInfo info = read_wav_info(wav);
        t = timing_from_labels(text, labels, options.labels, info.duration(), source, where);
        t.audio = wav;
    }
    return t;
}

}  // namespace yuz
