#include "render/subsurface.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

namespace yuz::render {
namespace {

// 99% of the profile lies within 13 d: 1/4 e^{-13} + 3/4 e^{-13/3} = 0.0099.
constexpr float kRadiusCut = 13.0f;
// Axis choice: mostly the normal, which finds the exit on gently curved skin; the tangents
// find it where the surface folds, as in a lip's corner or an ear's rim. (pbrt and Cycles
// use 1/2, 1/4, 1/4; on a face most tangent chords miss, and every miss ends a path.)
constexpr std::array<float, 3> kAxisProbability{0.9f, 0.05f, 0.05f};
constexpr int kMaxChordHits = 8;

// The share of the profile inside r: 1 - 1/4 e^{-r/d} - 3/4 e^{-r/3d}.
float cdf(float d, float r) {
    return 1.0f - 0.25f * std::exp(-r / d) - 0.75f * std::exp(-r / (3 * d));
}

// Whether light under the skin can go from `entry` to `exit` without leaving it: the straight
// segment between them, each end taken under its surface by a quarter of their distance, meets
// no surface. Across an air gap (closed lips, a closed eye's seam) it meets the two faces of
// the gap, and such an exit does not count: without this the probe finds skin facing skin
// across the gap as often as the skin beside the entry, a slit reflects nearly twice its
// albedo, and light bouncing in it gains at every bounce. The ends' depth lets the segment
// pass under skin that curves inward by up to a quarter of the distance over its length (a
// radius of curvature down to half the distance).
bool through_the_skin(const accel::AccelScene& accel, const SurfacePoint& entry,
                      const SurfacePoint& exit, float time, std::uint32_t& rays) {
    const float distance = glm::distance(entry.p, exit.p);
    const float offset = std::max(entry.offset, exit.offset);
    if (distance <= 4 * offset) return true;
    const float depth = std::max(0.25f * distance, 2 * offset);
    const glm::vec3 a = entry.p - depth * entry.ng;
    const glm::vec3 b = exit.p - depth * exit.ng;
    const float length = glm::distance(a, b);
    if (!(length > 0)) return true;
    accel::Ray segment;
    segment.origin = a;
    segment.direction = (b - a) / length;
    segment.tfar = length;
    segment.time = time;
    ++rays;
    return !accel.occluded(segment);
}

// The chance of drawing each channel's profile: in proportion to the light it carries, with
// a tenth of the draws spread evenly, so a channel that carries little is still drawn now and
// then and its weight (albedo times profile over the mixture's density) stays bounded.
std::array<float, 3> channel_probabilities(const Color& weight) {
    const float total = weight.x + weight.y + weight.z;
    std::array<float, 3> q{1.0f / 3, 1.0f / 3, 1.0f / 3};
    if (!(total > 0) || !std::isfinite(total)) return q;
    for (int c = 0; c < 3; ++c)
        q[static_cast<std::size_t>(c)] = 0.1f / 3 + 0.9f * std::max(weight[c], 0.0f) / total;
    return q;
}

}  // namespace

DiffusionProfile DiffusionProfile::make(float albedo, float mean_free_path) {
    // Burley's fit for diffuse surface transmission (his equation 6), the shape d = l / s.
    const float a = std::clamp(albedo, 0.0f, 1.0f);
    const float s = 1.9f - a + 3.5f * (a - 0.8f) * (a - 0.8f);
    DiffusionProfile p;
    p.d = std::max(mean_free_path, 1e-6f) / s;
    p.r_max = kRadiusCut * p.d;
    return p;
}

float DiffusionProfile::eval(float r) const {
    if (r >= r_max) return 0.0f;
    r = std::max(r, 1e-6f * d);
    // Renormalized to the part inside r_max, which is all that sampling can find.
    return (std::exp(-r / d) + std::exp(-r / (3 * d))) / (8 * kPi * d * r * cdf(d, r_max));
}

float DiffusionProfile::pdf_radius(float r) const {
    if (r < 0 || r >= r_max) return 0.0f;
    return 0.25f / d * (std::exp(-r / d) + std::exp(-r / (3 * d))) / cdf(d, r_max);
}

float DiffusionProfile::pdf_disk(float r) const {
    return pdf_radius(r) / (2 * kPi * std::max(r, 1e-6f * d));
}

float DiffusionProfile::sample_radius(float u) const {
    // Pick an exponential by its mass inside r_max, then invert its truncated CDF.
    const float near_mass = 0.25f * (1.0f - std::exp(-r_max / d));
    const float far_mass = 0.75f * (1.0f - std::exp(-r_max / (3 * d)));
    const float p_near = near_mass / (near_mass + far_mass);
    float scale, v;
    if (u < p_near) {
        scale = d;
        v = u / p_near;
    } else {
        scale = 3 * d;
        v = (u - p_near) / (1.0f - p_near);
    }
    const float r = -scale * std::log1p(-v * (1.0f - std::exp(-r_max / scale)));
    return std::min(r, 0x1.fffffep-1f * r_max);
}

std::optional<SubsurfaceExit> sample_subsurface_exit(const SubsurfaceQuery& query,
                                                     const SurfacePoint& entry, int channel,
                                                     glm::vec2 u1, glm::vec2 u2,
                                                     std::uint32_t& rays) {
    const FrameScene& scene = *query.scene;
    std::array<DiffusionProfile, 3> profile;
    for (int c = 0; c < 3; ++c)
        profile[c] = DiffusionProfile::make(query.albedo[c], query.mean_free_path[c]);

    // The three probe axes: the normal first, then the tangents.
    const Frame frame(entry.ng);
    const std::array<glm::vec3, 3> axes{frame.n, frame.t, frame.b};
    int axis = 0;
    float u = u1.x;
    if (u < kAxisProbability[0]) {
        u /= kAxisProbability[0];
    } else if (u < kAxisProbability[0] + kAxisProbability[1]) {
        axis = 1;
        u = (u - kAxisProbability[0]) / kAxisProbability[1];
    } else {
        axis = 2;
        u = (u - kAxisProbability[0] - kAxisProbability[1]) / kAxisProbability[2];
    }
    const std::array<float, 3> q = channel_probabilities(query.channel_weight);
    if (channel == kAnyChannel) channel = pick_in_proportion(q, u);
    const DiffusionProfile& pc = profile[static_cast<std::size_t>(channel)];
    if (pc.d * kRadiusCut <= 0) return std::nullopt;
    const float r = pc.sample_radius(u1.y);
    const float phi = 2 * kPi * u2.x;
    const glm::vec3& along = axes[static_cast<std::size_t>(axis)];
    const glm::vec3& a1 = axes[static_cast<std::size_t>((axis + 1) % 3)];
    const glm::vec3& a2 = axes[static_cast<std::size_t>((axis + 2) % 3)];
    const float half = std::sqrt(std::max(pc.r_max * pc.r_max - r * r, 0.0f));

    // The chord through the sphere of radius r_max, parallel to the axis; every crossing of
    // this mesh's scattering surface on it is a candidate exit.
    accel::Ray chord;
    chord.origin = entry.p + r * (std::cos(phi) * a1 + std::sin(phi) * a2) + half * along;
    chord.direction = -along;
    chord.tfar = 2 * half;
    chord.time = query.time;
    std::array<accel::Hit, kMaxChordHits> found;
    int n_found = 0;
    const float step = 1e-4f * pc.r_max + entry.offset;
    for (int k = 0; k < 2 * kMaxChordHits && n_found < kMaxChordHits; ++k) {
        const accel::Hit hit = query.accel->intersect(chord);
        ++rays;
        if (!hit.hit()) break;
        if (hit.kind == accel::HitKind::Mesh && hit.index == query.mesh) {
            const SceneMesh& m = scene.meshes[hit.index];
            if (scene.materials[m.triangle_material[hit.primitive]].scatters_below())
                found[static_cast<std::size_t>(n_found++)] = hit;
        }
        chord.tnear = hit.t + step;
        if (chord.tnear >= chord.tfar) break;
    }
    // Each hit as seen from outside the mesh, whichever way the chord crossed it; only those
    // that light under the skin can reach from the entry are candidates.
    std::array<SurfacePoint, kMaxChordHits> candidates;
    int n_reached = 0;
    for (int k = 0; k < n_found; ++k) {
        const accel::Hit& hit = found[static_cast<std::size_t>(k)];
        SurfacePoint sp = surface_point(scene, hit, chord, false);
        if (sp.back) {
            accel::Ray outside = chord;
            outside.direction = along;
            sp = surface_point(scene, hit, outside, false);
        }
        if (hit.primitive == query.triangle ||
            through_the_skin(*query.accel, entry, sp, query.time, rays))
            candidates[static_cast<std::size_t>(n_reached++)] = sp;
    }
    n_found = n_reached;
    if (n_found == 0) return std::nullopt;
    const int pick = std::min(static_cast<int>(u2.y * static_cast<float>(n_found)), n_found - 1);
    SubsurfaceExit exit;
    exit.sp = candidates[static_cast<std::size_t>(pick)];

    // Density of this exit over area: every axis and channel whose chords could have met it.
    const glm::vec3 offset = exit.sp.p - entry.p;
    const float distance = glm::length(offset);
    float pdf = 0;
    for (int k = 0; k < 3; ++k) {
        const float h = glm::dot(offset, axes[static_cast<std::size_t>(k)]);
        const float r_proj = std::sqrt(std::max(distance * distance - h * h, 0.0f));
        const float cos_n = std::abs(glm::dot(exit.sp.ng, axes[static_cast<std::size_t>(k)]));
        for (std::size_t c = 0; c < 3; ++c) {
            const DiffusionProfile& p = profile[c];
            if (distance < p.r_max)
                pdf += kAxisProbability[static_cast<std::size_t>(k)] * q[c] * p.pdf_disk(r_proj) *
                       cos_n;
        }
    }
    pdf /= static_cast<float>(n_found);
    if (!(pdf > 0)) return std::nullopt;
    for (int c = 0; c < 3; ++c)
        exit.weight[c] =
            query.albedo[c] * profile[static_cast<std::size_t>(c)].eval(distance) / pdf;
    // On flat skin a channel's weight times its chance of being drawn stays below 1 / 0.9 (an
    // exit only that channel's profile reaches: 3 / 0.9 with equal chances); far above that it
    // is an exit in a fold that only a rarely picked tangent chord finds, which would be a lone
    // bright pixel. Such weights are scaled down to that bound, which loses a little light in
    // folds and never adds any.
    const float bound = 1.0f / kAxisProbability[0];
    float top = 0;
    for (int c = 0; c < 3; ++c)
        top = std::max(top, exit.weight[c] * q[static_cast<std::size_t>(c)]);
    if (top > bound) exit.weight *= bound / top;
    return exit;
}

}  // namespace yuz::render
