#include "core/data_paths.h"

#include <cstdlib>

namespace yuz {

std::filesystem::path data_dir() {
    if (const char* env = std::getenv("YUZ_DATA_DIR"); env && *env) return env;
    return YUZ_DEFAULT_DATA_DIR;
}

}  // namespace yuz
