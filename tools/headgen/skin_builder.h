#pragma once
// Builds the skin: rings around the mouth that run from the throat, out through the lips and
// over the whole head to a pole at the back; rings around each eye opening zipped into them.
// The outer rings are placed by rays from the head's star centre (HeadShape::cast), so they
// cannot cross one another; the inner mouth and the lid margins are placed explicitly.

#include "head_shape.h"
#include "skin_mesh.h"

namespace yuz::headgen {

struct SkinBuild {
    SkinMesh mesh;
    double lid_closed_degrees = 0;  // upper lid turn that lays its margin on the lower lid
};

struct SkinResolution {
    int around_mouth = 256;  // vertices on each ring around the mouth (multiple of 8)
    int mouth_rings = 44;    // rings of the inner mouth
    int around_eye = 112;    // vertices on each ring around an eye (even)
    int around_ear = 128;    // columns round an ear
    int ear_rings = 64;      // rings from the head's side under the ear into its canal
};

SkinBuild build_skin(const HeadShape& shape, const SkinResolution& res);

}  // namespace yuz::headgen
