#pragma once
// skin.attr: one line per skin vertex, in the skin's vertex order, `#` starts a comment:
//   TAG JAW_WEIGHT LID LID_WEIGHT
// TAG is a region tag of Table 4.1; JAW_WEIGHT (0..1) the share of the jaw angle; LID `-`,
// `L` or `R`; LID_WEIGHT (0..1) the share of that lid's turn.

#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/file_loc.h"
#include "face/region_tag.h"

namespace yuz {

struct SkinAttributes {
    std::vector<RegionTag> tags;
    std::vector<float> jaw_weights;
    std::vector<char> lids;  // '-', 'L' or 'R'
    std::vector<float> lid_weights;
    std::vector<int> lines;  // the line of each vertex's entry
};

SkinAttributes load_skin_attributes(const std::filesystem::path& path, std::size_t vertex_count);

}  // namespace yuz
