#pragma once
// Scene files (scenes/README.md) into SceneDesc: every key checked, unknown keys, wrong types,
// values out of range and missing required keys reported with file:line:column, paths made
// absolute against the scene file's folder.

#include <filesystem>
#include <optional>
#include <string_view>

#include "core/error.h"
#include "scene/scene_desc.h"

namespace yuz {

// The shipped default head: data_dir()/heads/default.
std::filesystem::path default_head_dir();

// Reads a scene from TOML text. `file` is the scene's path as the user gave it (messages name
// it; relative paths in the scene resolve against its folder). Empty if any error.
std::optional<SceneDesc> parse_scene(std::string_view text, const std::filesystem::path& file,
                                     Diagnostics& diags, bool best_effort = false);

// Reads a scene file (.toml), or a bare script (.txt) with default settings and the default
// head and database. `encoding` overrides the scene's (--ascii). A path that is neither .toml
// nor .txt is a UsageError; a file that cannot be read is reported in diags.
// With `best_effort`, a scene with errors is still returned (what could be read, defaults for
// the rest) so that `yuz check` can go on to check its script and database.
std::optional<SceneDesc> load_scene_or_script(const std::filesystem::path& path,
                                              std::optional<ScriptEncoding> encoding,
                                              Diagnostics& diags, bool best_effort = false);

// load_scene_or_script that throws InputError for the first error (warnings are dropped).
SceneDesc load_scene(const std::filesystem::path& path,
                     std::optional<ScriptEncoding> encoding = std::nullopt);

}  // namespace yuz
