#include <gtest/gtest.h>

#include "chi_square.h"
#include "render/lights.h"

namespace yuz::render {
namespace {

void expect_matches_density(const Light& light, const glm::vec3& p, const glm::vec3& axis,
                            double z_min, const char* name, int subdivisions = 12) {
    // The density a sample reports must be the one radiance_toward gives its direction (up to
    // rounding that moves a direction across a texel edge, rarely).
    int mismatches = 0, count = 0;
    auto sample = [&](glm::vec2 u) -> std::optional<glm::vec3> {
        LightSample s = light.sample(p, axis, u);
        if (s.pdf <= 0) return std::nullopt;
        float pdf;
        light.radiance_toward(p, axis, s.wi, &pdf);
        ++count;
        if (std::abs(pdf - s.pdf) > 2e-3f * s.pdf) ++mismatches;
        return s.wi;
    };
    auto pdf = [&](const glm::vec3& w) {
        float d;
        light.radiance_toward(p, axis, w, &d);
        return double(d);
    };
    auto r = test::chi_square_test(sample, pdf, axis, z_min, 16, 32, 300000, subdivisions);
    EXPECT_GT(r.p_value, 0.001) << name << " chi2 " << r.statistic << " dof " << r.dof;
    EXPECT_NEAR(r.integrated_pdf, 1.0, 0.01) << name;
    EXPECT_LT(mismatches, count / 10000 + 1) << name;
}

TEST(Lights, RectangleSamplingMatchesItsDensity) {
    Light l = make_rect_light({0, 2, 0}, {2, 0, 0}, {0, 0, 1.5f}, Color(1));
    ASSERT_LT(l.normal.y, 0);  // u x v faces down toward the point
    expect_matches_density(l, {0.3f, 0, 0.2f}, {0, 1, 0}, 0.3, "rect");
}

TEST(Lights, SphereSamplingMatchesItsDensity) {
    Light l = make_sphere_light({1, 2, 0.5f}, 0.8f, Color(1));
    glm::vec3 axis = glm::normalize(glm::vec3(1, 2, 0.5f));
    expect_matches_density(l, {0, 0, 0}, axis, 0.85, "sphere");
}

TEST(Lights, DistantConeSamplingMatchesItsDensity) {
    Light l = make_distant_light({0, -1, 0}, 20.0f, Color(1));
    expect_matches_density(l, {0, 0, 0}, {0, 1, 0}, std::cos(10.0 * M_PI / 180), "distant");
}

TEST(Lights, UniformEnvironmentIsSampledOverTheHemisphereAboveTheNormal) {
    Light l = make_environment_light(Color(0.5f), nullptr);
    glm::vec3 n = glm::normalize(glm::vec3(0.3f, -0.5f, 0.8f));
    // The whole density lies in the hemisphere above n (z_min 0 about n integrates to 1).
    expect_matches_density(l, {0, 0, 0}, n, 0.0, "uniform environment");
    float pdf;
    l.radiance_toward({0, 0, 0}, n, -n, &pdf);
    EXPECT_EQ(pdf, 0.0f);  // nothing is sampled below the surface
}

TEST(Lights, DistantLightGivesItsIrradianceAtNormalIncidence) {
    Light l = make_distant_light({0, 0, -1}, 2.0f, Color(3));
    // E = integral of L cos over the cone, estimated with the light's own samples.
    double sum = 0;
    for (int i = 0; i < 64; ++i) {
        for (int j = 0; j < 64; ++j) {
            LightSample s = l.sample({0, 0, 0}, {0, 0, 1}, {(i + 0.5f) / 64, (j + 0.5f) / 64});
            sum += s.radiance.r * s.wi.z / s.pdf;
        }
    }
    EXPECT_NEAR(sum / 4096, 3.0, 1e-3);
}

TEST(Lights, EnvironmentImageSamplingMatchesItsDensity) {
    // A dim sky with a bright soft sun (texel-to-texel contrast small enough for the test's
    // numerical integration of the piecewise-constant density to be accurate).
    int w = 64, h = 32;
    std::vector<float> rgb(static_cast<std::size_t>(w * h * 3));
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            float d2 = float((x - 42) * (x - 42) + (y - 8) * (y - 8));
            float v = 0.05f + 20.0f * std::exp(-d2 / (2 * 3.0f * 3.0f)) + 0.02f * (y % 3);
            for (int c = 0; c < 3; ++c) rgb[static_cast<std::size_t>((y * w + x) * 3 + c)] = v;
        }
    }
    auto map = std::make_shared<EnvironmentMap>(rgb, w, h, 0.3f);
    Light l = make_environment_light(Color(1), map);
    expect_matches_density(l, {0, 0, 0}, {0, 1, 0}, -1.0, "environment", 32);
    // The bright patch comes out where the image has it.
    float pdf;
    glm::vec3 d = map->sample({0.5f, 0.5f}, &pdf);
    EXPECT_GT(map->eval(d).r, 10.0f);
}

TEST(Lights, UniformEnvironmentSamplingMatchesItsDensity) {
    Light l = make_environment_light(Color(1), nullptr);
    expect_matches_density(l, {0, 0, 0}, {0, 0, 1}, -1.0, "uniform environment");
}

}  // namespace
}  // namespace yuz::render
