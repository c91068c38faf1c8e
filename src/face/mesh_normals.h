#pragma once
// Smooth shading normals of a triangle mesh.

#include <vector>

#include <glm/vec3.hpp>

namespace yuz {

// Area-weighted vertex normals (the sum of the unnormalised face normals round each vertex),
// unit length; a vertex on no triangle, or only on degenerate ones, gets +z.
std::vector<glm::vec3> smooth_normals(const std::vector<glm::vec3>& positions,
                                      const std::vector<glm::uvec3>& triangles);

}  // namespace yuz
