#pragma once
// Small pieces shared by the procedural reliefs drawn on the shading normal (pores, the lips'
// furrows, the expression wrinkles): a height field's gradient bends the normal, and a furrow
// is a groove of Gaussian section across a phase that counts the furrows.

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace yuz::render {

inline float smoothstep(float lo, float hi, float x) {
    const float t = std::clamp((x - lo) / (hi - lo), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

// The unit normal of a surface with normal ns raised by a height field of gradient `scale *
// gradient` (only its part along the surface bends the normal).
inline glm::vec3 bent_normal(const glm::vec3& ns, const glm::vec3& gradient, float scale = 1.0f) {
    const glm::vec3 tangential = gradient - glm::dot(gradient, ns) * ns;
    return glm::normalize(ns - scale * tangential);
}

// A groove of Gaussian section `width` periods wide, `d` periods from its middle, its depth
// set so that its steepest wall has slope `slope`: the height's gradient (grad_phase: the
// furrow phase's gradient per head unit; period: head units from one furrow to the next) and
// `floor`, 1 at the groove's middle and 0 away from it.
struct Groove {
    glm::vec3 gradient{0.0f};
    float floor = 0;
};
inline Groove gaussian_groove(float d, float width, float slope, float period,
                              const glm::vec3& grad_phase) {
    Groove out;
    out.floor = std::exp(-(d / width) * (d / width));
    const float depth = slope * period * width / std::sqrt(2.0f / 2.7182818f);
    out.gradient = depth * (2.0f * d / (width * width)) * out.floor * grad_phase;
    return out;
}

}  // namespace yuz::render
