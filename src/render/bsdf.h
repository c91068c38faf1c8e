#pragma once
// The surface model of every head part: a clear coat over a specular layer over a diffuse
// base, mixed with weights that depend only on the viewing direction so that each lobe's
// albedo <= 1 makes the whole albedo <= 1 (nothing reflects more than it receives):
//
//   f cos = c Fc(wo) coat + (1 - c Fc(wo)) [ Fs(wo) spec + (1 - Fs(wo)) albedo diffuse ]
//
// Fc, Fs are Schlick's Fresnel with F0 = 0.04 (coat) and `specular`; coat and spec are
// normalized Phong lobes (Lafortune-Willems) about the mirror direction; diffuse is Lambert,
// or for skin energy-conserving wrapped Lambert that lets light reach a little past the
// terminator. Directions are local: +z is the shading normal.

#include <string>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "render/sampling.h"

namespace yuz::render {

struct Material {
    std::string name;
    Color albedo{0.8f};
    float specular = 0.04f;  // F0 of the base specular
    float roughness = 0.5f;
    float clearcoat = 0;  // weight of the coat (cornea)
    float clearcoat_roughness = 0.05f;
    float wrap = 0;  // 0 = Lambert; w > 0 lights cos(theta) down to -w
    float pores = 0, pore_size = 0.5f, mottle = 0;  // surface detail (render/surface_detail.h)
    float wrinkles = 0, wrinkle_spacing = 4.0f;     // render/expression_wrinkles.h
    float iris_pattern = 0, sclera_veins = 0;       // the eye's patterns (the same)
    // The lips' furrows and shade (the same): slope, spacing, and the mouth they fan from.
    float lip_lines = 0, lip_line_spacing = 0.7f, lip_shade = 0;
    glm::vec3 mouth_centre{0.0f};
    float mouth_half_width = 25.0f;
    // Mean free path per channel (head units) of light under the surface; zero: none. When
    // set, the diffuse lobe's light leaves elsewhere (render/subsurface.h).
    glm::vec3 subsurface{0.0f};
    bool scatters_below() const { return subsurface.x > 0 || subsurface.y > 0 || subsurface.z > 0; }
};

// The Phong exponent that gives about the highlight of a GGX/Beckmann lobe of this roughness
// (Walter et al. 2007: Blinn-Phong exponent 2/alpha^2 - 2, a quarter of it about the mirror).
float phong_exponent(float roughness);

struct BsdfEval {
    Color diffuse{0.0f};   // f * |cos|, diffuse part
    Color specular{0.0f};  // f * |cos|, specular and coat part
    float pdf = 0;         // solid-angle density of sample() producing wi
    Color total() const { return diffuse + specular; }
};

struct BsdfSample {
    glm::vec3 wi{0.0f};
    BsdfEval eval;
    bool valid = false;
};

class Bsdf {
  public:
    // wo: local outgoing direction, wo.z > 0; tint scales the albedo at this point (the
    // surface's mottling), the result still at most 1; coat scales the clear coat's weight
    // (the lips' patchy moisture), in [0, 1].
    Bsdf(const Material& m, const glm::vec3& wo, const Color& tint = Color(1.0f),
         float coat = 1.0f);

    BsdfEval evaluate(const glm::vec3& wi) const;
    // u_lobe picks a lobe, u the direction in it.
    BsdfSample sample(float u_lobe, glm::vec2 u) const;

    Color albedo() const { return albedo_; }
    // Only the diffuse lobe can be picked, so sample() ignores u_lobe.
    bool single_lobe() const { return p_diffuse_ >= 1.0f; }
    // The diffuse lobe's share of the energy and the chance that sample() picks it: light
    // scattered under the surface takes that share and is picked as often.
    float diffuse_weight() const { return w_diffuse_; }
    float diffuse_probability() const { return p_diffuse_; }
    // The same surface without its diffuse lobe, the other lobes picked in the same proportion.
    Bsdf without_diffuse() const;

  private:
    glm::vec3 wo_;
    glm::vec3 mirror_;
    Color albedo_;
    float wrap_;
    float coat_exponent_, spec_exponent_;
    float w_coat_, w_spec_, w_diffuse_;  // lobe weights (energy)
    float p_coat_, p_spec_, p_diffuse_;  // lobe selection probabilities
};

// Schlick's approximation to the Fresnel reflectance.
inline float fresnel_schlick(float f0, float cos_theta) {
    float m = std::clamp(1.0f - cos_theta, 0.0f, 1.0f);
    float m2 = m * m;
    return f0 + (1.0f - f0) * m2 * m2 * m;
}

}  // namespace yuz::render
