#pragma once
// The skin's wrinkle map: how deeply it creases where the muscles squeeze it (0..1 at every
// skin vertex), as film rigs paint one. Skin creases across the squeeze where it is thin and
// held to what lies under it: the forehead over the frontalis (raised brows), the root of the
// nose (a frown) and round the eyes' outer corners (crow's feet). Over the cheeks, round the
// mouth and along the jaw it bunches into folds and bulges instead: there the squeeze of a
// smile or of an opening jaw drew rows of furrows like scratches, so the map is 0 there.
// Beside the eyes' outer corners the skin is thin and its lines fine (crow's feet 2-4 mm apart,
// the forehead's about 7), so the map also sets the furrows' spacing there.
// On the forehead and between the brows the map also guides the furrows' course: raised brows
// line the forehead in long lines that run level across its middle and curve down over the
// temples, as the frontalis's fibres fan out, whatever way the muscles' pull turns the squeeze
// from one spot to the next (straight across it, the lines bent into a chevron over the middle);
// beside the eyes' outer corners it fans the crow's feet out from a point just beyond each.

#include <vector>

#include "head_shape.h"
#include "skin_mesh.h"

namespace yuz::headgen {

struct WrinkleMap {
    std::vector<double> depth;    // 0..1 per skin vertex (skin.attr's WRINKLE)
    std::vector<double> spacing;  // the share of the material's spacing (WRINKLE_SPACING)
    std::vector<double> guide;         // head units, lines along its level sets (FURROW_GUIDE)
    std::vector<double> guide_weight;  // 0..1 (FURROW_GUIDE_WEIGHT)
};

WrinkleMap skin_wrinkle_map(const HeadShape& shape, const SkinMesh& mesh);

}  // namespace yuz::headgen
