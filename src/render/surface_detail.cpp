#include "render/surface_detail.h"

#include <algorithm>

#include <glm/geometric.hpp>

#include "render/gradient_noise.h"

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
    const glm::vec3 tangential = g - glm::dot(g, ns) * ns;
    return glm::normalize(ns - m.pores * tangential);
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

}  // namespace yuz::render
