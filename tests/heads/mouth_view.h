#pragma once
// What a viewer straight in front of the face sees of the mouth: rays along -z through a grid
// over the lips, each reporting the part and material it meets first (skin, lips, teeth,
// gums, tongue, the inner mouth). The contact sheets' letter camera looks at the mouth from
// 335 mm ahead and 13 mm above, within 2.5 degrees of these rays.

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "face/posed_head.h"

namespace yuz::test {

struct SeenPoint {
    std::string part;      // "face", "teeth_upper", "teeth_lower", "tongue"; empty: nothing
    std::string material;  // the material's name ("teeth", "gums", "lips", ...)
    glm::dvec3 at{0.0};    // where the ray meets it
};

class FrontRayGrid {
  public:
    // Only the triangles within `box_lo`..`box_hi` (in x and y) are kept.
    FrontRayGrid(const PosedHead& posed, glm::dvec2 box_lo, glm::dvec2 box_hi);
    SeenPoint seen(double x, double y) const;
    // The first triangle of `part` the same ray meets, whatever lies in front of it.
    SeenPoint first_of(double x, double y, const std::string& part) const;
    // Along the column at x, from y0 up to y1 in steps of dy: how many millimetres of it show
    // `part` with `material` first.
    double visible_height(double x, double y0, double y1, const std::string& part,
                          const std::string& material, double dy = 0.1) const;
    // A character map of what is seen, rows from y1 down to y0: '.' skin, 'L' lips, 'm' the
    // inner mouth, 'U'/'u' upper teeth/gums, 'W'/'w' lower teeth/gums, 'T' tongue.
    std::string map(double x0, double x1, double dx, double y0, double y1, double dy) const;

  private:
    // The first triangle along the ray at (x, y), of part `only_part` (an index into parts_)
    // or, if negative, of any part.
    SeenPoint nearest(double x, double y, int only_part) const;
    struct Tri {
        glm::dvec3 a, b, c;
        int part, material;
    };
    std::vector<Tri> tris_;
    // The triangles bucketed by the 1 mm cells (in x and y) their bounds overlap, so a ray
    // tests only its own cell's.
    glm::dvec2 lo_{0.0};
    int nx_ = 0, ny_ = 0;
    std::vector<std::vector<std::uint32_t>> cells_;
    std::vector<std::string> parts_, materials_;
};

}  // namespace yuz::test
