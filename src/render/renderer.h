#pragma once
// Renders frames of posed heads into FrameBuffers. A Renderer keeps the ray-tracing kernel
// between frames (so a frame whose pose changed little refits the previous tree) and the
// environment images it has loaded. Each pixel's samples depend only on (seed, frame, pixel,
// sample index) and are summed in sample order, so the frame is bit-identical whatever the
// thread count.
//
//   Renderer renderer;
//   std::vector<PosedHead> poses = ...;          // at motion_times(scene.render, t, fps)
//   FrameBuffer fb = renderer.render_frame(poses, scene, frame_number, {});

#include <cstdint>
#include <cstdio>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec2.hpp>

#include "accel/accel_scene.h"
#include "core/frame_buffer.h"
#include "face/posed_head.h"
#include "render/frame_scene.h"
#include "render/integrator.h"
#include "scene/scene_desc.h"

namespace yuz::render {

// The layers beside the beauty a frame computes, allocates and returns: the scene's
// `[output] aovs` and `cryptomatte`. Light layers ("diffuse", "specular": one per part) are
// most of a frame's memory and of a camera hit's bookkeeping, so a frame nobody asked them
// of does neither.
struct LayerRequest {
    bool albedo = true, normal = true, position = true, depth = true;
    bool diffuse = true, specular = true;  // diffuse_<part>, specular_<part>
    bool cryptomatte = true;

    static LayerRequest from(const OutputDesc& output);
    static LayerRequest beauty_only() { return {false, false, false, false, false, false, false}; }
    bool light_layers() const { return diffuse || specular; }
};

struct RenderOptions {
    int threads = 0;  // 0: every core
    int tile_size = 16;
    std::optional<glm::ivec2> debug_pixel;  // render only this pixel, logging its paths
    std::FILE* debug_log = stderr;
    Strategy strategy = Strategy::Mis;
    // Benchmark only: keep the rays of the first `record_samples` samples of every pixel.
    int record_samples = 0;
    std::vector<RecordedRay>* recorded = nullptr;
};

struct BadSample {
    int x = 0, y = 0, sample = 0;
};

struct RenderStats {
    std::uint64_t paths = 0, rays = 0, bad_samples = 0;
    std::vector<BadSample> first_bad;  // up to 8, in pixel order
    accel::BuildStats build;
    double scene_seconds = 0;   // FrameScene from the poses
    double render_seconds = 0;  // tracing only
};

class Renderer {
  public:
    explicit Renderer(accel::AccelOptions accel_options = {});

    // Freezes the frame (scene and tree); render() then draws it, as often as wanted.
    // The layers are those scene.output asks for.
    void prepare(std::span<const PosedHead> poses, const SceneDesc& scene);
    void prepare(FrameScene scene, const CameraDesc& camera, const RenderDesc& render,
                 const LayerRequest& layers = {});
    FrameBuffer render(int frame, const RenderOptions& options = {});

    FrameBuffer render_frame(std::span<const PosedHead> poses, const SceneDesc& scene, int frame,
                             const RenderOptions& options = {});

    const RenderStats& stats() const { return stats_; }
    const FrameScene& scene() const { return scene_; }
    const accel::AccelScene& accel() const { return accel_; }

  private:
    accel::AccelScene accel_;
    EnvironmentCache environments_;
    FrameScene scene_;
    CameraDesc camera_;
    RenderDesc render_;
    LayerRequest layers_;
    RenderStats stats_;
};

// A frame of zeroed pixels (Z: no depth) with the layers the renderer writes for `scene`:
// beauty, then the requested AOVs, per-part light layers and Cryptomatte layers, in that
// order. With zero pixels, what resume checks files against.
FrameBuffer make_frame_layout(const FrameScene& scene, int width, int height, int frame,
                              const LayerRequest& layers = {});

// "a b c" message lines for bad samples, ending with the --debug-pixel repro hint.
std::string describe_bad_samples(const RenderStats& stats);

}  // namespace yuz::render
