#pragma once
// Loop subdivision (Loop 1987) for render-time refinement. The topology of the refined mesh
// depends only on the control mesh's triangles, so it is built once (LoopRefiner) and each
// pose only evaluates the stencils: every pose of a head refines to the same topology.

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace yuz {

class LoopRefiner {
  public:
    // `levels` subdivision steps of a mesh with `vertex_count` vertices; level 0 is the
    // control mesh itself. Boundary edges (on one triangle) follow the cubic B-spline boundary
    // rules, so open meshes (the face, the lip cut) keep their borders.
    LoopRefiner(std::size_t vertex_count, const std::vector<glm::uvec3>& triangles,
                const std::vector<std::uint32_t>& triangle_material, int levels);

    std::vector<glm::vec3> refine(const std::vector<glm::vec3>& control) const;
    const std::vector<glm::uvec3>& triangles() const { return triangles_; }
    const std::vector<std::uint32_t>& triangle_material() const { return materials_; }

  private:
    struct Weight {
        std::uint32_t index;
        float weight;
    };
    // One level: each new vertex as a weighted sum of the previous level's vertices.
    struct Level {
        std::vector<std::uint32_t> offsets;  // size new_count + 1
        std::vector<Weight> weights;
    };
    std::vector<Level> levels_;
    std::vector<glm::uvec3> triangles_;
    std::vector<std::uint32_t> materials_;
};

}  // namespace yuz
