// `yuz render SCENE`: renders a clip (or some of its frames) to EXR sequences, previews and a
// movie, spreading frames across cores; --resume makes overnight and farm renders restartable.

#include <fmt/core.h>

#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <thread>

#include "app/command.h"
#include "app/render_options.h"
#include "core/error.h"
#include "image/frame_output.h"
#include "render/renderer.h"
#include "schedule/clip.h"
#include "schedule/clip_frames.h"
#include "schedule/frame_range.h"
#include "schedule/frame_scheduler.h"
#include "schedule/interrupt.h"

namespace yuz::app {

namespace {

struct RenderArgs {
    ClipArgs clip;
    std::optional<int> frame;
    std::string frames;
    int threads = 0;
    int in_flight = 2;
    bool resume = false;
    bool quiet = false;
    std::string debug_pixel;
};

// --debug-pixel X,Y: the renderer's log of every path of one pixel of one frame (the repro a
// bad-sample report names), to standard output; nothing is written.
int trace_debug_pixel(const Clip& clip, ClipFrames& source, int frame, const std::string& text) {
    const auto p = parse_numbers(text, 2, "--debug-pixel");
    const glm::ivec2 pixel(static_cast<int>(p[0]), static_cast<int>(p[1]));
    if (pixel.x < 0 || pixel.y < 0 || pixel.x >= clip.scene.render.width ||
        pixel.y >= clip.scene.render.height) {
        throw UsageError(fmt::format("--debug-pixel {},{} is outside the {}x{} frame", pixel.x,
                                     pixel.y, clip.scene.render.width, clip.scene.render.height));
    }
    render::Renderer renderer;
    renderer.prepare(source.poses_for_frame(frame), clip.scene);
    render::RenderOptions options;
    options.debug_pixel = pixel;
    options.debug_log = stdout;
    renderer.render(frame, options);
    return 0;
}

int run_render(const RenderArgs& args) {
    Clip clip = load_clip(args.clip.scene, args.clip.overrides());
    const int first = clip.first_frame(), last = clip.last_frame();
    std::vector<int> frames;
    if (args.frame && !args.frames.empty()) throw UsageError("give --frame or --frames, not both");
    if (args.frame)
        frames = parse_frame_ranges(std::to_string(*args.frame), first, last);
    else
        frames = parse_frame_ranges(
            args.frames.empty() ? fmt::format("{}-{}", first, last) : args.frames, first, last);

    ClipFrameSettings settings;
    settings.threads = threads_for_render(args.threads);
    settings.frames_in_flight = args.in_flight;
    settings.scene_hash = clip.scene_hash;
    settings.version = YUZ_VERSION;
    ClipFrames source(clip.scene, clip.animation.timeline, clip.head, *clip.color, settings);
    if (!args.debug_pixel.empty()) {
        if (frames.size() != 1) throw UsageError("--debug-pixel traces one frame: give --frame N");
        return trace_debug_pixel(clip, source, frames[0], args.debug_pixel);
    }

    ScheduleOptions options;
    options.frames = frames;
    options.threads = settings.threads;
    options.frames_in_flight = args.in_flight;
    options.resume = args.resume;

    std::FILE* log = stderr;
    fmt::print(log, "yuz: rendering {} of frames {}-{} of {} at {}x{}, {} spp, {} threads -> {}\n",
               frames.size() == 1 ? fmt::format("frame {}", frames[0])
                                  : fmt::format("{} frames", frames.size()),
               first, last, args.clip.scene, clip.scene.render.width, clip.scene.render.height,
               clip.scene.render.spp,
               settings.threads > 0 ? std::to_string(settings.threads)
                                    : fmt::format("all {}", std::thread::hardware_concurrency()),
               clip.scene.output.directory.string());
    ProgressReporter progress(log, !args.quiet && ProgressReporter::is_terminal(log),
                              static_cast<int>(frames.size()), source.samples_per_frame());
    ProgressSummary summary;
    {
        InterruptGuard guard;
        clear_stop_request();
        summary = run_frames(source, options, progress);
    }
    fmt::print(log, "yuz: {}\n", progress.summary_line(summary));
    if (summary.frames_dropped > 0 || stop_requested() != StopRequest::None) {
        fmt::print(log, "yuz: interrupted; run again with --resume to finish the clip\n");
        return 1;
    }
    if (clip.scene.output.movie) {
        // The movie is of the whole clip: make it once every frame of it is complete. This run's
        // frames are (each was rendered, or found complete, and none was dropped); the others
        // are checked as --resume checks them.
        const std::set<int> done(frames.begin(), frames.end());
        std::vector<int> missing;
        for (int f = first; f <= last; ++f)
            if (!done.count(f) && !source.is_complete(f)) missing.push_back(f);
        if (missing.empty()) {
            const auto movie = make_preview_movie(clip.scene.output, first, last - first + 1,
                                                  clip.animation.timeline.fps(), clip.audio);
            fmt::print(log, "yuz: movie {}\n", movie.string());
        } else {
            fmt::print(log, "yuz: {} frames of the clip are not rendered yet; no movie\n",
                       missing.size());
        }
    }
    return 0;
}

}  // namespace

void add_render_command(CLI::App& app, CommandSlot& slot) {
    auto* cmd = app.add_subcommand("render", "Render a clip (or some frames of it) to EXR");
    auto args = std::make_shared<RenderArgs>();
    add_clip_options(*cmd, args->clip);
    cmd->add_option("--frame", args->frame, "Render this one frame");
    cmd->add_option("--frames", args->frames, "Frames to render, e.g. 1-48 or 1-10,20-30");
    cmd->add_option("--threads", args->threads,
                    "Threads (default: $SLURM_CPUS_PER_TASK, else every core)");
    cmd->add_option("--frames-in-flight", args->in_flight,
                    "Frames rendered or prepared at once (bounds memory)")
        ->check(CLI::Range(1, 16));
    cmd->add_flag("--resume", args->resume, "Skip frames whose files are complete and valid");
    cmd->add_flag("--quiet", args->quiet, "Log lines instead of a progress bar");
    cmd->add_option("--debug-pixel", args->debug_pixel,
                    "X,Y: log every path of this pixel of --frame N (writes nothing)");
    cmd->callback([args, &slot] { slot.run = [args] { return run_render(*args); }; });
}

}  // namespace yuz::app
