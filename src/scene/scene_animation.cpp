#include "scene/scene_animation.h"

#include <fmt/core.h>

#include "script/parser.h"

namespace yuz {

std::optional<SceneAnimation> animate_scene(const SceneDesc& scene, Diagnostics& diags) {
    const std::size_t before = diags.error_count();
    const AnimationDesc& a = scene.animation;
    auto db = load_database(scene.database, diags);
    const ParsedScript parsed =
        parse_script(scene.script.text, scene.script.origin, scene.script.encoding, diags);
    Utterance utterance = make_utterance(parsed, diags);
    if (utterance.letter_count() == 0 && !scene.script.origin.file.empty())
        diags.warning(scene.script.origin, "the script has no letters to say");
    if (a.coarticulation != "none")
        diags.error(a.coarticulation_loc,
                    fmt::format("coarticulation model '{}' is not available (known: none)",
                                a.coarticulation));
    if (a.timing != "fixed")
        diags.error(a.timing_loc,
                    fmt::format("letter timing '{}' is not available (known: fixed)", a.timing));
    if (diags.error_count() != before || !db) return std::nullopt;
    LetterTimes times = fixed_rate_letter_times(utterance, a);
    Timeline timeline = build_timeline(utterance, *db, a, times);
    return SceneAnimation{std::move(*db), std::move(utterance), std::move(times),
                          std::move(timeline)};
}

SceneAnimation animate_scene(const SceneDesc& scene) {
    Diagnostics diags;
    auto anim = animate_scene(scene, diags);
    diags.throw_if_errors();
    return std::move(*anim);
}

}  // namespace yuz
