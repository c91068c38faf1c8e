#pragma once
// What the renderer hands the ray-tracing kernel for one frame: plain arrays, no Embree types.
// Every time-varying array has one entry per motion time step (1 = no motion blur); Embree
// interpolates linearly between steps spread evenly over the shutter, time 0..1.

#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace yuz::accel {

struct TriangleMeshInput {
    // Deforming mesh: world-space positions per step. Rigid mesh: object-space positions
    // (one step) placed by `transforms` (one per step), traced as an Embree instance.
    std::vector<std::span<const glm::vec3>> positions;
    std::span<const glm::uvec3> triangles;
    bool rigid = false;
    std::vector<glm::mat4> transforms;  // rigid only: object to world, per step
};

// Exact spheres (the eyes): centre xyz and radius w, per step.
struct SphereSetInput {
    std::vector<std::span<const glm::vec4>> spheres;
};

struct GeometryInput {
    int time_steps = 1;
    std::vector<TriangleMeshInput> meshes;
    std::vector<SphereSetInput> sphere_sets;
};

}  // namespace yuz::accel
