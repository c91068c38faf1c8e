#pragma once
// What a ray hit, rebuilt from the kernel's hit record and the frame's own vertex data at the
// ray's time: the point, geometric and smooth shading normals (both facing the ray), and the
// material and part. Secondary rays leave from a point lifted off the flat triangle toward
// the smooth surface the normals describe (Hanika 2021, "Hacking the shadow terminator"), so
// coarse meshes do not show the faceted shadow terminator of smooth shading.

#include <cstdint>

#include <glm/vec3.hpp>

#include "accel/ray_query.h"
#include "render/frame_scene.h"
#include "render/sampling.h"

namespace yuz::render {

struct SurfacePoint {
    glm::vec3 p{0.0f};       // on the flat triangle (or exact sphere)
    glm::vec3 lifted{0.0f};  // shading point for rays leaving the front side
    glm::vec3 ng{0.0f};      // geometric normal, facing the incoming ray
    glm::vec3 ns{0.0f};      // shading normal, on the same side as ng
    std::uint32_t material = 0, part = 0;
    float offset = 0;   // distance that keeps spawned rays off this surface
    bool back = false;  // the ray met the mesh's back (against its winding), so ng is flipped
    // Surface detail (render/surface_detail.h) of a mesh with rest positions: ns is already
    // bent by the pores and the lips' furrows; tint scales the material's albedo here (the
    // mesh's per-vertex tint, the skin's complexion, times the mottle and the lips' shade).
    Color tint{1.0f};
    float coat = 1;  // the share of the material's clear coat here (the lips' moisture)
};

// with_detail false: the plain surface, without the pores' bent normal and the mottle's tint
// (where light leaves the skin after scattering under it, which blurs both away).
SurfacePoint surface_point(const FrameScene& scene, const accel::Hit& hit, const accel::Ray& ray,
                           bool with_detail = true);

// A ray leaving the surface along dir (unit): from the lifted point on the front side, from
// the flat surface pushed through it when dir goes behind (wrapped diffuse).
accel::Ray spawn_ray(const SurfacePoint& sp, const glm::vec3& dir, float time);
// A shadow ray toward the point `distance` along dir from sp.lifted (infinite for distant
// lights and the environment).
accel::Ray spawn_shadow_ray(const SurfacePoint& sp, const glm::vec3& dir, float distance,
                            float time);

}  // namespace yuz::render
