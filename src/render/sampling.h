#pragma once
// Warps from the unit square to directions, with their densities (per steradian), and the
// power heuristic for multiple importance sampling.

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace yuz::render {

inline constexpr float kPi = std::numbers::pi_v<float>;
inline constexpr float kInvPi = std::numbers::inv_pi_v<float>;

using Color = glm::vec3;

inline float luminance(const Color& c) {
    return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b;
}
inline float max_component(const Color& c) {
    return std::max(c.r, std::max(c.g, c.b));
}

// One of three choices drawn by u in [0, 1) in proportion to its weight (weights >= 0, not all
// zero); a choice of weight zero is never drawn, even when rounding leaves u past the total.
inline int pick_in_proportion(const std::array<float, 3>& weights, float u) {
    float x = u * (weights[0] + weights[1] + weights[2]);
    int last = 0;
    for (int i = 0; i < 3; ++i) {
        const float w = weights[static_cast<std::size_t>(i)];
        if (!(w > 0)) continue;
        last = i;
        if (x < w) return i;
        x -= w;
    }
    return last;
}

// An orthonormal frame around n (Duff et al. 2017, branchless).
struct Frame {
    glm::vec3 t, b, n;
    explicit Frame(const glm::vec3& normal) : n(normal) {
        float sign = std::copysign(1.0f, n.z);
        float a = -1.0f / (sign + n.z);
        float c = n.x * n.y * a;
        t = {1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x};
        b = {c, sign + n.y * n.y * a, -n.y};
    }
    glm::vec3 to_world(const glm::vec3& v) const { return v.x * t + v.y * b + v.z * n; }
    glm::vec3 to_local(const glm::vec3& v) const {
        return {glm::dot(v, t), glm::dot(v, b), glm::dot(v, n)};
    }
};

// (cos, sin) of the angle 2 pi u for u in [0, 1], to within 2e-7: the nearest quarter turn
// is taken out exactly and the rest, at most an eighth of a turn, goes to Taylor polynomials
// to the 10th and 11th powers (a remainder under 3e-9). Every path vertex samples directions
// by an azimuth, and libm's general sincosf was 3% of a render.
inline glm::vec2 cos_sin_turns(float u) {
    const int quarter = static_cast<int>(4.0f * u + 0.5f);  // u >= 0: truncation rounds
    const float a = (4.0f * u - static_cast<float>(quarter)) * (kPi / 2);  // |a| <= pi / 4
    const float a2 = a * a;
    const float c =
        1.0f + a2 * (-1.0f / 2 + a2 * (1.0f / 24 + a2 * (-1.0f / 720 + a2 * (1.0f / 40320 +
                                                                          a2 * (-1.0f / 3628800)))));
    const float s =
        a * (1.0f + a2 * (-1.0f / 6 + a2 * (1.0f / 120 + a2 * (-1.0f / 5040 + a2 * (1.0f / 362880 +
                                                                          a2 * (-1.0f / 39916800))))));
    switch (quarter & 3) {
        case 0: return {c, s};
        case 1: return {-s, c};
        case 2: return {-c, -s};
        default: return {s, -c};
    }
}

// A direction at cos(theta) = cos_theta from +z, azimuth 2 pi u.
inline glm::vec3 spherical_direction(float cos_theta, float u) {
    float sin_theta = std::sqrt(std::max(0.0f, 1.0f - cos_theta * cos_theta));
    const glm::vec2 azimuth = cos_sin_turns(u);
    return {sin_theta * azimuth.x, sin_theta * azimuth.y, cos_theta};
}

inline constexpr float kUniformHemispherePdf = 1.0f / (2.0f * std::numbers::pi_v<float>);
// Density of cosine-weighted directions about a normal, given cos(theta) to it (0 below it).
inline float cosine_hemisphere_pdf(float cos_theta) {
    return cos_theta > 0 ? cos_theta * kInvPi : 0.0f;
}

// Uniform over the cone cos(theta) >= cos_max around +z.
inline glm::vec3 sample_uniform_cone(glm::vec2 u, float cos_max) {
    return spherical_direction(1.0f - u.x * (1.0f - cos_max), u.y);
}
inline float uniform_cone_pdf(float cos_max) {
    return 1.0f / (2.0f * kPi * (1.0f - cos_max));
}

// Uniform on the unit disk (concentric map, Shirley-Chiu).
inline glm::vec2 sample_concentric_disk(glm::vec2 u) {
    glm::vec2 o = 2.0f * u - glm::vec2(1.0f);
    if (o.x == 0 && o.y == 0) return {0, 0};
    float r, theta;
    if (std::abs(o.x) > std::abs(o.y)) {
        r = o.x;
        theta = (kPi / 4) * (o.y / o.x);
    } else {
        r = o.y;
        theta = kPi / 2 - (kPi / 4) * (o.x / o.y);
    }
    return {r * std::cos(theta), r * std::sin(theta)};
}

inline float power_heuristic(float pdf_a, float pdf_b) {
    float a = pdf_a * pdf_a, b = pdf_b * pdf_b;
    if (std::isinf(a)) return 1.0f;
    return a + b > 0 ? a / (a + b) : 0.0f;
}

}  // namespace yuz::render
