#pragma once
// Nothing half-written: a file is written under a temporary name beside its target and renamed
// over it only when complete, so a crash or Ctrl-C never leaves a partial file under the real name.

#include <filesystem>
#include <functional>

namespace yuz {

// The temporary name used for `target` (same folder, so the rename is atomic).
std::filesystem::path temporary_path_for(const std::filesystem::path& target);

// Calls write(tmp) to write the whole file to a temporary path, then renames it to `target`.
// If write throws, the temporary file is removed and the exception propagates.
void write_file_atomically(const std::filesystem::path& target,
                           const std::function<void(const std::filesystem::path& tmp)>& write);

}  // namespace yuz
