#pragma once
// Running another program (ffmpeg, sbatch) with an argument vector: no shell, so no quoting
// problems with paths, and a clear error when the program is not installed.

#include <string>
#include <vector>

namespace yuz {

struct ProcessResult {
    int exit_code = 0;        // 128 + signal number if it was killed by a signal
    std::string output;       // standard output, if captured
};

// Runs argv[0] (searched on PATH) with the given arguments and waits for it. Standard output
// is captured when `capture_output`; standard error passes through. Throws InputError if the
// program cannot be started (naming it and what to install, `install_hint`).
ProcessResult run_process(const std::vector<std::string>& argv, bool capture_output,
                          const std::string& install_hint = "");

// Is `program` on PATH?
bool program_available(const std::string& program);

}  // namespace yuz
