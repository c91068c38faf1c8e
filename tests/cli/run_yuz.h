#pragma once
// Runs the built `yuz` (YUZ_EXECUTABLE) and captures its exit code, standard output and
// standard error, as a user at a terminal would see them.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace yuz::test {

struct YuzRun {
    int exit_code = -1;
    std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// `args` is appended to the command line as is (the tests pass plain words and paths without
// quotes or spaces); `cwd` is where it runs.
inline YuzRun run_yuz(const std::string& args, const std::filesystem::path& cwd = {}) {
    const auto dir = std::filesystem::path(YUZ_TEST_OUTPUT_DIR) / "cli";
    std::filesystem::create_directories(dir);
    // ctest runs tests in parallel processes: each run gets its own files.
    static int counter = 0;
    const std::string tag = std::to_string(::getpid()) + "-" + std::to_string(counter++);
    const auto out = dir / ("stdout-" + tag + ".txt"), err = dir / ("stderr-" + tag + ".txt");
    std::string cmd;
    if (!cwd.empty()) cmd += "cd '" + cwd.string() + "' && ";
    cmd += std::string("'") + YUZ_EXECUTABLE + "' " + args + " >'" + out.string() + "' 2>'" +
           err.string() + "'";
    const int status = std::system(cmd.c_str());
    YuzRun r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = slurp(out);
    r.err = slurp(err);
    std::filesystem::remove(out);
    std::filesystem::remove(err);
    return r;
}

}  // namespace yuz::test
