#pragma once
// Runs a program with an argument vector (no shell, so file names need no quoting) and waits.

#include <string>
#include <vector>

namespace yuz {

struct ProcessResult {
    int exit_code = 0;   // the program's exit status; 128 + signal if it was killed
    std::string errors;  // what it wrote to stderr (its last 4000 bytes)
};

// argv[0] is looked up on PATH. Throws std::runtime_error("<program> not found ...") when it
// does not exist, so callers can say what to install.
ProcessResult run_process(const std::vector<std::string>& argv);

}  // namespace yuz
