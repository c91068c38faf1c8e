#pragma once
// A clip ready to render: the scene (with command-line overrides applied), its animation, the
// head and the colour pipeline, loaded once and shared by every frame. `yuz render`, the farm
// commands and the golden tests all start here.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "face/head.h"
#include "image/color_pipeline.h"
#include "scene/scene_animation.h"
#include "scene/scene_desc.h"

namespace yuz {

struct ClipOverrides {
    std::optional<ScriptEncoding> encoding;         // --ascii
    std::optional<int> spp;                         // --spp
    std::optional<std::filesystem::path> output;    // -o DIR
};

struct Clip {
    SceneDesc scene;
    SceneAnimation animation;
    Head head;
    std::unique_ptr<ColorPipeline> color;
    std::filesystem::path audio;  // the clip's speech (WAV) for the movie; empty: silent
    // Identifies what the pixels depend on: the scene file's bytes and the overrides that change
    // pixels (not the output folder). Written into each EXR and checked on resume.
    std::string scene_hash;

    int first_frame() const;
    int last_frame() const;
};

Clip load_clip(const std::filesystem::path& scene_path, const ClipOverrides& overrides = {});

}  // namespace yuz
