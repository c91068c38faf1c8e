#include "image/frame_output.h"

#include <algorithm>

#include "image/exr_frame.h"
#include "image/frame_paths.h"
#include "image/movie.h"
#include "image/preview.h"

namespace yuz {

FrameOutputSettings frame_output_settings(const SceneDesc& scene, std::string scene_hash,
                                          std::string version) {
    FrameOutputSettings settings;
    settings.output = scene.output;
    settings.graded_exr = scene.color.graded_exr;
    settings.fps = scene.animation.fps;
    settings.scene_hash = std::move(scene_hash);
    settings.version = std::move(version);
    return settings;
}

void keep_requested_layers(FrameBuffer& frame, const OutputDesc& output) {
    auto requested = [&](const std::string& layer) {
        std::string family = layer;
        if (auto underscore = layer.find('_'); underscore != std::string::npos)
            family = layer.substr(0, underscore);  // diffuse_face -> diffuse
        return std::find(output.aovs.begin(), output.aovs.end(), family) != output.aovs.end();
    };
    std::erase_if(frame.aovs, [&](const AovLayer& l) { return !requested(l.name); });
    if (!output.cryptomatte) frame.cryptomattes.clear();
}

WrittenFrame write_frame_outputs(const FrameBuffer& frame, const FrameOutputSettings& settings,
                                 const ColorPipeline& color) {
    ExrFrameInfo info;
    info.fps = settings.fps;
    info.working_space = color.working_space();
    info.chromaticities = color.working_chromaticities();
    info.scene_hash = settings.scene_hash;
    info.version = settings.version;

    WrittenFrame written;
    written.exr = frame_path(settings.output, frame.frame);
    written.notes = write_exr_frame(written.exr, frame, settings.output, info).notes;

    if (settings.graded_exr) {
        FrameBuffer graded = frame;
        color.grade_scene_linear(graded.beauty.data(), graded.beauty.size() / 4);
        // Colour AOVs (light passes) are graded alike so they still add up to the beauty;
        // data layers carry no colour.
        for (auto& aov : graded.aovs)
            if (!aov.is_data && aov.channels.size() == 3) {
                std::vector<float> rgba;
                rgba.reserve(aov.pixels.size() / 3 * 4);
                for (std::size_t i = 0; i + 2 < aov.pixels.size(); i += 3)
                    rgba.insert(rgba.end(),
                                {aov.pixels[i], aov.pixels[i + 1], aov.pixels[i + 2], 1});
                color.grade_scene_linear(rgba.data(), rgba.size() / 4);
                for (std::size_t p = 0; p < rgba.size() / 4; ++p)
                    for (int c = 0; c < 3; ++c) aov.pixels[p * 3 + c] = rgba[p * 4 + c];
            }
        info.graded = true;
        written.graded_exr = graded_frame_path(settings.output, frame.frame);
        write_exr_frame(*written.graded_exr, graded, settings.output, info);
    }
    if (settings.output.png_previews || settings.output.movie) {
        written.preview = preview_frame_path(settings.output, frame.frame);
        write_png_preview(*written.preview, frame, color);
    }
    return written;
}

std::filesystem::path make_preview_movie(const OutputDesc& output, int first_frame, int frame_count,
                                         int fps, const std::filesystem::path& audio) {
    MovieRequest request;
    request.frames = preview_sequence_pattern(output);
    request.first_frame = first_frame;
    request.frame_count = frame_count;
    request.fps = fps;
    request.audio = audio;
    request.output = movie_path(output);
    make_movie(request);
    return request.output;
}

ExpectedFrame expected_frame(const FrameBuffer& layout, int frame, const std::string& scene_hash) {
    return {layout.width, layout.height, frame, exr_channel_names(layout), scene_hash};
}

}  // namespace yuz
