#include "render/expression_wrinkles.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "render/gradient_noise.h"
#include "render/relief.h"

namespace yuz::render {
namespace {

// How a set of furrows runs: its lines are the level sets of `course` (head units; its
// gradient `course_gradient` on the rest surface, per unit length), `spacing` apart, walls of
// slope up to `slope`; they wander by `wander` spacings and break off over about `run`
// spacings; `family` gives each set its own noise.
struct FurrowSet {
    float course = 0;
    glm::vec3 course_gradient{0.0f};
    float spacing = 1, slope = 0, wander = 0.25f, run = 3.0f;
    int family = 0;
};

// The height gradient of the furrows, and the darkening of their grooves.
struct Furrows {
    glm::vec3 gradient{0.0f};
    float groove = 0;
};
Furrows furrows(const glm::vec3& pref, const FurrowSet& set) {
    Furrows out;
    const float spacing = set.spacing;
    const int family = set.family;
    const glm::vec3 offset(7.3f * family + 3.1f, 2.9f * family + 11.0f, 5.7f * family);
    // The lines wander over several of them.
    glm::vec3 g_warp;
    const float warp = gradient_noise(pref / (5.0f * spacing) + offset, &g_warp);
    const float phase = set.course / spacing + set.wander * warp;
    const glm::vec3 grad_phase =
        set.course_gradient / spacing + set.wander * g_warp / (5.0f * spacing);
    const float index = std::floor(phase + 0.5f);
    const float d = phase - index;  // from the nearest furrow, in spacings
    // Each furrow runs a while, fades out and may start again further on; its own noise, so
    // neighbours end in different places.
    const float along = gradient_noise(
        pref / (set.run * spacing) + offset + glm::vec3(0.37f, 0.73f, 0.19f) * index, nullptr);
    const float strength = smoothstep(-0.3f, 0.3f, along);
    if (strength <= 0) return out;
    // A groove of Gaussian section a fifth of the spacing wide, its steepest wall of slope
    // `slope * strength`.
    const Groove groove = gaussian_groove(d, 0.22f, set.slope * strength, spacing, grad_phase);
    out.gradient = groove.gradient;
    out.groove = strength * groove.floor;
    return out;
}

}  // namespace

WrinkleDetail wrinkle_detail(const Material& m, const glm::vec3& pref, const glm::mat3& compression,
                             const glm::vec3& ns, float spacing_share, const FurrowGuide& guide) {
    WrinkleDetail out{ns};
    if (m.wrinkles <= 0) return out;
    const float c = compression[0][0] + compression[1][1] + compression[2][2];
    // Under 2% the skin takes up the squeeze unseen (and speech's small strains stay smooth);
    // the furrows are at their full depth from a fifth.
    const float depth = m.wrinkles * smoothstep(0.02f, 0.2f, c);
    if (depth <= 0) return out;
    // A finer spacing is drawn as a blend of the two halvings of the material's that bracket
    // it, each evenly spaced: lines whose spacing varied over the skin would bunch where it
    // changed, as their phase is measured from the head's origin (halving the spacing 50 mm
    // out shifts them by seven lines).
    const float octave = std::log2(1.0f / std::clamp(spacing_share, 0.125f, 1.0f));
    const float lower = std::floor(octave), finer = octave - lower;
    const float halving_share[2] = {1.0f - finer, finer};
    const float halving_spacing[2] = {m.wrinkle_spacing * std::exp2(-lower),
                                      m.wrinkle_spacing * std::exp2(-(lower + 1))};

    glm::vec3 gradient(0.0f);
    float groove = 0;
    // Both halvings of a set of furrows, each at its own spacing.
    const auto draw = [&](FurrowSet set, float weight) {
        for (int k = 0; k < 2; ++k) {
            if (halving_share[k] < 0.02f) continue;
            set.spacing = halving_spacing[k];
            const Furrows f = furrows(pref, set);
            gradient += halving_share[k] * weight * f.gradient;
            groove += halving_share[k] * weight * f.groove;
        }
    };

    // Where the head guides the furrows and the skin is squeezed along the guide's gradient
    // (fully within about 23 degrees of it, half at 36), they follow its level sets: long,
    // gently curving lines that keep their course as the squeeze's direction wanders over the
    // skin.
    float guided = 0;
    const float guide_slope = glm::length(guide.gradient);
    if (guide.weight > 0 && guide_slope > 1e-6f) {
        const glm::vec3 g = guide.gradient / guide_slope;
        guided = guide.weight * smoothstep(0.45f, 0.85f, glm::dot(g, compression * g) / c);
        if (guided > 0.02f)
            draw({.course = guide.value, .course_gradient = guide.gradient, .slope = depth,
                  .wander = 0.08f, .run = 6.0f, .family = 24},
                 guided);
    }

    // Elsewhere furrow families are drawn in the head's axis planes, blended by how squarely the
    // surface faces each (triplanar), at eight fixed angles in each plane: each family is
    // straight lines of the rest space, evenly spaced, and the squeeze's direction only picks
    // how much of each shows.
    static const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    static const int plane_axes[3][2] = {{2, 1}, {0, 2}, {0, 1}};  // facing x, y, z
    const glm::vec3 facing = ns * ns * ns * ns;
    const float facing_sum = facing.x + facing.y + facing.z;
    for (int plane = 0; plane < 3 && guided < 0.98f; ++plane) {
        const float plane_weight = facing[plane] / facing_sum;
        if (plane_weight < 0.02f) continue;
        const glm::vec3& u = axes[plane_axes[plane][0]];
        const glm::vec3& v = axes[plane_axes[plane][1]];
        const float tuu = glm::dot(u, compression * u), tvv = glm::dot(v, compression * v);
        const float tuv = glm::dot(u, compression * v);
        const float in_plane = tuu + tvv;
        if (!(in_plane > 1e-6f)) continue;
        constexpr int kFamilies = 8;
        float weight[kFamilies], total = 0;
        glm::vec3 across[kFamilies];
        for (int j = 0; j < kFamilies; ++j) {
            const float angle = 3.14159265f * static_cast<float>(j) / kFamilies;
            const float cu = std::cos(angle), cv = std::sin(angle);
            // The share of the squeeze along this family's direction across its lines.
            const float share = (cu * cu * tuu + 2 * cu * cv * tuv + cv * cv * tvv) / in_plane;
            weight[j] = std::pow(std::max(share, 0.0f), 24.0f);
            total += weight[j];
            across[j] = cu * u + cv * v;
        }
        for (int j = 0; j < kFamilies; ++j) {
            const float w = (1.0f - guided) * plane_weight * weight[j] / total;
            if (w < 0.08f) continue;
            draw({.course = glm::dot(pref, across[j]), .course_gradient = across[j],
                  .slope = depth, .family = plane * 8 + j},
                 w);
        }
    }
    out.normal = bent_normal(ns, gradient);
    out.tint = Color(1.0f - 0.5f * depth * groove);
    return out;
}

}  // namespace yuz::render
