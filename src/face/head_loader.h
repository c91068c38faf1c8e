#pragma once
// Loading heads. A head is a folder with a head.toml (format: data/heads/README.md); the
// classic Parke-Waters files can be posed directly too. Every problem is an InputError naming
// file:line:column. The returned head is prepared for posing (prepare_head).

#include <filesystem>

#include "face/head.h"

namespace yuz {

// `path` is a head folder or its head.toml.
Head load_head(const std::filesystem::path& path);

// A folder of classic files (faceline.dat, index.dat, muscle.dat): every vertex BOTH and every
// muscle BOTH, so every muscle acts on the whole face; no jaw, eyes or teeth (the files have
// none); the thesis's tongue (Figure A.4) in the classic face's own units.
Head load_classic_head(const std::filesystem::path& folder, MuscleFormula formula);

// The thesis's rest tongue (Figure A.4), in the classic face's units.
TongueShape thesis_rest_tongue();

}  // namespace yuz
