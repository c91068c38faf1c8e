#include <gtest/gtest.h>

#include <random>

#include "chi_square.h"
#include "render/bsdf.h"

namespace yuz::render {
namespace {

Material material(float albedo, float specular, float roughness, float clearcoat, float wrap) {
    Material m;
    m.name = "test";
    m.albedo = Color(albedo);
    m.specular = specular;
    m.roughness = roughness;
    m.clearcoat = clearcoat;
    m.clearcoat_roughness = 0.2f;
    m.wrap = wrap;
    return m;
}

struct Case {
    const char* name;
    Material m;
};

std::vector<Case> cases() {
    return {{"lambert", material(0.8f, 0, 1, 0, 0)},
            {"skin_wrap", material(0.7f, 0.028f, 0.45f, 0, 0.3f)},
            {"wet_lips", material(0.5f, 0.04f, 0.15f, 0, 0.1f)},
            {"cornea_coat", material(0.6f, 0.04f, 0.3f, 1, 0)},
            {"rough_phong", material(0.2f, 0.5f, 0.7f, 0, 0)}};
}

glm::vec3 direction(float theta_degrees) {
    float t = theta_degrees * kPi / 180.0f;
    return {std::sin(t), 0.0f, std::cos(t)};
}

TEST(Bsdf, SamplingMatchesItsDensity) {
    for (const Case& c : cases()) {
        for (float theta : {10.0f, 50.0f, 80.0f}) {
            Bsdf bsdf(c.m, direction(theta));
            std::mt19937 lobe_rng(3);
            std::uniform_real_distribution<float> uni(0.0f, 1.0f);
            auto sample = [&](glm::vec2 u) -> std::optional<glm::vec3> {
                BsdfSample s = bsdf.sample(uni(lobe_rng), u);
                if (!s.valid) return std::nullopt;
                EXPECT_NEAR(s.eval.pdf, bsdf.evaluate(s.wi).pdf, 1e-3f * s.eval.pdf);
                return s.wi;
            };
            auto pdf = [&](const glm::vec3& w) { return double(bsdf.evaluate(w).pdf); };
            auto r = test::chi_square_test(sample, pdf, {0, 0, 1}, -1.0, 20, 40, 400000);
            EXPECT_GT(r.p_value, 0.001)
                << c.name << " theta " << theta << " chi2 " << r.statistic << " dof " << r.dof;
            // What the sampler produces is exactly the mass the pdf claims.
            EXPECT_NEAR(r.integrated_pdf, r.sampled_fraction, 0.01) << c.name << " " << theta;
        }
    }
}

TEST(Bsdf, NoMaterialReflectsMoreThanItReceives) {
    // Directional albedo by Monte Carlo, with white albedo (the worst case) and every lobe.
    for (Case c : cases()) {
        c.m.albedo = Color(1.0f);
        for (float theta = 0; theta <= 89; theta += 8) {
            Bsdf bsdf(c.m, direction(theta));
            std::mt19937 rng(11);
            std::uniform_real_distribution<float> uni(0.0f, 1.0f);
            double sum = 0, sum2 = 0;
            const int n = 40000;
            for (int i = 0; i < n; ++i) {
                BsdfSample s = bsdf.sample(uni(rng), {uni(rng), uni(rng)});
                double w = s.valid ? s.eval.total().g / s.eval.pdf : 0.0;
                sum += w;
                sum2 += w * w;
            }
            double mean = sum / n, err = std::sqrt((sum2 / n - mean * mean) / n);
            EXPECT_LE(mean, 1.0 + 4 * err + 1e-4) << c.name << " theta " << theta;
        }
    }
}

TEST(Bsdf, WhiteLambertReflectsEverything) {
    Material m = material(1, 0, 1, 0, 0);
    Bsdf bsdf(m, direction(30));
    for (int i = 0; i < 100; ++i) {
        BsdfSample s = bsdf.sample(0.5f, {(i + 0.5f) / 100, 0.3f});
        ASSERT_TRUE(s.valid);
        EXPECT_NEAR(s.eval.total().r / s.eval.pdf, 1.0f, 1e-5f);
    }
}

TEST(Bsdf, SpecularPeaksAtTheMirrorDirectionAndFresnelGrowsAtGrazing) {
    Material m = material(0.5f, 0.04f, 0.2f, 0, 0);
    glm::vec3 wo = direction(40);
    Bsdf bsdf(m, wo);
    glm::vec3 mirror(-wo.x, -wo.y, wo.z);
    EXPECT_GT(bsdf.evaluate(mirror).specular.g, 5 * bsdf.evaluate(direction(0)).specular.g);
    EXPECT_GT(fresnel_schlick(0.04f, 0.1f), 0.5f);
    EXPECT_FLOAT_EQ(fresnel_schlick(0.04f, 1.0f), 0.04f);
}

}  // namespace
}  // namespace yuz::render
