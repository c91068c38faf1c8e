#pragma once
// Command-line options shared by the commands that load a clip (render, farm).

#include <CLI/CLI.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "schedule/clip.h"

namespace yuz::app {

struct ClipArgs {
    std::string scene;
    std::optional<int> spp;
    std::string output;
    bool ascii = false;

    ClipOverrides overrides() const;
    // The arguments to pass on to another `yuz render` (farm tasks) for the same overrides.
    std::vector<std::string> forwarded() const;
};

void add_clip_options(CLI::App& cmd, ClipArgs& args);

// --threads N, else $SLURM_CPUS_PER_TASK (the allocation on a farm), else 0 (every core).
int threads_for_render(int requested);

// "X,Y,..." as exactly `count` numbers, else a usage error naming the option.
std::vector<double> parse_numbers(const std::string& text, std::size_t count,
                                  const std::string& option);

}  // namespace yuz::app
