// `yuz check SCENE|SCRIPT`: validates a scene (or a bare script), its script, its database and
// its head, and prints every problem as file:line:column: message. Exit 1 if any is an error.

#include <fmt/core.h>

#include <algorithm>
#include <cstdio>

#include "app/command.h"
#include "core/error.h"
#include "face/head_loader.h"
#include "scene/scene_animation.h"
#include "scene/scene_loader.h"

namespace yuz::app {

namespace {

struct CheckArgs {
    std::string input;
    bool ascii = false;
};

// The head must load, and every muscle the database moves must be one of the head's.
void check_head(const SceneDesc& scene, const SceneAnimation* anim, Diagnostics& diags) {
    const auto head_toml = scene.head / "head.toml";
    if (!std::filesystem::exists(head_toml)) {
        diags.error(FileLoc{head_toml.string(), 0, 0}, "the scene's head has no head.toml");
        return;
    }
    try {
        const Head head = load_head(scene.head);
        if (!anim) return;
        auto has = [&](const std::string& name) {
            return std::any_of(head.muscles.begin(), head.muscles.end(),
                               [&](const auto& m) { return m.name == name; });
        };
        for (const auto& name : anim->database.muscles)
            if (!has(name))
                diags.warning(
                    FileLoc{(scene.database / "muscles.toml").string(), 0, 0},
                    fmt::format("muscle '{}' is not in the head {}", name, scene.head.string()));
    } catch (const InputError& e) {
        diags.error(e.loc(), e.message());
    } catch (const std::exception& e) {
        diags.error(FileLoc{head_toml.string(), 0, 0}, e.what());
    }
}

int run_check(const CheckArgs& args) {
    Diagnostics diags;
    const auto encoding = args.ascii ? std::optional(ScriptEncoding::Ascii) : std::nullopt;
    if (auto scene = load_scene_or_script(args.input, encoding, diags, /*best_effort=*/true)) {
        auto anim = animate_scene(*scene, diags, SpeechAudio::TimesOnly);
        check_head(*scene, anim ? &*anim : nullptr, diags);
    }
    for (const auto& d : diags.items()) fmt::print("{}\n", d.str());
    if (diags.has_errors()) {
        fmt::print(stderr, "{}: {} error{}, {} warning{}\n", args.input, diags.error_count(),
                   diags.error_count() == 1 ? "" : "s", diags.warning_count(),
                   diags.warning_count() == 1 ? "" : "s");
        return 1;
    }
    return 0;
}

}  // namespace

void add_check_command(CLI::App& app, CommandSlot& slot) {
    auto args = std::make_shared<CheckArgs>();
    CLI::App* cmd = app.add_subcommand(
        "check", "Validate a scene or a script, its database and head; list every problem");
    cmd->add_option("input", args->input, "a scene (.toml) or a bare script (.txt)")->required();
    cmd->add_flag("--ascii", args->ascii,
                  "read the script in the thesis's ASCII encoding (C G I O U S = ç ğ ı ö ü ş)");
    cmd->callback([args, &slot] { slot.run = [args] { return run_check(*args); }; });
}

}  // namespace yuz::app
