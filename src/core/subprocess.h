#pragma once
// Running another program (ffmpeg, sbatch) with an argument vector: no shell, so no quoting
// problems with paths, and a clear error when the program is not installed.

#include <string>
#include <vector>

namespace yuz {

struct ProcessResult {
    int exit_code = 0;        // 128 + signal number if it was killed by a signal
    std::string output;       // standard output, with Capture::Output
    std::string errors;       // the last 4000 bytes of standard error, with Capture::Errors
};

enum class Capture {
    None,    // the program writes to yuz's own standard output and error
    Output,  // standard output is captured; standard error passes through
    Errors,  // standard error is captured (for messages); standard output is discarded
};

// Runs argv[0] (searched on PATH) with the given arguments and waits for it; its standard input
// is /dev/null (so a program like ffmpeg never waits for keys). Throws InputError if the program
// cannot be started, naming it and what to install (`install_hint`).
ProcessResult run_process(const std::vector<std::string>& argv, Capture capture,
                          const std::string& install_hint = "");

// Is `program` on PATH?
bool program_available(const std::string& program);

}  // namespace yuz
