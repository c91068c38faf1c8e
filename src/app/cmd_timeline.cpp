// `yuz timeline SCENE|SCRIPT`: the frame-by-frame animation state of a scene or a bare script,
// as a readable table or as JSON (--json; the format is in README.md, "Scripts and timelines").

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "app/command.h"
#include "core/error.h"
#include "scene/scene_animation.h"
#include "scene/scene_loader.h"
#include "timeline/interpolation.h"

namespace yuz::app {

namespace {

struct TimelineArgs {
    std::string input;
    bool json = false;
    bool ascii = false;
};

// Six decimals: readable, and far below anything a face shows.
double tidy(double v) {
    const double r = std::round(v * 1e6) / 1e6;
    return r == 0 ? 0.0 : r;
}

nlohmann::ordered_json frame_json(const FrameSample& f, const std::vector<std::string>& muscles) {
    using nlohmann::ordered_json;
    ordered_json j;
    j["frame"] = f.frame + kFirstClipFrame;
    j["time"] = tidy(seconds_from_ticks(f.time));
    j["letter"] = f.letter ? ordered_json(letter_utf8(*f.letter)) : ordered_json(nullptr);
    j["keyframe"] = f.keyframe;
    ordered_json ex = ordered_json::object();
    for (Expression e : all_expressions()) ex[expression_name(e)] = f.tags.level(e);
    j["expressions"] = ex;
    ordered_json ov = ordered_json::object();
    ov["SMILE"] = f.tags.level(LevelOverlay::Smile);
    ov["EYEBROW"] = f.tags.level(LevelOverlay::Eyebrow);
    ov["EYEGAZE"] = {tidy(f.state.gaze_yaw_degrees), tidy(f.state.gaze_pitch_degrees)};
    ov["PUPILSIZE"] = f.state.pupil_diameter_mm ? ordered_json(tidy(*f.state.pupil_diameter_mm))
                                                : ordered_json(nullptr);
    ov["IRISSIZE"] = f.state.iris_diameter_mm ? ordered_json(tidy(*f.state.iris_diameter_mm))
                                              : ordered_json(nullptr);
    j["overlays"] = ov;
    j["blink"] = {{"left", tidy(f.state.blink_left)}, {"right", tidy(f.state.blink_right)}};
    j["jaw"] = tidy(f.state.jaw_degrees);
    ordered_json m = ordered_json::object();
    for (const auto& name : muscles) {
        auto it = f.state.muscles.find(name);
        m[name] = tidy(it == f.state.muscles.end() ? 0.0 : it->second);
    }
    for (const auto& [name, value] : f.state.muscles)
        if (!m.contains(name)) m[name] = tidy(value);
    j["muscles"] = m;
    return j;
}

void print_json(const SceneAnimation& anim) {
    using nlohmann::ordered_json;
    const Timeline& t = anim.timeline;
    ordered_json out;
    out["fps"] = t.fps();
    out["timing_source"] = t.timing_source();
    out["interpolation"] = interpolation_name(t.interpolation());
    out["duration"] = tidy(seconds_from_ticks(t.duration()));
    out["coarticulation"] = t.coarticulated() ? "cohen-massaro" : "none";
    if (!anim.audio.empty()) out["audio"] = anim.audio.string();
    ordered_json keys = ordered_json::array();
    const std::vector<LetterKey> letter_keys = t.letter_keys();
    for (std::size_t i = 0; i < letter_keys.size(); ++i) {
        const LetterKey& k = letter_keys[i];
        ordered_json key = {{"letter", letter_utf8(k.letter)},
                            {"time", tidy(seconds_from_ticks(k.time))}};
        // Timed from audio: when the letter is heard (the keyframe leads it, for lip sync).
        if (anim.audio_timing && i < anim.audio_timing->letters.size()) {
            const LetterTiming& heard = anim.audio_timing->letters[i];
            key["audio_start"] = tidy(seconds_from_ticks(heard.start));
            key["duration"] = tidy(seconds_from_ticks(heard.duration));
        }
        keys.push_back(key);
    }
    out["keyframes"] = keys;
    ordered_json frames = ordered_json::array();
    for (const FrameSample& f : t.frames()) frames.push_back(frame_json(f, anim.database.muscles));
    out["frames"] = frames;
    std::cout << out.dump(2) << "\n";
}

std::string active_levels(const TagState& s) {
    std::string out;
    for (Expression e : all_expressions())
        if (s.level(e) > 0)
            out += fmt::format("{}{} {}", out.empty() ? "" : ", ", expression_name(e), s.level(e));
    return out.empty() ? "-" : out;
}

std::string overlays(const FrameSample& f) {
    std::string out;
    auto add = [&](const std::string& s) { out += (out.empty() ? "" : ", ") + s; };
    for (LevelOverlay o : {LevelOverlay::Smile, LevelOverlay::Eyebrow})
        if (f.tags.level(o) > 0) add(fmt::format("{} {}", level_overlay_name(o), f.tags.level(o)));
    if (f.state.gaze_yaw_degrees != 0 || f.state.gaze_pitch_degrees != 0)
        add(fmt::format("gaze {:.1f},{:.1f}", f.state.gaze_yaw_degrees,
                        f.state.gaze_pitch_degrees));
    if (f.state.pupil_diameter_mm) add(fmt::format("pupil {:.2f}", *f.state.pupil_diameter_mm));
    if (f.state.iris_diameter_mm) add(fmt::format("iris {:.2f}", *f.state.iris_diameter_mm));
    return out.empty() ? "-" : out;
}

// The strongest contractions, so a reader sees what the face is doing.
std::string top_muscles(const FaceState& s) {
    std::vector<std::pair<std::string, double>> m(s.muscles.begin(), s.muscles.end());
    std::stable_sort(m.begin(), m.end(),
                     [](auto& a, auto& b) { return std::abs(a.second) > std::abs(b.second); });
    std::string out;
    for (std::size_t k = 0; k < m.size() && k < 3; ++k) {
        if (std::abs(m[k].second) < 5e-4) break;
        out += fmt::format("{}{} {:.3f}", out.empty() ? "" : ", ", m[k].first, m[k].second);
    }
    return out.empty() ? "-" : out;
}

void print_table(const SceneAnimation& anim) {
    const Timeline& t = anim.timeline;
    fmt::print("{} frames at {} fps, {:.3f} s, {} letters, timing: {}, interpolation: {}\n",
               t.frame_count(), t.fps(), seconds_from_ticks(t.duration()), t.letter_keys().size(),
               t.timing_source(), interpolation_name(t.interpolation()));
    fmt::print("{:>5}  {:>7}  {:<6}  {:>6}  {:>5}  {:>5}  {:<22}  {:<18}  {}\n", "frame", "time",
               "letter", "jaw", "lidL", "lidR", "expressions", "overlays", "strongest muscles");
    for (const FrameSample& f : t.frames()) {
        const std::string letter =
            f.letter ? letter_utf8(*f.letter) + (f.keyframe ? " *" : "") : (f.keyframe ? "*" : "-");
        // pad by characters, not bytes (Turkish letters are two bytes)
        const std::size_t chars = f.letter && static_cast<unsigned char>(letter[0]) >= 0x80 ? 1 : 0;
        fmt::print("{:>5}  {:>7.3f}  {:<{}}  {:>6.2f}  {:>5.2f}  {:>5.2f}  {:<22}  {:<18}  {}\n",
                   f.frame + kFirstClipFrame, seconds_from_ticks(f.time), letter, 6 + chars, f.state.jaw_degrees,
                   f.state.blink_left, f.state.blink_right, active_levels(f.tags), overlays(f),
                   top_muscles(f.state));
    }
}

int run_timeline(const TimelineArgs& args) {
    Diagnostics diags;
    const auto encoding = args.ascii ? std::optional(ScriptEncoding::Ascii) : std::nullopt;
    std::optional<SceneAnimation> anim;
    if (auto scene = load_scene_or_script(args.input, encoding, diags))
        anim = animate_scene(*scene, diags, SpeechAudio::TimesOnly);
    for (const auto& d : diags.items()) fmt::print(stderr, "{}\n", d.str());
    if (diags.has_errors() || !anim) return 1;
    if (args.json)
        print_json(*anim);
    else
        print_table(*anim);
    return 0;
}

}  // namespace

void add_timeline_command(CLI::App& app, CommandSlot& slot) {
    auto args = std::make_shared<TimelineArgs>();
    CLI::App* cmd = app.add_subcommand(
        "timeline", "Print the frame-by-frame animation state of a scene or a script");
    cmd->add_option("input", args->input, "a scene (.toml) or a bare script (.txt)")->required();
    cmd->add_flag("--json", args->json, "print JSON (fps, keyframes, frames) instead of a table");
    cmd->add_flag("--ascii", args->ascii,
                  "read the script in the thesis's ASCII encoding (C G I O U S = ç ğ ı ö ü ş)");
    cmd->callback([args, &slot] { slot.run = [args] { return run_timeline(*args); }; });
}

}  // namespace yuz::app
