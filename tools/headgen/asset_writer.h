#pragma once
// Writes the head folder (data/heads/README.md): head.toml, skin.obj, skin.attr. Numbers are
// printed with fixed precision so the same build gives the same bytes.

#include <filesystem>

#include "rig_layout.h"
#include "skin_builder.h"

namespace yuz::headgen {

void write_head_asset(const std::filesystem::path& folder, const SkinBuild& skin,
                      const RigLayout& rig);

}  // namespace yuz::headgen
