#pragma once
// Coarticulation by dominance functions (Cohen and Massaro, "Modeling coarticulation in
// synthetic visual speech", 1993): an alternative to the thesis's keyframe-per-letter
// interpolation in which each letter pulls the face towards its posture with a strength that
// rises towards the letter's time and falls after it, and each parameter at time t is the
// dominance-weighted mean of all the letters' targets:
//
//     D_i(t) = alpha * exp(-theta * |tau|^c),   tau = t - peak_i in milliseconds,
//              theta = the anticipation rate before the peak, the carry-over rate after it;
//     value(t) = sum_i D_i(t) * T_i / sum_i D_i(t).
//
// The rates depend on the letter's visual class (Table 6.2) and on the articulator: the lips
// (all muscles), the jaw and the tongue. Vowels dominate the lips and consonants made with the
// tongue barely do, so the lips round through the consonants of `kol`, stay spread through
// those of `bit`, and a consonant between vowels takes its neighbours' shape. Where a sound
// needs an articulator exactly (the closed lips of b m p, the lower lip on the upper teeth of
// f v), its class marks that group `exact`: the group's value is blended towards the letter's
// own target inside a short window and equals it exactly at the letter's time.
//
// All values are in data/database/coarticulation.toml. The model is a pure function of its
// targets and the time: the same targets give the same face at any tick, on any thread.

#include <array>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/ticks.h"
#include "database/database.h"
#include "database/pose.h"
#include "script/letters.h"
#include "script/utterance.h"
#include "timeline/letter_times.h"

namespace yuz {

enum class Articulator { Lips, Jaw, Tongue };
inline constexpr int kArticulatorCount = 3;
const char* articulator_key(Articulator a);  // "lips", "jaw", "tongue"

struct DominanceRates {
    double dominance = 1;     // alpha: the strength at the peak
    double anticipation = 0;  // theta before the peak, per ms^exponent: how early it is felt
    double carryover = 0;     // theta after the peak: how long it lingers
    double exponent = 1;      // c
};

struct CoarticulationClass {
    std::array<DominanceRates, kArticulatorCount> rates;  // by Articulator
    std::array<bool, kArticulatorCount> exact{};          // reached exactly at the letter's time
};

struct CoarticulationModel {
    std::array<CoarticulationClass, kVisualClassCount> classes;  // by VisualClass
    CoarticulationClass rest;  // pause targets (the rest mouth between words)
    // Half-width of the window in which an exact articulator is pulled to its target; it
    // shrinks to half the distance to the neighbouring letters when they are closer.
    double exact_window_ms = 40;
    // A silence at least this long (between words, or before the first and after the last
    // letter) gets a rest target in its middle; shorter gaps are not seen as pauses.
    double rest_pause_ms = 150;

    const CoarticulationClass& of(std::optional<VisualClass> c) const {
        return c ? classes[static_cast<int>(*c)] : rest;
    }
};

// One target: a posture the face is pulled towards, peaking at `peak`. For ğ, pass the
// posture and class of the vowel it lengthens; for a pause, the rest posture and no class.
struct ArticulationTarget {
    Pose posture;
    std::optional<VisualClass> visual_class;
    Ticks peak = 0;
};

// The mouth at time t. `targets` must be in order of their peaks (equal peaks allowed).
// Empty targets give the rest pose.
Pose coarticulated_pose(const CoarticulationModel& model,
                        std::span<const ArticulationTarget> targets, Ticks t);

// The targets of an utterance with its letter times: each letter's posture from the database at
// its keyframe time (ğ holds the letter before it), and the rest mouth in the middle of every
// silence of at least model.rest_pause_ms, including the clip's lead-in and lead-out.
std::vector<ArticulationTarget> articulation_targets(const CoarticulationModel& model,
                                                     const Utterance& utterance,
                                                     const LetterTimes& times, const Database& db);

// data_dir()/database/coarticulation.toml.
std::filesystem::path default_coarticulation_file();

// Reads a model, reporting every problem (file:line:column) in `diags`; empty on error.
std::optional<CoarticulationModel> load_coarticulation_model(const std::filesystem::path& path,
                                                             Diagnostics& diags);

}  // namespace yuz
