#include "schedule/clip_frames.h"

#include <fmt/core.h>

#include "image/frame_check.h"
#include "image/frame_paths.h"
#include "render/frame_scene.h"

namespace yuz {

int last_clip_frame(const Timeline& timeline) {
    return kFirstClipFrame + timeline.frame_count() - 1;
}

class ClipFrames::Job : public FrameJob {
public:
    Job(ClipFrames& clip, int frame, std::unique_ptr<render::Renderer> renderer)
        : clip_(clip), frame_(frame), renderer_(std::move(renderer)) {}
    ~Job() override {
        if (renderer_) clip_.release_renderer(std::move(renderer_));
    }

    void prepare() {
        const auto poses = clip_.poses_for_frame(frame_);
        renderer_->prepare(poses, clip_.scene_);
    }

    void render(ProgressReporter& progress, const std::atomic<bool>& cancel) override {
        if (cancel) return;
        render::RenderOptions options;
        options.threads = clip_.settings_.threads;
        buffer_ = renderer_->render(frame_, options);
        keep_requested_layers(buffer_, clip_.scene_.output);
        progress.add_samples(clip_.samples_per_frame());
        bad_samples_ = renderer_->stats().bad_samples;
        if (bad_samples_ > 0)
            notes_ = render::describe_bad_samples(renderer_->stats());
        // The renderer (and its BVH) is free for the next frame once the pixels exist.
        clip_.release_renderer(std::move(renderer_));
    }

    void write() override {
        const auto written = write_frame_outputs(buffer_, clip_.output_, clip_.color_);
        (void)written;
    }

    std::uint64_t bad_samples() const override { return bad_samples_; }

private:
    ClipFrames& clip_;
    int frame_;
    std::unique_ptr<render::Renderer> renderer_;
    FrameBuffer buffer_;
    std::uint64_t bad_samples_ = 0;
    std::string notes_;
};

ClipFrames::ClipFrames(const SceneDesc& scene, const Timeline& timeline, const Head& head,
                       const ColorPipeline& color, ClipFrameSettings settings)
    : scene_(scene),
      timeline_(timeline),
      head_(head),
      color_(color),
      settings_(std::move(settings)),
      refinement_(make_refinement(head, scene.render.refine)) {
    output_.output = scene.output;
    output_.graded_exr = scene.color.graded_exr;
    output_.fps = timeline.fps();
    output_.scene_hash = settings_.scene_hash;
    output_.version = settings_.version;
    // What a complete frame holds depends only on the head's parts and materials: take it
    // from the first frame's scene (a frame of no pixels costs nothing to lay out).
    render::EnvironmentCache environments;
    const auto scene_for_layout =
        render::make_frame_scene(poses_for_frame(kFirstClipFrame), scene_, environments);
    FrameBuffer layout = render::make_frame_layout(scene_for_layout, 0, 0, 0);
    keep_requested_layers(layout, scene_.output);
    layout_channels_ = expected_frame(layout, 0, "").channels;
}

ClipFrames::~ClipFrames() = default;

std::uint64_t ClipFrames::samples_per_frame() const {
    return static_cast<std::uint64_t>(scene_.render.width) * scene_.render.height *
           std::max(1, scene_.render.spp);
}

std::vector<PosedHead> ClipFrames::poses_for_frame(int frame) const {
    const int index = frame - kFirstClipFrame;
    const double frame_seconds = seconds_from_ticks(timeline_.frame_time(index));
    PoseOptions options;
    options.refine = scene_.render.refine;
    options.refinement = &refinement_;
    std::vector<PosedHead> poses;
    for (double t : render::motion_times(scene_.render, frame_seconds, timeline_.fps()))
        poses.push_back(pose(head_, timeline_.state_at(ticks_from_seconds(t)), options));
    return poses;
}

std::unique_ptr<render::Renderer> ClipFrames::acquire_renderer() {
    std::lock_guard lock(pool_mutex_);
    if (pool_.empty()) return std::make_unique<render::Renderer>();
    auto r = std::move(pool_.back());
    pool_.pop_back();
    return r;
}

void ClipFrames::release_renderer(std::unique_ptr<render::Renderer> renderer) {
    std::lock_guard lock(pool_mutex_);
    pool_.push_back(std::move(renderer));
}

ExpectedFrame ClipFrames::expected(int frame) const {
    ExpectedFrame e;
    e.width = scene_.render.width;
    e.height = scene_.render.height;
    e.frame = frame;
    e.channels = layout_channels_;
    e.scene_hash = settings_.scene_hash;
    return e;
}

bool ClipFrames::is_complete(int frame) {
    return is_complete_frame(frame_path(scene_.output, frame), expected(frame));
}

std::shared_ptr<FrameJob> ClipFrames::prepare(int frame) {
    auto job = std::make_shared<Job>(*this, frame, acquire_renderer());
    job->prepare();
    return job;
}

}  // namespace yuz
