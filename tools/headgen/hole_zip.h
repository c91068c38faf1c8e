#pragma once
// Patches (an eye opening, an ear) replace a disc of the mouth-centred rings: the rings' quads
// under the patch are left out, which leaves a hole in the skin, and the patch's outermost
// ring is zipped to the hole's edge. These are the two steps every patch shares.

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "skin_mesh.h"
#include "smooth_math.h"

namespace yuz::headgen {

// The boundary loop of a hole on the left half (x > 0) of `mesh` nearest `near` (by its
// vertices' mean). Throws if a hole reaches the midline or a boundary is not a simple loop.
std::vector<std::uint32_t> left_hole_near(const SkinMesh& mesh, const dvec3& near);

// Triangles joining the patch's outer ring to the hole's loop (their orders need not agree:
// `angle_of` gives a point's angle round the patch's centre, from which the loops' senses
// are compared). Each step advances along whichever loop gives the shorter new edge.
std::vector<std::array<std::uint32_t, 3>> zip_loops(
    const SkinMesh& mesh, const std::vector<std::uint32_t>& outer, std::vector<std::uint32_t> hole,
    const std::function<double(const dvec3&)>& angle_of);

// Adds `tris` (built on the left half) with their parts, and their mirror images.
void add_mirrored(SkinMesh& mesh, const std::vector<std::array<std::uint32_t, 3>>& tris,
                  const std::vector<Part>& parts);

}  // namespace yuz::headgen
