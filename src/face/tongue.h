#pragma once
// The tongue (thesis 4.6): four sections from the back (lowest z) to the tip, each with width,
// height, thickness, length and midline, about a base point; vertices by Table 4.2, polygons by
// Table 4.3, a hexagon of six polygons closing the tip, all mirrored across x = base x.

#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "state/face_state.h"

namespace yuz {

// The twelve vertices of Table 4.2 for one section, on the -x side, in tongue units.
struct TongueSectionVertices {
    glm::dvec3 m, m_prime, m_prev, m_prime_prev, a, b, c, d, e, f, g, h;
};

// Table 4.2 for section i (0 = the back).
TongueSectionVertices tongue_section_vertices(const TongueShape& shape, int i);

struct TongueMesh {
    std::vector<glm::vec3> positions;   // tongue units
    std::vector<glm::uvec3> triangles;  // counter-clockwise seen from outside
};

// The whole tongue. Its topology is the same for every shape: 52 vertices (five rings of ten
// and a tip centre per side) and 92 triangles (20 per section, 6 per side at the tip).
TongueMesh build_tongue(const TongueShape& shape);

}  // namespace yuz
