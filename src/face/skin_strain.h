#pragma once
// How much and which way the posed skin is squeezed against its rest shape, per vertex: the
// input of the renderer's expression wrinkles (render/surface_detail.h), which furrow the skin
// across the direction it is compressed in.

#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace yuz {

// Per vertex, the compression tensor c d d^T in rest space: d the unit rest-surface direction
// the skin is shortened most along, c = 1 - (posed length / rest length) along d (0 where it is
// not shortened), averaged over the vertex's triangles by rest area. A tensor, not a vector,
// so that it interpolates across triangles and motion steps without d's sign mattering: its
// trace is the compression and a^T T a the share of it along a unit direction a. Zero at rest.
std::vector<glm::mat3> compression_tensors(const std::vector<glm::vec3>& rest,
                                           const std::vector<glm::vec3>& posed,
                                           const std::vector<glm::uvec3>& triangles);

}  // namespace yuz
