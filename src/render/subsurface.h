#pragma once
// Light that enters the skin at one point and leaves it at another, a few millimetres away:
// the separable BSSRDF with Christensen and Burley's normalized diffusion profile (2015,
// "Approximate Reflectance Profiles for Efficient Subsurface Scattering"), sampled as pbrt-v3
// and Cycles sample it. An exit point is found by probing the surface along a chord through a
// sphere about the entry point: a radius is drawn from one colour channel's profile, a point
// on a disk about one of three axes (the normal half the time, each tangent a quarter), and
// the chord through that point parallel to the axis is intersected with the same mesh. The
// exit's density sums over every axis and channel that could have found it (one-sample MIS),
// so flat skin reflects exactly the light a Lambert surface of the same albedo would, and
// red light, which travels furthest, softens shadow edges and glows through thin parts.

#include <cstdint>
#include <optional>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "accel/accel_scene.h"
#include "render/frame_scene.h"
#include "render/sampling.h"
#include "render/surface.h"

namespace yuz::render {

// Burley's profile for one channel: R(r) = A (e^{-r/d} + e^{-r/3d}) / (8 pi d r), which
// integrates to A over the plane. Over the radius (times 2 pi r) it is a mixture of two
// exponentials, 1/4 of scale d and 3/4 of scale 3d, which is how it is sampled. Radii are cut
// at r_max, where 99% of the profile lies within.
struct DiffusionProfile {
    float d = 1;
    float r_max = 13;

    // mean_free_path: the distance light travels in the medium (head units); albedo: the
    // surface's diffuse albedo in this channel, from which Burley's fit gives the shape d.
    static DiffusionProfile make(float albedo, float mean_free_path);
    // R(r) / A: the profile per unit area, for the albedo-free part of the weight.
    float eval(float r) const;
    // Density over the radius of sample_radius(), on [0, r_max].
    float pdf_radius(float r) const;
    float sample_radius(float u) const;
    // Density over the area of the disk's plane: pdf_radius / (2 pi r).
    float pdf_disk(float r) const;
};

struct SubsurfaceExit {
    SurfacePoint sp;  // the exit point, facing out of the mesh, without surface detail
    Color weight;     // Sp / pdf per channel: the albedo, on average, on a flat surface
};

// Where light that entered at `entry` (on mesh `mesh`, entry.ng pointing out) leaves.
// u1: picks the axis and, when `channel` is kAnyChannel, the colour channel whose profile
// draws the radius (x; by the query's channel weights), and the radius (y); u2: the angle on the disk (x) and which of the
// chord's hits (y). Only hits on the same mesh whose material scatters below its surface
// count, and only those that the straight way from the entry under the skin reaches without
// crossing air (not the far side of the slit between closed lips). The weight is always that
// of a channel picked at random by the channel weights (one-sample MIS), so with equal weights
// three exits drawn with channels 0, 1, 2, each weighted by a third, are the multi-sample
// estimate with the balance heuristic. Nothing
// when the chord finds no exit. Every intersection query the chord and those checks make is
// added to `rays`.
inline constexpr int kAnyChannel = -1;
struct SubsurfaceQuery {
    const FrameScene* scene = nullptr;
    const accel::AccelScene* accel = nullptr;
    std::uint32_t mesh = 0;
    Color albedo{0.0f};
    glm::vec3 mean_free_path{0.0f};
    float time = 0;
    // The entry's triangle: an exit on it is reached under the skin without a ray to check.
    std::uint32_t triangle = accel::kNoHit;
    // How much light each colour channel carries into the entry (the path's throughput times
    // the albedo): with kAnyChannel a channel's profile is drawn mostly in proportion to it, so
    // a path already tinted red (after a bounce off the lips) probes mostly with red's reach
    // instead of spending two thirds of its exits on the channels it hardly carries. Equal
    // weights draw each channel a third of the time.
    Color channel_weight{1.0f};
};
std::optional<SubsurfaceExit> sample_subsurface_exit(const SubsurfaceQuery& query,
                                                     const SurfacePoint& entry, int channel,
                                                     glm::vec2 u1, glm::vec2 u2,
                                                     std::uint32_t& rays);

}  // namespace yuz::render
