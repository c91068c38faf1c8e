#pragma once
// The frames of a clip as scheduler jobs: a frame poses the head at the shutter's motion steps
// (from the timeline), freezes them into the ray-tracing scene, renders, and writes its EXR
// (and graded EXR and preview). Clip frame n shows timeline frame n - 1: frames are numbered
// from 1, as compositors expect of image sequences.

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "face/head.h"
#include "face/pose.h"
#include "image/color_pipeline.h"
#include "image/frame_output.h"
#include "render/renderer.h"
#include "scene/scene_desc.h"
#include "schedule/frame_scheduler.h"
#include "timeline/timeline.h"

namespace yuz {

// Clip frame numbers: kFirstClipFrame .. kFirstClipFrame + timeline.frame_count() - 1.
int last_clip_frame(const Timeline& timeline);

struct ClipFrameSettings {
    int threads = 0;                  // for each frame's tiles (0: every core)
    int frames_in_flight = 2;         // one renderer (and so one BVH) per frame in flight
    std::string scene_hash;           // written into each EXR, checked on resume
    std::string version;
};

class ClipFrames : public FrameSource {
public:
    // Everything referenced must outlive this object.
    ClipFrames(const SceneDesc& scene, const Timeline& timeline, const Head& head,
               const ColorPipeline& color, ClipFrameSettings settings);
    ~ClipFrames() override;

    bool is_complete(int frame) override;
    std::shared_ptr<FrameJob> prepare(int frame) override;

    // The posed head at each motion step of `frame` (exposed for tests and `yuz pose`-like use).
    std::vector<PosedHead> poses_for_frame(int frame) const;

    // Samples one frame renders (for progress).
    std::uint64_t samples_per_frame() const;

private:
    class Job;
    std::unique_ptr<render::Renderer> acquire_renderer();
    void release_renderer(std::unique_ptr<render::Renderer> renderer);
    ExpectedFrame expected(int frame) const;

    const SceneDesc& scene_;
    const Timeline& timeline_;
    const Head& head_;
    const ColorPipeline& color_;
    ClipFrameSettings settings_;
    HeadRefinement refinement_;
    FrameOutputSettings output_;
    std::mutex pool_mutex_;
    std::vector<std::unique_ptr<render::Renderer>> pool_;
    std::vector<std::string> layout_channels_;  // every channel a complete frame has
};

}  // namespace yuz
