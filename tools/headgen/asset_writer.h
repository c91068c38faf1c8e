#pragma once
// Writes the head folder (data/heads/README.md): head.toml, skin.obj, skin.attr. Numbers are
// printed with fixed precision so the same build gives the same bytes.

#include <filesystem>
#include <vector>

#include "rig_layout.h"
#include "skin_builder.h"

namespace yuz::headgen {

// complexion: the albedo tint of every skin vertex (complexion.h), in skin.attr's last columns.
void write_head_asset(const std::filesystem::path& folder, const SkinBuild& skin,
                      const RigLayout& rig, const std::vector<dvec3>& complexion,
                      const std::vector<double>& wrinkle);

}  // namespace yuz::headgen
