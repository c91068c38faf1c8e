#pragma once
// The outer ear (auricle) as a patch of the skin: a shell that stands off the side of the head,
// which the star-shaped rings cannot draw (a ray from the head's centre through the gap behind
// the ear meets the skin three times). Polar coordinates about the concha in the ear's plane:
// each column is a profile that runs in over the head's side beneath the ear, turns back at
// the ear's attachment, up the ear's back to the rim, rolls over the helix and runs down the
// front over the scapha, antihelix and concha into the ear canal. Columns lie in half-planes
// through the concha's axis, so no two of them cross, and a profile is a simple curve.

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

#include "head_shape.h"
#include "skin_mesh.h"

namespace yuz::headgen {

class EarPatch {
  public:
    EarPatch(const HeadShape& shape, int columns, int rings);

    // Whether a point of the left half's skin lies where the left ear's patch goes.
    bool covers(const dvec3& p) const;

    // Adds both ears (left built, right mirrored) and zips them into the holes left in `mesh`.
    void build_and_zip(SkinMesh& mesh) const;

  private:
    struct Frame {
        double r, theta;  // about the concha's centre, theta 0 up, 90 degrees back
    };
    Frame frame_of(const dvec3& p) const;
    double outline(double theta) const;                   // the rim's distance from the centre
    dvec3 on_head(double r, double theta) const;          // the head's side under (r, theta)
    std::vector<glm::dvec2> profile(double theta) const;  // (r, height off the head), dense
    dvec3 place(double theta, const glm::dvec2& rh) const;

    const HeadShape& shape_;
    int columns_, rings_;
    dvec3 centre_, up_, back_, out_;
};

}  // namespace yuz::headgen
