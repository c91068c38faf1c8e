#pragma once
// The skin's complexion: a linear RGB multiplier of the albedo at every skin vertex, made from
// its rest position, so the face is not one even colour. Where more blood shows under the skin
// (cheeks, the nose's tip and wings, the ears, the chin) it is redder; round the eyes a little
// darker and bluer-purple; over a man's shaved beard (upper lip, chin, jaw line, lower cheeks
// and down the throat) darker and blue-grey; the forehead a little yellower, the neck paler.
// Every change is a few percent with soft borders and mirror-symmetric; the renderer's mottle
// adds the small-scale irregularity on top.

#include <vector>

#include "head_shape.h"
#include "skin_mesh.h"

namespace yuz::headgen {

// One tint per mesh vertex; 1 on vertices of no skin or brow triangle (lips, nostrils, inner
// mouth, caruncles keep their own materials' colour).
std::vector<dvec3> skin_complexion(const HeadShape& shape, const SkinMesh& mesh);

}  // namespace yuz::headgen
