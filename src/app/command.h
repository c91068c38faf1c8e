#pragma once
// Each `yuz` subcommand lives in its own file and registers itself with add_*_command. The
// callback it installs returns the process exit code: 0 success, 1 bad input (InputError),
// 2 bad usage (UsageError). main() turns exceptions into messages and those codes.

#include <CLI/CLI.hpp>

#include <functional>

namespace yuz::app {

// Set by a subcommand's callback; read by main() after parsing.
using RunFn = std::function<int()>;

struct CommandSlot {
    RunFn run;
};

// One declaration per subcommand, defined in cmd_<name>.cpp.
void add_pose_command(CLI::App& app, CommandSlot& slot);
void add_bench_command(CLI::App& app, CommandSlot& slot);
void add_timeline_command(CLI::App& app, CommandSlot& slot);
void add_check_command(CLI::App& app, CommandSlot& slot);
void add_render_command(CLI::App& app, CommandSlot& slot);
void add_farm_command(CLI::App& app, CommandSlot& slot);

}  // namespace yuz::app
