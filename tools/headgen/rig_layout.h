#pragma once
// The rig of the default head (thesis chapter 4): region tags, jaw and lid weights per vertex,
// the 39 muscles placed on the anatomy, jaw, eyes, lids, teeth and tongue.

#include <string>
#include <vector>

#include "head_shape.h"
#include "skin_builder.h"

namespace yuz::headgen {

struct VertexRig {
    const char* tag = "NONE";  // UPPER, LOWER, BOTH, NONE or EYEBLINK
    double jaw = 0;
    char lid = '-';  // '-', 'L' or 'R'
    double lid_weight = 0;
};

struct MuscleSpec {
    std::string name;
    dvec3 attachment, insertion;
    double fall_start = 0, fall_finish = 0, zone_degrees = 0, clamp = 1;
    std::string tag;
    // "left" or "right" for a lower lid's raiser, which that eye's blink relaxes; else empty.
    std::string yields_to_blink;
};

struct RigLayout {
    std::vector<VertexRig> vertices;
    std::vector<MuscleSpec> muscles;
    dvec3 jaw_pivot;
    double jaw_max_degrees = 30;
    dvec3 eye_center;  // left eye
    double lid_closed_degrees = 0;
    dvec3 stomion;  // the middle of the line between the lips
    double mouth_half_width = 25;  // from the stomion to each corner (cheilion) along x
    dvec3 incisor_point;
    dvec3 tongue_origin;
    double tongue_scale = 1;
};

RigLayout layout_rig(const HeadShape& shape, const SkinBuild& skin);

// The 39 muscles, left/right pairs then the five Orbicularis Oris and the rest.
std::vector<MuscleSpec> default_muscles(const HeadShape& shape);

}  // namespace yuz::headgen
