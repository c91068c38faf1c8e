#pragma once
// Small heads that tests and the benchmark write themselves: a curved sheet of skin cut by a
// mouth line, a muscle set, a jaw, two eyes with upper and lower lids on shells about them,
// teeth and a tongue, in millimetres.

#include <filesystem>
#include <string>

#include <glm/vec3.hpp>

namespace yuz::test {

struct SyntheticHead {
    int columns = 41, rows = 41;  // skin grid (columns x rows vertices, then the lids)
    int muscles = 6;              // pairs of muscles beyond the named ones
    float lid_closed_degrees = 24;
    std::string extra_toml;  // appended to head.toml verbatim
};

// Geometry facts the tests check against.
inline constexpr float kMouthY = -40;  // the row of the mouth line (tag BOTH)
inline const glm::vec3 kEyeLeft{32, 20, 10}, kEyeRight{-32, 20, 10};
inline constexpr float kEyeballRadius = 12, kLidShell = 13;
inline constexpr float kUpperMarginDegrees = 12;   // elevation of the upper lid's margin
inline constexpr float kLowerMarginDegrees = -12;  // elevation of the lower lid's margin
inline constexpr int kLidColumns = 9, kLidRows = 4;

// Writes head.toml, skin.obj and skin.attr into `dir` (created) and returns `dir`.
std::filesystem::path write_synthetic_head(const std::filesystem::path& dir,
                                           const SyntheticHead& options = {});

// A fresh empty folder under the test output folder.
std::filesystem::path fresh_dir(const std::string& name);

// Writes `text` to the file at `path`, replacing it.
void write_file(const std::filesystem::path& path, const std::string& text);

// The message of the InputError that loading the head in `dir` raises, or "(no error)".
std::string head_load_error(const std::filesystem::path& dir);

}  // namespace yuz::test
