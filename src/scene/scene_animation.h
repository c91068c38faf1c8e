#pragma once
// A scene's animation: its script parsed and checked, its database read, its letters timed and
// its timeline built. This is what the render pipeline asks for the face state of each frame
// (or of each motion-blur time step: Timeline::state_at).

#include <filesystem>
#include <optional>

#include "core/error.h"
#include "database/database.h"
#include "scene/scene_desc.h"
#include "script/utterance.h"
#include "speech/speech_timing.h"
#include "timeline/timeline.h"

namespace yuz {

struct SceneAnimation {
    Database database;
    Utterance utterance;
    LetterTimes letter_times;  // the times the picture shows (the lip-sync lead applied)
    Timeline timeline;
    // Speech timing only: each letter's time in the audio, and the audio (for the movie).
    std::optional<SpeechTiming> audio_timing;
    std::filesystem::path audio;
};

// Where a scene with timing = "espeak" writes its speech: beside the frames, named after the
// frame pattern (frame.####.exr -> <output directory>/frame.wav).
std::filesystem::path speech_wav_path(const SceneDesc& scene);

// Whether a scene timed by espeak-ng writes its speech WAV (a render needs it for the movie;
// `yuz check` and `yuz timeline` only need the times and leave the output folder alone).
enum class SpeechAudio { Write, TimesOnly };

// Every problem (script, database, settings) goes to diags; empty if any is an error. With
// SpeechAudio::TimesOnly, `audio` is empty for espeak-ng timing.
std::optional<SceneAnimation> animate_scene(const SceneDesc& scene, Diagnostics& diags,
                                            SpeechAudio audio = SpeechAudio::Write);

// animate_scene that throws InputError for the first error.
SceneAnimation animate_scene(const SceneDesc& scene, SpeechAudio audio = SpeechAudio::Write);

}  // namespace yuz
