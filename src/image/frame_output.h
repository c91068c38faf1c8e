#pragma once
// Everything written for one finished frame: the scene-linear EXR (always), the graded EXR
// (when asked) and the PNG preview (when asked, or when a movie will be made of them).
// Thread safe: frames in flight may be written at once.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/frame_buffer.h"
#include "image/color_pipeline.h"
#include "image/frame_check.h"
#include "scene/scene_desc.h"

namespace yuz {

struct FrameOutputSettings {
    OutputDesc output;
    bool graded_exr = false;  // ColorDesc::graded_exr
    int fps = 25;
    std::string scene_hash;
    std::string version;
};

struct WrittenFrame {
    std::filesystem::path exr;
    std::optional<std::filesystem::path> graded_exr, preview;
    std::vector<std::string> notes;
};

// The settings a scene asks for (its output table, color.graded_exr, animation.fps).
FrameOutputSettings frame_output_settings(const SceneDesc& scene, std::string scene_hash,
                                          std::string version);

// Drops the layers the scene did not ask for: AOVs not in output.aovs ("diffuse" and
// "specular" stand for every diffuse_<part> / specular_<part> layer), and the Cryptomatte
// layers when output.cryptomatte is off.
void keep_requested_layers(FrameBuffer& frame, const OutputDesc& output);

WrittenFrame write_frame_outputs(const FrameBuffer& frame, const FrameOutputSettings& settings,
                                 const ColorPipeline& color);

// The preview movie of frames [first_frame, first_frame + frame_count) from their PNG previews,
// at `fps`, with `audio` (a WAV; empty for none) muxed in. See image/movie.h for errors.
std::filesystem::path make_preview_movie(const OutputDesc& output, int first_frame, int frame_count,
                                         int fps, const std::filesystem::path& audio = {});

// What a complete frame `frame` looks like on disk, for resume (layout: a FrameBuffer with
// the renderer's AOV and Cryptomatte layers; its pixels are not read).
ExpectedFrame expected_frame(const FrameBuffer& layout, int frame, const std::string& scene_hash);

}  // namespace yuz
