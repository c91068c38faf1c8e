#include "scene/scene_animation.h"

#include <fmt/core.h>

#include <stdexcept>

#include "script/parser.h"
#include "speech/espeak_synthesizer.h"
#include "speech/lip_sync.h"
#include "speech/script_words.h"
#include "speech/timing_file.h"
#include "timeline/coarticulation.h"
#include "timeline/speech_letter_times.h"

namespace yuz {

std::filesystem::path speech_wav_path(const SceneDesc& scene) {
    std::string stem = scene.output.pattern.substr(0, scene.output.pattern.find('#'));
    while (!stem.empty() && (stem.back() == '.' || stem.back() == '_' || stem.back() == '-'))
        stem.pop_back();
    if (stem.empty() || stem.find('/') != std::string::npos) stem = "speech";
    return scene.output.directory / (stem + ".wav");
}

namespace {

// The letter times heard in the audio, from espeak-ng or from the scene's timing file; empty
// (with the problem in diags) if they cannot be had.
std::optional<SpeechTiming> speech_timing(const SceneDesc& scene, const ParsedScript& parsed,
                                          SpeechAudio audio, Diagnostics& diags) {
    const AnimationDesc& a = scene.animation;
    const SpokenText text = spoken_text_from_script(parsed);
    try {
        if (a.timing == "espeak") {
            EspeakOptions options;
            options.voice = a.voice;
            if (audio == SpeechAudio::TimesOnly)
                return timing_from_synthesis(text, synthesize_speech(text, options), {});
            const auto wav = speech_wav_path(scene);
            std::filesystem::create_directories(wav.parent_path());
            return synthesize_to_wav(text, options, wav);
        }
        return read_timing_file(text, a.timing_file, a.audio);
    } catch (const InputError& e) {
        diags.error(e.loc().file.empty() ? a.timing_file_loc : e.loc(), e.message());
    } catch (const std::exception& e) {
        diags.error(a.timing_loc, e.what());
    }
    return std::nullopt;
}

}  // namespace

std::optional<SceneAnimation> animate_scene(const SceneDesc& scene, Diagnostics& diags,
                                            SpeechAudio audio_output) {
    const std::size_t before = diags.error_count();
    const AnimationDesc& a = scene.animation;
    auto db = load_database(scene.database, diags);
    const ParsedScript parsed =
        parse_script(scene.script.text, scene.script.origin, scene.script.encoding, diags);
    Utterance utterance = make_utterance(parsed, diags);
    if (utterance.letter_count() == 0 && !scene.script.origin.file.empty())
        diags.warning(scene.script.origin, "the script has no letters to say");
    std::optional<CoarticulationModel> model;
    if (a.coarticulation == "cohen-massaro")
        model = load_coarticulation_model(default_coarticulation_file(), diags);
    else if (a.coarticulation != "none")
        diags.error(a.coarticulation_loc,
                    fmt::format("coarticulation model '{}' is not available (known: none, "
                                "cohen-massaro)",
                                a.coarticulation));
    if (a.timing != "fixed" && a.timing != "espeak" && a.timing != "file")
        diags.error(a.timing_loc,
                    fmt::format("letter timing '{}' is not available (known: fixed, espeak, file)",
                                a.timing));
    if (diags.error_count() != before || !db) return std::nullopt;

    std::optional<SpeechTiming> heard;
    LetterTimes times;
    if (a.timing == "fixed") {
        times = fixed_rate_letter_times(utterance, a);
    } else {
        heard = speech_timing(scene, parsed, audio_output, diags);
        if (!heard) return std::nullopt;
        const Ticks lead = ticks_from_ms(a.picture_lead_ms);
        times = letter_times_from_speech(picture_timing(*heard, lead));
        try {
            check_letter_times(utterance, times);
        } catch (const std::invalid_argument& e) {
            diags.error(a.timing_loc,
                        fmt::format("the speech timing does not fit the script: {}", e.what()));
            return std::nullopt;
        }
    }
    Timeline timeline = model ? build_timeline(utterance, *db, a, times, *model)
                              : build_timeline(utterance, *db, a, times);
    std::filesystem::path audio = heard ? heard->audio : std::filesystem::path{};
    return SceneAnimation{std::move(*db),      std::move(utterance), std::move(times),
                          std::move(timeline), std::move(heard),     std::move(audio)};
}

SceneAnimation animate_scene(const SceneDesc& scene, SpeechAudio audio) {
    Diagnostics diags;
    auto anim = animate_scene(scene, diags, audio);
    diags.throw_if_errors();
    return std::move(*anim);
}

}  // namespace yuz
