#include "schedule/slurm_plan.h"

#include <fmt/core.h>

#include <fstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/subprocess.h"

namespace yuz {

namespace fs = std::filesystem;

std::string shell_quote(const std::string& word) {
    std::string out = "'";
    for (char c : word) {
        if (c == '\'')
            out += "'\\''";
        else
            out += c;
    }
    return out + "'";
}

std::vector<std::string> chunk_frame_specs(const std::vector<int>& frames, int chunk) {
    if (chunk < 1) throw UsageError("--chunk must be at least 1");
    std::vector<std::string> specs;
    for (std::size_t start = 0; start < frames.size(); start += chunk) {
        const std::size_t end = std::min(frames.size(), start + static_cast<std::size_t>(chunk));
        std::string spec;
        // Runs of consecutive frames inside the chunk become "a-b".
        for (std::size_t i = start; i < end;) {
            std::size_t j = i;
            while (j + 1 < end && frames[j + 1] == frames[j] + 1) ++j;
            if (!spec.empty()) spec += ",";
            spec += i == j ? std::to_string(frames[i])
                           : fmt::format("{}-{}", frames[i], frames[j]);
            i = j + 1;
        }
        specs.push_back(spec);
    }
    return specs;
}

namespace {

std::string header(const SlurmRequest& r, const std::string& name, const std::string& log) {
    std::string h = "#!/bin/bash\n";
    h += fmt::format("#SBATCH --job-name={}\n", name);
    h += fmt::format("#SBATCH --cpus-per-task={}\n", r.cpus_per_task);
    if (!r.partition.empty()) h += fmt::format("#SBATCH --partition={}\n", r.partition);
    h += fmt::format("#SBATCH --output={}\n", (r.script_dir / log).string());
    return h;
}

std::string joined_args(const std::vector<std::string>& args) {
    std::string s;
    for (const auto& a : args) {
        s += ' ';
        s += shell_quote(a);
    }
    return s;
}

}  // namespace

SlurmPlan plan_slurm_job(const SlurmRequest& r) {
    if (r.frames.empty()) throw UsageError("no frames to render");
    SlurmPlan plan;
    plan.chunks = chunk_frame_specs(r.frames, r.chunk);

    std::string s = header(r, r.job_name + "-render", "render-%A_%a.log");
    s += fmt::format("#SBATCH --array=0-{}\n", plan.chunks.size() - 1);
    // A pre-empted task goes back in the queue; --resume keeps the frames it finished.
    s += "#SBATCH --requeue\n";
    s += "set -euo pipefail\n";
    s += "# One frame range per array task.\nchunks=(";
    for (const auto& c : plan.chunks) {
        s += ' ';
        s += shell_quote(c);
    }
    s += " )\n";
    s += "frames=${chunks[$SLURM_ARRAY_TASK_ID]}\n";
    s += fmt::format("echo \"yuz: task $SLURM_ARRAY_TASK_ID renders frames $frames on $(hostname)\"\n");
    s += fmt::format(
        "exec {} render {} --frames \"$frames\" --resume --threads \"${{SLURM_CPUS_PER_TASK:-1}}\" "
        "-o {}{}\n",
        shell_quote(r.yuz.string()), shell_quote(r.scene.string()),
        shell_quote(r.output_dir.string()), joined_args(r.render_args));
    plan.render_script = s;

    std::string all;
    for (const auto& c : plan.chunks) {
        if (!all.empty()) all += ',';
        all += c;
    }
    std::string f = header(r, r.job_name + "-finish", "finish-%j.log");
    f += "set -euo pipefail\n";
    f += "# Checks that every frame is complete (naming any that are not) and makes the movie.\n";
    f += fmt::format("exec {} farm finish {} --frames {} -o {}{}\n", shell_quote(r.yuz.string()),
                     shell_quote(r.scene.string()), shell_quote(all),
                     shell_quote(r.output_dir.string()), joined_args(r.render_args));
    plan.finish_script = f;
    return plan;
}

namespace {

std::string sbatch(const std::vector<std::string>& argv) {
    auto result = run_process(argv, Capture::Output, "install Slurm's client tools: apt-get install slurm-client");
    std::string id = result.output;
    while (!id.empty() && (id.back() == '\n' || id.back() == '\r' || id.back() == ' ')) id.pop_back();
    // --parsable prints "id" or "id;cluster".
    if (auto semi = id.find(';'); semi != std::string::npos) id.resize(semi);
    if (result.exit_code != 0 || id.empty())
        throw InputError(fmt::format("sbatch refused the job (exit {}): {}", result.exit_code, argv.back()));
    return id;
}

void write_script(const fs::path& path, const std::string& text) {
    write_file_atomically(path, [&](const fs::path& tmp) {
        std::ofstream out(tmp);
        out << text;
        if (!out) throw InputError(fmt::format("cannot write {}", path.string()));
        out.close();
        fs::permissions(tmp, fs::perms::owner_exec, fs::perm_options::add);
    });
}

}  // namespace

SlurmSubmission submit_slurm_job(const SlurmRequest& r, const SlurmPlan& plan) {
    fs::create_directories(r.script_dir);
    fs::create_directories(r.output_dir);
    const fs::path render = r.script_dir / "render.sbatch";
    const fs::path finish = r.script_dir / "finish.sbatch";
    write_script(render, plan.render_script);
    write_script(finish, plan.finish_script);
    SlurmSubmission s;
    s.render_job = sbatch({"sbatch", "--parsable", render.string()});
    // kill-on-invalid-dep: if a task fails, the finish job is cancelled rather than left pending.
    s.finish_job = sbatch({"sbatch", "--parsable", "--dependency=afterok:" + s.render_job,
                           "--kill-on-invalid-dep=yes", finish.string()});
    return s;
}

}  // namespace yuz
