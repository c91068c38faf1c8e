#pragma once
// skin.attr: one line per skin vertex, in the skin's vertex order, `#` starts a comment:
//   TAG JAW_WEIGHT LID LID_WEIGHT [TINT_R TINT_G TINT_B [WRINKLE [WRINKLE_SPACING
//       [FURROW_GUIDE FURROW_GUIDE_WEIGHT]]]]
// TAG is a region tag of Table 4.1; JAW_WEIGHT (0..1) the share of the jaw angle; LID `-`,
// `L` or `R`; LID_WEIGHT (0..1) the share of that lid's turn. The optional complexion tint is a
// linear RGB multiplier (>= 0) of the skin's albedo at that vertex (redder cheeks, a darker
// beard area); either every line has it or none does (then the skin is one even colour).
// WRINKLE (0..1, after the tint) is how deeply the skin there creases when squeezed: the
// wrinkle map of film rigs, 1 on the forehead and 0 where skin bunches without creasing
// (without the column, everywhere 1). WRINKLE_SPACING (over 0, at most 1, after WRINKLE) is the
// share of the material's `wrinkle_spacing` the furrows there are drawn at: finer lines where
// the skin is thin, as the crow's feet beside the eyes (without the column, everywhere 1).
// FURROW_GUIDE (any finite number, head units) and FURROW_GUIDE_WEIGHT (0..1) lay out the
// course of the furrows where the skin's anatomy sets it, as the lines a film artist paints on
// a forehead: where the skin is squeezed along the guide's gradient its furrows run along the
// guide's level sets, with that weight, instead of straight across the squeeze (whose
// direction wanders, and bent straight lines into chevrons).

#include <cstdint>
#include <filesystem>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/file_loc.h"
#include "face/region_tag.h"

namespace yuz {

struct SkinAttributes {
    std::vector<RegionTag> tags;
    std::vector<float> jaw_weights;
    std::vector<char> lids;  // '-', 'L' or 'R'
    std::vector<float> lid_weights;
    std::vector<glm::vec3> complexion;   // empty when the file has no tint columns
    std::vector<float> wrinkle;          // empty when the file has no WRINKLE column
    std::vector<float> wrinkle_spacing;  // empty when the file has no WRINKLE_SPACING column
    // Per vertex the guide's value and its weight; empty when the file has no guide columns.
    std::vector<glm::vec2> furrow_guide;
    std::vector<int> lines;              // the line of each vertex's entry
};

SkinAttributes load_skin_attributes(const std::filesystem::path& path, std::size_t vertex_count);

}  // namespace yuz
