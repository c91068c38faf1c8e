#pragma once
// Cuts the outer skin's triangles along the borders of the lips, eyebrows and nostrils, so a
// region's material ends on a smooth curve instead of the grid's staircase of whole triangles.
// New vertices lie on the edges they split (the surface does not change shape); a split's
// mirror image is split the same way, so the skin stays symmetric.

#include "head_shape.h"
#include "skin_mesh.h"

namespace yuz::headgen {

// Splits every outer-skin triangle a border crosses and gives each triangle the part its side
// of the borders belongs to. Inner-mouth triangles are left as they are.
void cut_region_borders(const HeadShape& shape, SkinMesh& mesh);

}  // namespace yuz::headgen
