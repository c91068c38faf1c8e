#pragma once
// The skin's wrinkle map: how deeply it creases where the muscles squeeze it (0..1 at every
// skin vertex), as film rigs paint one. Skin creases across the squeeze where it is thin and
// held to what lies under it: the forehead over the frontalis (raised brows), the root of the
// nose (a frown) and round the eyes' outer corners (crow's feet). Over the cheeks, round the
// mouth and along the jaw it bunches into folds and bulges instead: there the squeeze of a
// smile or of an opening jaw drew rows of furrows like scratches, so the map is 0 there.
// Beside the eyes' outer corners the skin is thin and its lines fine (crow's feet 2-4 mm apart,
// the forehead's about 7), so the map also sets the furrows' spacing there.

#include <vector>

#include "head_shape.h"
#include "skin_mesh.h"

namespace yuz::headgen {

struct WrinkleMap {
    std::vector<double> depth;    // 0..1 per skin vertex (skin.attr's WRINKLE)
    std::vector<double> spacing;  // the share of the material's spacing (WRINKLE_SPACING)
};

WrinkleMap skin_wrinkle_map(const HeadShape& shape, const SkinMesh& mesh);

}  // namespace yuz::headgen
