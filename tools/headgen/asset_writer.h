#pragma once
// Writes the head folder (data/heads/README.md): head.toml, skin.obj, skin.attr. Numbers are
// printed with fixed precision so the same build gives the same bytes.

#include <filesystem>
#include <vector>

#include "rig_layout.h"
#include "skin_builder.h"
#include "wrinkle_map.h"

namespace yuz::headgen {

// complexion: the albedo tint of every skin vertex (complexion.h), in skin.attr's last columns
// before the wrinkle map (wrinkle_map.h).
void write_head_asset(const std::filesystem::path& folder, const SkinBuild& skin,
                      const RigLayout& rig, const std::vector<dvec3>& complexion,
                      const WrinkleMap& wrinkle);

}  // namespace yuz::headgen
