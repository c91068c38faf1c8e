#pragma once
// The landmarks the default head is built around, in millimetres (HEAD-NOTES averages).
// Origin: x = 0 on the midline, y = 0 at the height of the eye centres, z = 0 at the ear canals;
// +x is the face's own left, +y up, +z out of the face.

#include <glm/vec3.hpp>

namespace yuz::headgen {

struct HeadMeasures {
    // Every skin point but the inner mouth and the lid margins is seen once from here.
    glm::dvec3 star_center{0.0, -15.0, 10.0};

    glm::dvec3 eye_center{31.5, 0.0, 73.5};  // left eye; the right is its mirror image
    double eyeball_radius = 12.0;
    double cornea_radius = 7.8;
    double cornea_bulge = 2.5;  // cornea apex in front of the eyeball sphere
    double lid_radius = 14.2;   // the lids' outer surface is a sphere about the eye centre

    double stomion_y = -70.0;        // the line between the lips at the midline
    double mouth_half_width = 25.0;  // cheilion
    double lip_gap = 0.3;            // rest gap between the lips at the midline (lips closed)

    glm::dvec3 jaw_pivot{0.0, -15.0, 14.0};  // condyles, 14 mm in front of the ear canal
};

}  // namespace yuz::headgen
