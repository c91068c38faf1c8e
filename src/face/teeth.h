#pragma once
// The teeth (thesis 4.5): 32 teeth. Half of the upper row is modelled along the dental arch (a
// parabola through the incisors bending into straight rows of back teeth), half of the lower
// row, with the lower teeth's own sizes, along the same arch reflected about the occlusal
// plane, and both halves are mirrored across the sagittal plane; the lower row is scaled down
// and moved back, and turns with the jaw. Each crown is lofted from anatomical sections: flat
// thin cutting edges on the incisors, a cusp on the canines, cusps and a fossa behind.

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace yuz {

struct TeethParams {
    glm::vec3 incisor_point{0.0f};  // front centre of the upper incisors' cutting edge
    float arch_width = 54;          // across the second molars' centres (head units)
    float arch_depth = 38;          // incisors to the second molars' centres
    // The arch's form, 0..1: how much of its depth is the square share (the front flat, the
    // sides parallel) rather than the parabolic one. A tapered arch (lower) holds the canines
    // in, close behind the mouth's corners, while the molars stand wide apart.
    float arch_squareness = 0.5f;
    float lower_scale = 0.94f;
    glm::vec3 lower_offset{0.0f, -1.0f, -2.5f};
    // Tessellation of each tooth: 0 is the thesis's five-sided prism (10 vertices, 16
    // triangles); level L >= 1 a rounded crown lofted from a profile, finer with L.
    int detail = 2;
    float units_per_mm = 1;  // tooth sizes are anatomical millimetres scaled by this
};

// One row of teeth as a triangle mesh; every tooth is its own closed piece.
struct TeethRow {
    std::vector<glm::vec3> positions;
    std::vector<glm::uvec3> triangles;              // counter-clockwise seen from outside
    std::vector<std::uint32_t> tooth_first_vertex;  // where each tooth's vertices begin
};

struct TeethMeshes {
    TeethRow upper, lower;  // 16 teeth each, lower in its rest place (jaw closed)
    // Each row's gum: one closed band over the teeth's necks along the arch (no teeth listed
    // in tooth_first_vertex); the lower one rides with the jaw like its row.
    TeethRow upper_gum, lower_gum;
};

TeethMeshes build_teeth(const TeethParams& params);

// One tooth in its own frame: x across (mesiodistal), y from the cutting edge (0) towards the
// root, z labial (out of the mouth) from -thickness to 0.
TeethRow build_tooth(float width, float height, float thickness, int kind, int detail);

}  // namespace yuz
