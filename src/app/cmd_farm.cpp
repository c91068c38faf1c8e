// `yuz farm slurm SCENE`: submits a clip to a Slurm cluster as a job array of resumable
// `yuz render --frames` tasks plus a dependent job that checks the frames and makes the movie.
// `yuz farm finish SCENE`: that final job (also usable by hand, or by any other farm manager).

#include <fmt/core.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "app/command.h"
#include "app/render_options.h"
#include "core/error.h"
#include "image/frame_output.h"
#include "image/frame_paths.h"
#include "schedule/clip.h"
#include "schedule/clip_frames.h"
#include "schedule/frame_range.h"
#include "schedule/slurm_plan.h"

namespace yuz::app {

namespace fs = std::filesystem;

namespace {

struct SlurmArgs {
    ClipArgs clip;
    std::string frames;
    int chunk = 10;
    int cpus = 2;
    std::string partition;
    bool dry_run = false;
};

struct FinishArgs {
    ClipArgs clip;
    std::string frames;
};

fs::path this_executable() {
    std::error_code ec;
    auto p = fs::read_symlink("/proc/self/exe", ec);
    if (ec) throw InputError("cannot find the path of the yuz executable (/proc/self/exe)");
    return p;
}

std::vector<int> clip_frames(const Clip& clip, const std::string& spec) {
    return parse_frame_ranges(
        spec.empty() ? fmt::format("{}-{}", clip.first_frame(), clip.last_frame()) : spec,
        clip.first_frame(), clip.last_frame());
}

int run_slurm(const SlurmArgs& args) {
    Clip clip = load_clip(args.clip.scene, args.clip.overrides());
    SlurmRequest request;
    request.yuz = this_executable();
    request.scene = fs::absolute(args.clip.scene);
    request.output_dir = fs::absolute(clip.scene.output.directory);
    request.script_dir = request.output_dir / "slurm";
    request.frames = clip_frames(clip, args.frames);
    request.chunk = args.chunk;
    request.cpus_per_task = args.cpus;
    request.partition = args.partition;
    request.job_name = "yuz-" + fs::path(args.clip.scene).stem().string();
    request.render_args = args.clip.forwarded();
    const SlurmPlan plan = plan_slurm_job(request);

    if (args.dry_run) {
        fmt::print("# {} array tasks of up to {} frames each\n", plan.chunks.size(), args.chunk);
        fmt::print("# --- {} ---\n{}", (request.script_dir / "render.sbatch").string(),
                   plan.render_script);
        fmt::print("# --- {} (submitted with --dependency=afterok:<render job>) ---\n{}",
                   (request.script_dir / "finish.sbatch").string(), plan.finish_script);
        return 0;
    }
    const SlurmSubmission jobs = submit_slurm_job(request, plan);
    fmt::print("render job {} ({} tasks), finish job {}\n", jobs.render_job, plan.chunks.size(),
               jobs.finish_job);
    fmt::print("watch: squeue -j {},{}   afterwards: sacct -j {},{}\n", jobs.render_job,
               jobs.finish_job, jobs.render_job, jobs.finish_job);
    fmt::print("logs: {}\n", request.script_dir.string());
    fmt::print("if a task fails or is pre-empted, run this command again: only missing or "
               "invalid frames are rendered\n");
    return 0;
}

int run_finish(const FinishArgs& args) {
    Clip clip = load_clip(args.clip.scene, args.clip.overrides());
    ClipFrameSettings settings;
    settings.scene_hash = clip.scene_hash;
    settings.version = YUZ_VERSION;
    ClipFrames source(clip.scene, clip.animation.timeline, clip.head, *clip.color, settings);
    std::vector<int> missing;
    const auto frames = clip_frames(clip, args.frames);
    for (int f : frames)
        if (!source.is_complete(f)) missing.push_back(f);
    if (!missing.empty()) {
        const std::string list = chunk_frame_specs(missing, static_cast<int>(missing.size()))[0];
        fmt::print(stderr, "yuz: {} of {} frames are missing or invalid: {}\n", missing.size(),
                   frames.size(), list);
        fmt::print(stderr, "yuz: no movie made; resubmit to render them (--resume is implied)\n");
        return 1;
    }
    fmt::print("yuz: all {} frames complete\n", frames.size());
    const bool whole_clip = frames.size() == static_cast<std::size_t>(clip.last_frame() - clip.first_frame() + 1);
    if (clip.scene.output.movie && whole_clip) {
        const auto movie = make_preview_movie(clip.scene.output, clip.first_frame(),
                                              static_cast<int>(frames.size()),
                                              clip.animation.timeline.fps(), clip.audio);
        fmt::print("yuz: movie {}\n", movie.string());
    }
    return 0;
}

}  // namespace

void add_farm_command(CLI::App& app, CommandSlot& slot) {
    auto* farm = app.add_subcommand("farm", "Render a clip on a render farm");
    farm->require_subcommand(1);

    auto* slurm = farm->add_subcommand("slurm", "Submit a clip to Slurm as a job array");
    auto sa = std::make_shared<SlurmArgs>();
    add_clip_options(*slurm, sa->clip);
    slurm->add_option("--frames", sa->frames, "Frames to render (default: the whole clip)");
    slurm->add_option("--chunk", sa->chunk, "Frames per array task")->check(CLI::PositiveNumber);
    slurm->add_option("--cpus-per-task", sa->cpus, "Cores per task")->check(CLI::PositiveNumber);
    slurm->add_option("--partition", sa->partition, "Slurm partition (default: the cluster's)");
    slurm->add_flag("--dry-run", sa->dry_run, "Print the sbatch scripts instead of submitting");
    slurm->callback([sa, &slot] { slot.run = [sa] { return run_slurm(*sa); }; });

    auto* finish = farm->add_subcommand(
        "finish", "Check that every frame is complete, name the missing ones, make the movie");
    auto fa = std::make_shared<FinishArgs>();
    add_clip_options(*finish, fa->clip);
    finish->add_option("--frames", fa->frames, "Frames to check (default: the whole clip)");
    finish->callback([fa, &slot] { slot.run = [fa] { return run_finish(*fa); }; });
}

}  // namespace yuz::app
