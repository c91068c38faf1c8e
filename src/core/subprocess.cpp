#include "core/subprocess.h"

#include <fmt/core.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "core/error.h"

extern char** environ;

namespace yuz {

bool program_available(const std::string& program) {
    if (program.find('/') != std::string::npos) return ::access(program.c_str(), X_OK) == 0;
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path ? path : "/usr/bin:/bin");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        if (!dir.empty() && ::access((std::filesystem::path(dir) / program).c_str(), X_OK) == 0)
            return true;
    }
    return false;
}

ProcessResult run_process(const std::vector<std::string>& argv, Capture capture,
                          const std::string& install_hint) {
    if (argv.empty()) throw std::invalid_argument("run_process: empty argument vector");
    if (!program_available(argv[0])) {
        throw InputError(fmt::format("cannot run '{}': not found on PATH{}", argv[0],
                                     install_hint.empty() ? "" : " (" + install_hint + ")"));
    }
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);

    int pipe_fds[2] = {-1, -1};
    if (capture != Capture::None && ::pipe2(pipe_fds, O_CLOEXEC) != 0)
        throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    if (capture == Capture::Output) {
        posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
    } else if (capture == Capture::Errors) {
        posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
        posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDERR_FILENO);
    }
    pid_t pid = 0;
    const int rc = ::posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (capture != Capture::None) ::close(pipe_fds[1]);
    if (rc != 0) {
        if (capture != Capture::None) ::close(pipe_fds[0]);
        throw InputError(fmt::format("cannot run '{}': {}", argv[0], std::strerror(rc)));
    }
    ProcessResult result;
    if (capture != Capture::None) {
        std::string& sink = capture == Capture::Output ? result.output : result.errors;
        char buffer[4096];
        for (;;) {
            const ssize_t got = ::read(pipe_fds[0], buffer, sizeof buffer);
            if (got < 0 && errno == EINTR) continue;
            if (got <= 0) break;
            sink.append(buffer, static_cast<std::size_t>(got));
            // Error output is for messages: keep its end, which says what went wrong.
            if (capture == Capture::Errors && sink.size() > 8000) sink.erase(0, sink.size() - 4000);
        }
        ::close(pipe_fds[0]);
        if (capture == Capture::Errors && sink.size() > 4000) sink.erase(0, sink.size() - 4000);
    }
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return result;
}

}  // namespace yuz
