#pragma once
// Rendering a clip on a Slurm cluster. yuz grows no distribution layer of its own: a clip
// becomes a Slurm job array whose tasks each run `yuz render --frames A-B --resume` on one
// chunk of frames, and a dependent job that checks every frame and makes the preview movie.
// Because frames are deterministic and written atomically, a failed or pre-empted task is just
// resubmitted: --resume renders only what is missing or invalid.

#include <filesystem>
#include <string>
#include <vector>

namespace yuz {

struct SlurmRequest {
    std::filesystem::path yuz;          // absolute path of the yuz executable
    std::filesystem::path scene;        // absolute path of the scene
    std::filesystem::path output_dir;   // a folder every node sees
    std::filesystem::path script_dir;   // where the sbatch scripts and task logs go
    std::vector<int> frames;            // frames to render, increasing
    int chunk = 10;                     // frames per array task
    int cpus_per_task = 2;
    std::string partition;              // empty: the cluster's default
    std::string job_name = "yuz";
    std::vector<std::string> render_args;  // passed on to every `yuz render` (e.g. --spp 64)
};

struct SlurmPlan {
    std::vector<std::string> chunks;    // one --frames spec per array task
    std::string render_script;          // the job array
    std::string finish_script;          // the dependent check-and-movie job
};

SlurmPlan plan_slurm_job(const SlurmRequest& request);

// Consecutive frames grouped `chunk` at a time and written as specs ("1-10", "11-12,20").
std::vector<std::string> chunk_frame_specs(const std::vector<int>& frames, int chunk);

// A word safe to paste into a bash script.
std::string shell_quote(const std::string& word);

struct SlurmSubmission {
    std::string render_job;  // job id of the array
    std::string finish_job;  // job id of the dependent job
};

// Writes the scripts into request.script_dir and submits them with sbatch (the finish job with
// --dependency=afterok on the array). Throws InputError if sbatch is missing or refuses.
SlurmSubmission submit_slurm_job(const SlurmRequest& request, const SlurmPlan& plan);

}  // namespace yuz
