#include "render/bsdf.h"

#include <algorithm>
#include <cmath>

namespace yuz::render {
namespace {

constexpr float kCoatF0 = 0.04f;  // index of refraction 1.5

// Normalized Phong about `axis`: value (n+2)/(2 pi) cos^n(alpha) (times cos theta outside),
// sampled with density (n+1)/(2 pi) cos^n(alpha).
float phong_value(float cos_alpha, float n) {
    return cos_alpha > 0 ? (n + 2.0f) * (0.5f * kInvPi) * std::pow(cos_alpha, n) : 0.0f;
}
float phong_pdf(float cos_alpha, float n) {
    return cos_alpha > 0 ? (n + 1.0f) * (0.5f * kInvPi) * std::pow(cos_alpha, n) : 0.0f;
}

// Wrapped diffuse: f |cos| = (cos + w) / (pi (1 + w)^2) for cos > -w. Integrates to 1 over the
// sphere and is exactly Lambert for w = 0; sampled exactly, so its pdf is the same expression.
float wrap_value(float cos_theta, float w) {
    float x = cos_theta + w;
    return x > 0 ? x * kInvPi / ((1.0f + w) * (1.0f + w)) : 0.0f;
}

}  // namespace

float phong_exponent(float roughness) {
    float a = std::max(roughness * roughness, 1e-3f);
    return std::clamp(0.25f * (2.0f / (a * a) - 2.0f), 0.0f, 1e5f);
}

Bsdf::Bsdf(const Material& m, const glm::vec3& wo, const Color& tint, float coat)
    : wo_(wo),
      mirror_(-wo.x, -wo.y, wo.z),
      albedo_(glm::clamp(m.albedo * tint, Color(0.0f), Color(1.0f))),
      wrap_(std::clamp(m.wrap, 0.0f, 1.0f)),
      coat_exponent_(phong_exponent(m.clearcoat_roughness)),
      spec_exponent_(phong_exponent(m.roughness)) {
    float cos_o = std::max(wo.z, 0.0f);
    w_coat_ = std::clamp(m.clearcoat * coat, 0.0f, 1.0f) * fresnel_schlick(kCoatF0, cos_o);
    float fs = fresnel_schlick(std::clamp(m.specular, 0.0f, 1.0f), cos_o);
    w_spec_ = (1.0f - w_coat_) * (m.specular > 0 ? fs : 0.0f);
    w_diffuse_ = (1.0f - w_coat_) * (1.0f - (m.specular > 0 ? fs : 0.0f));
    // Pick lobes by the energy they carry (the diffuse one scaled by its albedo).
    float d = w_diffuse_ * std::max(luminance(albedo_), 0.02f);
    float total = w_coat_ + w_spec_ + d;
    p_coat_ = w_coat_ / total;
    p_spec_ = w_spec_ / total;
    p_diffuse_ = d / total;
}

Bsdf Bsdf::without_diffuse() const {
    Bsdf b = *this;
    const float rest = p_coat_ + p_spec_;
    b.w_diffuse_ = 0;
    b.p_diffuse_ = 0;
    b.p_coat_ = rest > 0 ? p_coat_ / rest : 0.0f;
    b.p_spec_ = rest > 0 ? p_spec_ / rest : 0.0f;
    return b;
}

BsdfEval Bsdf::evaluate(const glm::vec3& wi) const {
    BsdfEval e;
    float cos_i = wi.z;
    float cos_alpha = glm::dot(wi, mirror_);
    if (cos_i > 0) {
        float coat = w_coat_ > 0 ? phong_value(cos_alpha, coat_exponent_) : 0.0f;
        float spec = w_spec_ > 0 ? phong_value(cos_alpha, spec_exponent_) : 0.0f;
        e.specular = Color((w_coat_ * coat + w_spec_ * spec) * cos_i);
        e.pdf += p_coat_ * (w_coat_ > 0 ? phong_pdf(cos_alpha, coat_exponent_) : 0.0f) +
                 p_spec_ * (w_spec_ > 0 ? phong_pdf(cos_alpha, spec_exponent_) : 0.0f);
    }
    float diffuse = wrap_value(cos_i, wrap_);
    e.diffuse = w_diffuse_ * albedo_ * diffuse;
    e.pdf += p_diffuse_ * diffuse;
    return e;
}

BsdfSample Bsdf::sample(float u_lobe, glm::vec2 u) const {
    BsdfSample s;
    if (u_lobe < p_diffuse_) {
        // Density of cos_theta proportional to (cos_theta + w) on [-w, 1].
        float cos_theta = (1.0f + wrap_) * std::sqrt(u.x) - wrap_;
        s.wi = spherical_direction(cos_theta, u.y);
    } else {
        float n = u_lobe < p_diffuse_ + p_spec_ ? spec_exponent_ : coat_exponent_;
        float cos_alpha = std::pow(u.x, 1.0f / (n + 1.0f));
        s.wi = Frame(mirror_).to_world(spherical_direction(cos_alpha, u.y));
        if (s.wi.z <= 0) return s;  // below the surface: the lobe is clipped there
    }
    s.eval = evaluate(s.wi);
    s.valid = s.eval.pdf > 0;
    return s;
}

}  // namespace yuz::render
