#pragma once
// The skin's wrinkle map: how deeply it creases where the muscles squeeze it (0..1 at every
// skin vertex), as film rigs paint one. Skin creases across the squeeze where it is thin and
// held to what lies under it: the forehead over the frontalis (raised brows), the root of the
// nose (a frown) and round the eyes' outer corners (crow's feet). Over the cheeks, round the
// mouth and along the jaw it bunches into folds and bulges instead: there the squeeze of a
// smile or of an opening jaw drew rows of furrows like scratches, so the map is 0 there.

#include <vector>

#include "head_shape.h"
#include "skin_mesh.h"

namespace yuz::headgen {

std::vector<double> skin_wrinkle_map(const HeadShape& shape, const SkinMesh& mesh);

}  // namespace yuz::headgen
