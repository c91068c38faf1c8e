#include "render/surface_detail.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "render/gradient_noise.h"
#include "render/relief.h"

namespace yuz::render {

glm::vec3 pore_normal(const Material& m, const glm::vec3& pref, const glm::vec3& ns) {
    if (m.pores <= 0) return ns;
    // Relief in units of the pore size at q = rest position / pore size: isolated pits where
    // the noise peaks (the pores) over a finer, shallower grain. The gradient is per pore
    // size, so `pores` is the relief's slope, about the angle it bends the normal.
    const glm::vec3 q = pref / m.pore_size;
    glm::vec3 g_pits, g_grain;
    const float n = gradient_noise(q, &g_pits);
    gradient_noise(q * 2.7f + glm::vec3(17.0f, 3.0f, 5.0f), &g_grain);
    // pits = smoothstep(0.2, 0.55, n): its slope where it rises, zero elsewhere.
    const float t = std::clamp((n - 0.2f) / 0.35f, 0.0f, 1.0f);
    const float dpits = 6.0f * t * (1.0f - t) / 0.35f;
    const glm::vec3 g = -0.5f * dpits * g_pits + 0.25f * 2.7f * g_grain;
    return bent_normal(ns, g, m.pores);
}

Color mottle_tint(const Material& m, const glm::vec3& pref) {
    if (m.mottle <= 0) return Color(1.0f);
    const glm::vec3 q = pref / m.pore_size;
    // Patches about 24 and 8 pores across (12 and 4 mm for 0.5 mm pores); the fine ones also
    // shift the hue a little toward red, as blood under thinner skin does.
    const float broad = gradient_noise(q / 24.0f, nullptr);
    const float fine = gradient_noise(q / 8.0f + glm::vec3(11.0f, 7.0f, 19.0f), nullptr);
    const float v = 1.4f * (0.65f * broad + 0.35f * fine);
    const float red = 0.5f * fine;
    const Color tint(1.0f + m.mottle * (v + red), 1.0f + m.mottle * (v - red),
                     1.0f + m.mottle * (v - red));
    return glm::clamp(tint, Color(1.0f - m.mottle), Color(1.0f + m.mottle));
}


LipDetail lip_detail(const Material& m, const glm::vec3& pref, const glm::vec3& ns) {
    LipDetail out{ns};
    if (m.lip_lines <= 0 && m.lip_shade <= 0) return out;
    // Elliptic coordinates about the corners F1, F2 = centre -+ a x in the head's x-y plane:
    // the ellipses (mu) run along the line between the lips, the hyperbolas (nu) across it
    // from one lip's border to the other's, upright in the middle and fanning out toward the
    // corners, as lip lines do.
    const float a = m.mouth_half_width;
    const glm::vec2 q(pref.x - m.mouth_centre.x, pref.y - m.mouth_centre.y);
    const glm::vec2 r1 = q + glm::vec2(a, 0.0f), r2 = q - glm::vec2(a, 0.0f);
    const float d1 = std::max(glm::length(r1), 1e-4f), d2 = std::max(glm::length(r2), 1e-4f);
    const float sigma = (d1 + d2) / (2.0f * a);               // cosh mu
    const float tau = std::clamp((d1 - d2) / (2.0f * a), -1.0f, 1.0f);  // cos nu
    const float sinh2_mu = std::max(sigma * sigma - 1.0f, 0.0f);
    const float sin2_nu = 1.0f - tau * tau;
    const float corner = std::min(d1, d2);

    // The shade: darker, the red kept more than green and blue (so more saturated), within a
    // few millimetres of the line between the lips (a sinh mu is the height above it in the
    // middle) and of the corners.
    if (m.lip_shade > 0) {
        const float w = std::min(1.0f, std::exp(-a * std::sqrt(sinh2_mu) / 2.5f) +
                                           std::exp(-corner / 6.0f));
        const float k = m.lip_shade * w;
        out.tint = Color(1.0f - 0.55f * k, 1.0f - k, 1.0f - 0.9f * k);
    }
    if (m.lip_lines <= 0) return out;
    // The moisture: wetter patches 3-4 mm across with drier skin between, not one lacquer.
    const float wet = gradient_noise(pref / 3.5f + glm::vec3(23.0f, 7.0f, 13.0f), nullptr);
    out.coat = 1.0f - std::min(1.0f, 2.0f * m.lip_lines) * smoothstep(-0.1f, 0.35f, -wet);

    // nu's gradient: along -grad(cos nu), of length 1 / (a h) with h the metric factor; zero
    // on the line's extension beyond the corners, where there are no lips.
    const glm::vec2 grad_tau = (r1 / d1 - r2 / d2) / (2.0f * a);
    const float grad_len = glm::length(grad_tau);
    if (grad_len < 1e-6f) return out;
    const float h = std::max(std::sqrt(sinh2_mu + sin2_nu), 1e-3f);
    const float s = m.lip_line_spacing;
    // Furrows evenly spaced in nu crowd toward the corners (a h dnu apart): every other one
    // fades out each time they halve their spacing, so they stay s/2 to s apart and merge
    // toward the corners as real ones do.
    const float level = std::clamp(-std::log2(h), 0.0f, 4.0f);
    const float k0 = std::floor(level), fade_odd = level - k0;
    const float period = (s / a) * std::exp2(k0);  // in nu
    // Irregular spacing (a slow warp of 0.4 furrow), and the two lips' furrows apart.
    glm::vec3 g_warp;
    const float warp = gradient_noise(pref / (3.0f * s) + glm::vec3(5.0f, 11.0f, 2.0f), &g_warp);
    const bool upper = q.y > 0;
    const float nu = std::acos(tau) + (s / a) * (0.4f * warp + (upper ? 0.5f : 0.0f));
    const float phase = nu / period;
    const float index = std::floor(phase + 0.5f);
    const float d = phase - index;  // from the nearest furrow, in periods
    const glm::vec2 e = -grad_tau / grad_len;
    const glm::vec3 grad_phase =
        (glm::vec3(e, 0.0f) / (a * h) + (s / a) * 0.4f * g_warp / (3.0f * s)) / period;

    // Each furrow deep in stretches a millimetre or two long and shallow between them (so the
    // highlight breaks into short pieces), deepest in the middle of the lower lip, gone at the
    // corners; the ones that merge fade.
    const float id = index * std::exp2(k0);  // the same furrow at every level
    const float along = gradient_noise(
        pref / 1.5f + glm::vec3(0.37f * id + (upper ? 17.0f : 0.0f), 0.73f * id, 0.0f), nullptr);
    const bool odd = std::fmod(std::abs(index), 2.0f) == 1.0f;
    const float strength = smoothstep(-0.2f, 0.4f, along) * (upper ? 0.55f : 1.0f) *
                           (0.5f + 0.5f * sin2_nu) * smoothstep(1.5f, 5.0f, corner) *
                           (odd ? 1.0f - fade_odd : 1.0f);
    if (strength <= 0) return out;

    // A groove of Gaussian section, a fifth of a period wide, its steepest wall of slope
    // lip_lines * strength.
    const Groove groove =
        gaussian_groove(d, 0.2f, m.lip_lines * strength, period * a * h, grad_phase);
    out.normal = bent_normal(ns, groove.gradient);
    // The groove's floor sees less of the light and holds less of the sheen: a little darker.
    out.tint *= Color(1.0f - 0.5f * m.lip_lines * strength * groove.floor);
    return out;
}

Color iris_tint(const Material& m, const glm::vec2& on_disc) {
    if (m.iris_pattern <= 0) return Color(1.0f);
    const float length = glm::length(on_disc);
    const float rho = std::min(length, 1.0f);
    // The angle as a point on the unit circle, so the noise has no seam where it wraps.
    const glm::vec2 dir = length > 0 ? on_disc / length : glm::vec2(1.0f, 0.0f);
    auto ring_noise = [&](float around, float out, const glm::vec3& offset) {
        return gradient_noise(glm::vec3(dir * around, rho * out) + offset, nullptr);
    };
    // Fibres: noise that changes fast around the disc and slowly outward, so it streaks
    // radially, in two widths; a coarser layer gathers them into bundles.
    const float fibres = 0.45f * ring_noise(60.0f, 4.0f, glm::vec3(0.0f)) +
                         0.35f * ring_noise(24.0f, 2.5f, glm::vec3(5.0f, 23.0f, 9.0f)) +
                         0.3f * ring_noise(7.0f, 1.5f, glm::vec3(31.0f, 17.0f, 5.0f));
    // The collarette: a paler, wavy ring some 40% out; the pupillary zone inside it warmer
    // than the ciliary zone outside, and darker again at the pupil's rim.
    const float collar_at = 0.42f + 0.06f * ring_noise(5.0f, 0.0f, glm::vec3(7.0f, 3.0f, 11.0f));
    const float collar = std::exp(-std::pow((rho - collar_at) / 0.06f, 2.0f));
    const float inner = 1.0f - std::clamp((rho - collar_at) / 0.1f + 0.5f, 0.0f, 1.0f);
    const float rim = std::clamp(1.0f - (rho - 0.25f) / 0.1f, 0.0f, 1.0f);
    // Crypts: soft dark hollows in the ciliary zone where a coarse noise dips.
    const float pits = ring_noise(11.0f, 5.0f, glm::vec3(3.0f, 29.0f, 13.0f));
    const float crypt = std::clamp((-pits - 0.3f) / 0.3f, 0.0f, 1.0f) *
                        std::clamp((rho - collar_at) / 0.15f, 0.0f, 1.0f);
    // The limbal ring: the iris darkens toward its edge.
    const float limbus = std::clamp((rho - 0.8f) / 0.17f, 0.0f, 1.0f);

    const float k = m.iris_pattern;
    const float value =
        0.7f * fibres + 0.35f * collar - 0.4f * crypt - 0.5f * rim - 0.95f * limbus * limbus;
    const float warm = 0.4f * inner + 0.25f * collar;
    const Color tint(1.0f + k * (value + warm), 1.0f + k * (value + 0.3f * warm),
                     1.0f + k * (value - 0.6f * warm));
    return glm::clamp(tint, Color(1.0f - k), Color(1.0f + k));
}

Color sclera_tint(const Material& m, const glm::vec2& on_disc) {
    if (m.sclera_veins <= 0) return Color(1.0f);
    const float rho = std::min(glm::length(on_disc), 1.0f);
    // Vessels: the thin ridges where a noise crosses zero, kept only where a coarser noise
    // is high (a few vessels, not a net), shown away from the limbus and stronger toward the
    // corners.
    const glm::vec3 q(on_disc * 5.0f, 0.5f);
    const float ridge = std::clamp(1.0f - std::abs(gradient_noise(q, nullptr)) / 0.05f, 0.0f, 1.0f);
    const float keep = std::clamp(
        (gradient_noise(0.5f * q + glm::vec3(13.0f, 5.0f, 2.0f), nullptr) - 0.05f) / 0.2f, 0.0f,
        1.0f);
    const float away = std::clamp((rho - 0.62f) / 0.35f, 0.0f, 1.0f);
    const float vessel = away * ridge * keep;
    const float k = m.sclera_veins;
    const float flush = 0.25f * away * away;  // the pinker periphery
    const Color tint(1.0f + k * 0.05f * flush, 1.0f - k * (0.5f * flush + 0.6f * vessel),
                     1.0f - k * (0.6f * flush + 0.7f * vessel));
    return glm::clamp(tint, Color(1.0f - k), Color(1.0f + k));
}

}  // namespace yuz::render
