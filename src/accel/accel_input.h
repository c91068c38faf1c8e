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

// Hair strands as round linear curves: cones between control points, joined by spheres.
// Control points xyz and radius w, per step; `segments` holds the index of each segment's
// first control point, and `flags` (one byte a segment, RTCCurveFlags) whether it joins a
// segment before and after it, so a strand is one smooth tube with no inner caps.
struct CurveSetInput {
    std::vector<std::span<const glm::vec4>> points;
    std::span<const std::uint32_t> segments;
    std::span<const std::uint8_t> flags;
};

struct GeometryInput {
    int time_steps = 1;
    std::vector<TriangleMeshInput> meshes;
    std::vector<SphereSetInput> sphere_sets;
    std::vector<CurveSetInput> curve_sets;
};

}  // namespace yuz::accel
