#pragma once
// Where yuz finds its shipped data (data/ in the source tree): $YUZ_DATA_DIR if set, else the
// folder compiled in at build time.

#include <filesystem>

namespace yuz {

std::filesystem::path data_dir();

}  // namespace yuz
