#pragma once
// Unidirectional path tracing with next-event estimation and multiple importance sampling
// (power heuristic). Path length counts surface vertices as Embree's tutorial does: 1 is the
// camera ray and its shadow rays (direct light only). Russian roulette after three vertices.

#include <cstdint>
#include <cstdio>
#include <vector>

#include <glm/vec3.hpp>

#include "accel/accel_scene.h"
#include "render/frame_scene.h"
#include "render/sampler.h"
#include "render/surface.h"

namespace yuz::render {

// Light-only and BSDF-only exist to test that MIS changes noise, never the mean.
enum class Strategy { Mis, LightOnly, BsdfOnly };

struct RecordedRay {
    accel::Ray ray;
    bool shadow = false;
};

struct IntegratorSettings {
    int max_depth = 6;
    Strategy strategy = Strategy::Mis;
    int roulette_depth = 3;
};

struct PathResult {
    Color radiance{0.0f};
    // Light reflected at the first vertex, split by the lobe that reflected it (when
    // TraceContext::split_lobes).
    Color diffuse{0.0f}, specular{0.0f};
    bool hit = false;  // the camera ray hit a surface or an area light (alpha)
    bool surface = false;
    glm::vec3 albedo{0.0f}, normal{0.0f}, position{0.0f};
    std::uint32_t part = 0, material = 0;
    std::uint32_t rays = 0;  // intersection and shadow queries
};

struct TraceContext {
    const FrameScene* scene = nullptr;
    const accel::AccelScene* accel = nullptr;
    IntegratorSettings settings;
    bool area_lights = true;   // false: no light can be hit, so rays skip the light tests
    bool split_lobes = true;   // false: PathResult::diffuse and specular stay zero (no layer)
    std::FILE* log = nullptr;  // --debug-pixel: one line per vertex
    std::vector<RecordedRay>* record = nullptr;  // rays for the raw-traversal benchmark
};

// A camera path's first vertex, worked out before the path is traced: its surface point and
// the answers of its delta lights' shadow rays. One pixel's camera rays hit nearly one point,
// so their shadow rays toward one distant light (the sun) leave together in one direction and
// go to the kernel as a packet, like the camera rays themselves.
struct FirstVertex {
    SurfacePoint sp;
    // bit i for scene.lights[i] (the first 32): its shadow ray was traced, and was blocked.
    std::uint32_t shadow_known = 0, shadow_blocked = 0;
};

// FirstVertex of each camera ray with use[k] set that hit a surface, the shadow rays traced as
// packets (one per delta light); for surfaces lit from under the skin, whose light is gathered
// from other points, only the surface point. Returns the shadow rays traced. (Shadow rays of
// the sky, in random directions, stay single: as packets they traced slower, not faster.)
std::uint32_t prepare_first_vertices(const TraceContext& ctx, const accel::Ray* camera_rays,
                                     const accel::Hit* camera_hits, const bool* use, int count,
                                     FirstVertex* first);

// first_hit: what camera_ray hits, when the caller has traced it already (in a packet of the
// pixel's camera rays); null to trace it here. first: its first vertex worked out already
// (prepare_first_vertices), or null.
PathResult trace_path(const TraceContext& ctx, const accel::Ray& camera_ray, PixelSampler& sampler,
                      const accel::Hit* first_hit = nullptr, const FirstVertex* first = nullptr);

// trace_path of a camera ray traced already. One that hit nothing (no surface, no area light)
// takes a short way with the same result when nothing is logged or recorded: more than half the
// camera rays of a head's frame miss it, and a miss is then a few loads instead of a call into
// the whole path loop.
PathResult trace_camera_path(const TraceContext& ctx, const accel::Ray& camera_ray,
                             PixelSampler& sampler, const accel::Hit& camera_hit,
                             const FirstVertex* first = nullptr);

}  // namespace yuz::render
