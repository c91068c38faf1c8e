#include "core/atomic_file.h"

#include <unistd.h>

#include <string>

namespace yuz {

std::filesystem::path temporary_path_for(const std::filesystem::path& target) {
    // The extension stays last so format-guessing writers (OpenImageIO) still see ".exr".
    std::filesystem::path tmp = target;
    tmp.replace_filename(".tmp-" + std::to_string(::getpid()) + "-" + target.filename().string());
    return tmp;
}

void write_file_atomically(const std::filesystem::path& target,
                           const std::function<void(const std::filesystem::path& tmp)>& write) {
    const auto tmp = temporary_path_for(target);
    try {
        write(tmp);
        std::filesystem::rename(tmp, target);
    } catch (...) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw;
    }
}

}  // namespace yuz
