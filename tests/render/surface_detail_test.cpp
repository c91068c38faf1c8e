// Skin detail: the noise's analytic gradient is its true gradient, pores bend the shading
// normal by about the asked slope and no more, mottling stays within its share, and all of it
// is a pure function of the rest position.

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "render/gradient_noise.h"
#include "render/surface_detail.h"

namespace yuz::render {
namespace {

glm::vec3 sample_point(int i) {
    // Scattered, non-lattice points.
    return {std::fmod(i * 0.7548776f, 13.0f) - 6.1f, std::fmod(i * 0.5698403f, 11.0f) - 4.3f,
            std::fmod(i * 0.3141593f, 7.0f) + 0.37f};
}

TEST(GradientNoise, AnalyticGradientMatchesFiniteDifferences) {
    const float h = 1e-3f;
    for (int i = 0; i < 500; ++i) {
        const glm::vec3 p = sample_point(i);
        glm::vec3 g;
        const float v = gradient_noise(p, &g);
        EXPECT_LE(std::abs(v), 1.2f);
        for (int axis = 0; axis < 3; ++axis) {
            glm::vec3 d(0.0f);
            d[axis] = h;
            const float numeric =
                (gradient_noise(p + d, nullptr) - gradient_noise(p - d, nullptr)) / (2 * h);
            EXPECT_NEAR(g[axis], numeric, 2e-2f) << "point " << i << " axis " << axis;
        }
    }
}

TEST(SurfaceDetail, PoresBendTheNormalByAboutTheirSlope) {
    Material m;
    m.pores = 0.2f;
    m.pore_size = 0.5f;
    const glm::vec3 n(0, 0, 1);
    double sum = 0, largest = 0;
    int unbent = 0;
    for (int i = 0; i < 2000; ++i) {
        const glm::vec3 p = sample_point(i);
        const glm::vec3 bent = pore_normal(m, p, n);
        EXPECT_NEAR(glm::length(bent), 1.0f, 1e-5f);
        const double angle = std::acos(std::clamp(static_cast<double>(bent.z), -1.0, 1.0));
        sum += angle;
        largest = std::max(largest, angle);
        unbent += angle < 1e-4;
        EXPECT_EQ(bent, pore_normal(m, p, n)) << "not a function of the position";
    }
    const double mean = sum / 2000;
    EXPECT_GT(mean, 0.03);  // visible grain
    EXPECT_LT(mean, 0.25);  // not a crumpled surface
    EXPECT_LT(largest, 1.0);
    EXPECT_LT(unbent, 20);
    m.pores = 0;
    EXPECT_EQ(pore_normal(m, sample_point(3), n), n);
}

TEST(SurfaceDetail, MottlingStaysWithinItsShareAndVaries) {
    Material m;
    m.mottle = 0.1f;
    m.pore_size = 0.5f;
    Color lo(2.0f), hi(0.0f), sum(0.0f);
    for (int i = 0; i < 2000; ++i) {
        // Points over a face-sized patch (mm).
        const glm::vec3 p = 12.0f * sample_point(i);
        const Color t = mottle_tint(m, p);
        lo = glm::min(lo, t);
        hi = glm::max(hi, t);
        sum += t;
    }
    for (int c = 0; c < 3; ++c) {
        EXPECT_GE(lo[c], 0.9f - 1e-6f);
        EXPECT_LE(hi[c], 1.1f + 1e-6f);
        EXPECT_GT(hi[c] - lo[c], 0.08f) << "channel " << c << " barely varies";
        EXPECT_NEAR(sum[c] / 2000, 1.0f, 0.03f);
    }
    m.mottle = 0;
    EXPECT_EQ(mottle_tint(m, sample_point(5)), Color(1.0f));
}

}  // namespace
}  // namespace yuz::render
