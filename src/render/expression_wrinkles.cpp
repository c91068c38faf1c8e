#include "render/expression_wrinkles.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "render/gradient_noise.h"
#include "render/relief.h"

namespace yuz::render {
namespace {

// The furrows across direction `across` (unit, in the plane of head axes u and v; the family
// keeps it fixed, so the spacing never drifts as the squeeze's direction turns): the height
// gradient, and the darkening of the grooves, for walls of slope up to `slope`.
struct Furrows {
    glm::vec3 gradient{0.0f};
    float groove = 0;
};
Furrows furrows(const glm::vec3& pref, const glm::vec3& across, float spacing, float slope,
                int family) {
    Furrows out;
    const glm::vec3 offset(7.3f * family + 3.1f, 2.9f * family + 11.0f, 5.7f * family);
    // The lines wander by about a quarter of their spacing over several of them.
    glm::vec3 g_warp;
    const float warp = gradient_noise(pref / (5.0f * spacing) + offset, &g_warp);
    const float phase = glm::dot(pref, across) / spacing + 0.25f * warp;
    const glm::vec3 grad_phase = across / spacing + 0.25f * g_warp / (5.0f * spacing);
    const float index = std::floor(phase + 0.5f);
    const float d = phase - index;  // from the nearest furrow, in spacings
    // Each furrow runs a few spacings, fades out and may start again further on; its own noise,
    // so neighbours end in different places.
    const float along = gradient_noise(
        pref / (3.0f * spacing) + offset + glm::vec3(0.37f, 0.73f, 0.19f) * index, nullptr);
    const float strength = smoothstep(-0.3f, 0.3f, along);
    if (strength <= 0) return out;
    // A groove of Gaussian section a fifth of the spacing wide, its steepest wall of slope
    // `slope * strength`.
    const Groove groove = gaussian_groove(d, 0.22f, slope * strength, spacing, grad_phase);
    out.gradient = groove.gradient;
    out.groove = strength * groove.floor;
    return out;
}

}  // namespace

WrinkleDetail wrinkle_detail(const Material& m, const glm::vec3& pref, const glm::mat3& compression,
                             const glm::vec3& ns, float spacing_share) {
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

    // Furrow families are drawn in the head's axis planes, blended by how squarely the
    // surface faces each (triplanar), at eight fixed angles in each plane: each family is
    // straight lines of the rest space, evenly spaced, and the squeeze's direction only picks
    // how much of each shows.
    static const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    static const int plane_axes[3][2] = {{2, 1}, {0, 2}, {0, 1}};  // facing x, y, z
    const glm::vec3 facing = ns * ns * ns * ns;
    const float facing_sum = facing.x + facing.y + facing.z;
    glm::vec3 gradient(0.0f);
    float groove = 0;
    for (int plane = 0; plane < 3; ++plane) {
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
            const float w = plane_weight * weight[j] / total;
            if (w < 0.08f) continue;
            for (int k = 0; k < 2; ++k) {
                if (halving_share[k] < 0.02f) continue;
                const Furrows f =
                    furrows(pref, across[j], halving_spacing[k], depth, plane * 8 + j);
                gradient += halving_share[k] * w * f.gradient;
                groove += halving_share[k] * w * f.groove;
            }
        }
    }
    out.normal = bent_normal(ns, gradient);
    out.tint = Color(1.0f - 0.5f * depth * groove);
    return out;
}

}  // namespace yuz::render
