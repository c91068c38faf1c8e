#include "schedule/clip.h"

#include <fmt/core.h>

#include <fstream>
#include <sstream>

#include "core/hash.h"
#include "face/head_loader.h"
#include "scene/scene_loader.h"
#include "schedule/clip_frames.h"

namespace yuz {

int Clip::first_frame() const { return kFirstClipFrame; }
int Clip::last_frame() const { return last_clip_frame(animation.timeline); }

namespace {

std::string file_bytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

Clip load_clip(const std::filesystem::path& scene_path, const ClipOverrides& overrides) {
    SceneDesc scene = load_scene(scene_path, overrides.encoding);
    if (overrides.spp) {
        if (*overrides.spp < 1) throw UsageError("--spp must be at least 1");
        scene.render.spp = *overrides.spp;
    }
    if (overrides.output) scene.output.directory = std::filesystem::absolute(*overrides.output);
    SceneAnimation animation = animate_scene(scene);
    Head head = load_head(scene.head);
    if (head.tongue) animation.timeline.use_rest_tongue(head.tongue->rest);
    auto color = std::make_unique<ColorPipeline>(scene.color);

    // The scene's bytes and the script it names (as resolved), plus pixel-changing overrides.
    std::string identity = file_bytes(scene_path) + "\n" + scene.script.text;
    identity += fmt::format("\nspp={}", scene.render.spp);
    std::string hash = fmt::format("{:08x}", murmur3_32(identity));
    std::filesystem::path audio = animation.audio;  // the speech the letters were timed by
    return Clip{std::move(scene), std::move(animation), std::move(head), std::move(color),
                std::move(audio), std::move(hash)};
}

}  // namespace yuz
