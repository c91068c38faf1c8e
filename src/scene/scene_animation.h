#pragma once
// A scene's animation: its script parsed and checked, its database read, its letters timed and
// its timeline built. This is what the render pipeline asks for the face state of each frame
// (or of each motion-blur time step: Timeline::state_at).

#include <optional>

#include "core/error.h"
#include "database/database.h"
#include "scene/scene_desc.h"
#include "script/utterance.h"
#include "timeline/timeline.h"

namespace yuz {

struct SceneAnimation {
    Database database;
    Utterance utterance;
    LetterTimes letter_times;
    Timeline timeline;
};

// Every problem (script, database, settings) goes to diags; empty if any is an error.
std::optional<SceneAnimation> animate_scene(const SceneDesc& scene, Diagnostics& diags);

// animate_scene that throws InputError for the first error.
SceneAnimation animate_scene(const SceneDesc& scene);

}  // namespace yuz
