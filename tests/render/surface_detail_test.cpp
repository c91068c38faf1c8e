// Skin detail: the noise's analytic gradient is its true gradient, pores bend the shading
// normal by about the asked slope and no more, mottling stays within its share, and all of it
// is a pure function of the rest position; the iris darkens at its rim, streaks outward and is
// warmer round the pupil; the white of the eye is plain by the cornea, pinker and veined by the
// corners; lip lines bend the normal across their furrows, which fan toward the mouth's corners,
// and the lips darken toward the line between them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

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

// The lips of a mouth 50 mm wide about the origin, with its furrows and shade.
Material lips() {
    Material m;
    m.lip_lines = 0.3f;
    m.lip_line_spacing = 0.7f;
    m.lip_shade = 0.15f;
    m.mouth_centre = glm::vec3(0.0f);
    m.mouth_half_width = 25.0f;
    return m;
}

// The furrows' own direction at lip point (x, y): they follow the hyperbolas about the mouth's
// corners (upright in the middle, fanning toward the corners), whose tangent bisects the lines
// to the two corners.
glm::vec2 furrow_direction(float x, float y) {
    const glm::vec2 r1(x + 25.0f, y), r2(x - 25.0f, y);
    return glm::normalize(r1 / glm::length(r1) + r2 / glm::length(r2));
}

TEST(LipLines, BendTheNormalAcrossTheFurrowsNotAlongThem) {
    const Material m = lips();
    const glm::vec3 n(0, 0, 1);
    double across = 0, along = 0, middle_x = 0, middle_y = 0, largest = 0;
    int bent = 0, count = 0;
    for (int i = 0; i < 4000; ++i) {
        // Points over both lips, up to 22 mm out and 9 mm from the line between them.
        const float x = -22.0f + 44.0f * std::fmod(i * 0.7548776f, 1.0f);
        const float y = -9.0f + 18.0f * std::fmod(i * 0.5698403f, 1.0f);
        const glm::vec3 p(x, y, 3.0f * std::fmod(i * 0.31f, 1.0f));
        const glm::vec3 b = lip_detail(m, p, n).normal;
        EXPECT_NEAR(glm::length(b), 1.0f, 1e-5f);
        EXPECT_EQ(b, lip_detail(m, p, n).normal) << "not a function of the position";
        const glm::vec2 tilt(b.x, b.y), dir = furrow_direction(x, y);
        along += std::abs(glm::dot(tilt, dir));
        across += std::abs(dir.x * tilt.y - dir.y * tilt.x);
        if (std::abs(x) < 5) {
            middle_x += std::abs(b.x);
            middle_y += std::abs(b.y);
        }
        const double angle = std::acos(std::clamp(static_cast<double>(b.z), -1.0, 1.0));
        largest = std::max(largest, angle);
        bent += angle > 0.02;
        ++count;
    }
    EXPECT_GT(across, 6 * along);
    // In the middle the furrows stand upright: the normal tips sideways, not up or down.
    EXPECT_GT(middle_x, 6 * middle_y);
    // Visible furrows, but in pieces: bent steeply at a share of the points only, never by
    // much more than the asked slope.
    EXPECT_GT(bent, count / 10);
    EXPECT_LT(bent, count * 7 / 10);
    EXPECT_LT(largest, 0.35);
}

TEST(LipLines, DeeperInTheLowerLipsMiddleAndGoneAtTheCorners) {
    const Material m = lips();
    const glm::vec3 n(0, 0, 1);
    auto mean_bend = [&](float x0, float y0) {
        double sum = 0;
        for (int i = 0; i < 4000; ++i) {
            const glm::vec3 p(x0 + 10.0f * std::fmod(i * 0.7548776f, 1.0f),
                              y0 + 4.0f * std::fmod(i * 0.5698403f, 1.0f), 1.0f);
            sum += std::acos(std::min(lip_detail(m, p, n).normal.z, 1.0f));
        }
        return sum / 4000;
    };
    const double lower = mean_bend(-5.0f, -7.0f), upper = mean_bend(-5.0f, 2.0f);
    EXPECT_GT(lower, 1.3 * upper);
    EXPECT_GT(upper, 0.01);
    // The corner's last millimetre or two.
    double corner = 0;
    for (int i = 0; i < 400; ++i) {
        const float a = 6.2831853f * static_cast<float>(i) / 400.0f;
        const glm::vec3 p(25.0f + 1.4f * std::cos(a), 1.4f * std::sin(a), 1.0f);
        corner += std::acos(std::min(lip_detail(m, p, n).normal.z, 1.0f));
    }
    EXPECT_LT(corner / 400, 0.1 * lower);
}

TEST(LipLines, ShadeIsDarkerAndRedderTowardTheLineAndTheCorners) {
    Material m = lips();
    m.lip_lines = 0;
    const glm::vec3 n(0, 0, 1);
    const Color border = lip_detail(m, glm::vec3(0, -9, 0), n).tint;
    const Color line = lip_detail(m, glm::vec3(0, -0.5f, 0), n).tint;
    const Color corner = lip_detail(m, glm::vec3(22, -2, 0), n).tint;
    for (const Color& t : {line, corner}) {
        EXPECT_LT(t.g, border.g - 0.05f);
        EXPECT_GT(t.r / t.g, border.r / border.g + 0.03f) << "not more saturated";
        for (int c = 0; c < 3; ++c) {
            EXPECT_GE(t[c], 1.0f - m.lip_shade - 1e-6f);
            EXPECT_LE(t[c], 1.0f);
        }
    }
    // The lines darken their grooves a little, never by more than their share.
    m = lips();
    m.lip_shade = 0;
    float darkest = 1;
    for (int i = 0; i < 2000; ++i) {
        const glm::vec3 p(-10.0f + 20.0f * std::fmod(i * 0.7548776f, 1.0f), -5.0f, 0.0f);
        darkest = std::min(darkest, lip_detail(m, p, n).tint.g);
    }
    EXPECT_LT(darkest, 0.95f);
    EXPECT_GE(darkest, 1.0f - m.lip_lines - 1e-6f);
}

TEST(LipLines, TheMoistureLiesInPatches) {
    // The clear coat is kept in wet patches and thinner between them, never more than the
    // material's own: a lip is not one even lacquer.
    const Material m = lips();
    const glm::vec3 n(0, 0, 1);
    float lo = 1, hi = 0;
    int wet = 0;
    const int count = 2000;
    for (int i = 0; i < count; ++i) {
        const glm::vec3 p(-20.0f + 40.0f * std::fmod(i * 0.7548776f, 1.0f),
                          -8.0f + 16.0f * std::fmod(i * 0.5698403f, 1.0f), 1.0f);
        const float c = lip_detail(m, p, n).coat;
        lo = std::min(lo, c);
        hi = std::max(hi, c);
        wet += c > 0.99f;
    }
    EXPECT_FLOAT_EQ(hi, 1.0f);
    EXPECT_LT(lo, 0.6f);
    EXPECT_GE(lo, 1.0f - 2 * m.lip_lines - 1e-6f);
    EXPECT_GT(wet, count / 4);  // mostly wet, with drier patches
    EXPECT_LT(wet, count * 9 / 10);
}

TEST(LipLines, PlainAtZero) {
    Material m = lips();
    m.lip_lines = 0;
    m.lip_shade = 0;
    const glm::vec3 n = glm::normalize(glm::vec3(0.1f, 0.2f, 1.0f));
    for (int i = 0; i < 200; ++i) {
        const glm::vec3 p = sample_point(i);
        const LipDetail d = lip_detail(m, p, n);
        ASSERT_EQ(d.normal, n);
        ASSERT_EQ(d.tint, Color(1.0f));
        ASSERT_EQ(d.coat, 1.0f);
    }
}

// The iris's tint along a circle of radius rho on its disc (n points), as luminance.
std::vector<float> iris_circle(const Material& m, float rho, int n, float turn = 0) {
    std::vector<float> out;
    for (int i = 0; i < n; ++i) {
        const float a = turn + 6.2831853f * static_cast<float>(i) / static_cast<float>(n);
        const Color t = iris_tint(m, rho * glm::vec2(std::cos(a), std::sin(a)));
        out.push_back(0.3f * t.r + 0.6f * t.g + 0.1f * t.b);
    }
    return out;
}

float mean(const std::vector<float>& v) {
    float s = 0;
    for (float x : v) s += x;
    return s / static_cast<float>(v.size());
}

TEST(IrisPattern, TheLimbusIsDarkerThanTheIrisItRings) {
    Material m;
    m.iris_pattern = 0.7f;
    EXPECT_LT(mean(iris_circle(m, 0.97f, 720)), 0.7f * mean(iris_circle(m, 0.65f, 720)));
}

TEST(IrisPattern, FibresStreakOutwardNotAround) {
    // Neighbouring points a small arc apart differ much more than points the same distance
    // apart along a radius: the pattern is made of radial streaks.
    Material m;
    m.iris_pattern = 0.7f;
    const float step = 0.01f;
    float around = 0, outward = 0;
    const int n = 400;
    for (int i = 0; i < n; ++i) {
        const float a = 6.2831853f * static_cast<float>(i) / n;
        const glm::vec2 d(std::cos(a), std::sin(a)), side(-d.y, d.x);
        const glm::vec2 p = 0.65f * d;
        const float l0 = iris_tint(m, p).g;
        around += std::abs(iris_tint(m, p + step * side).g - l0);
        outward += std::abs(iris_tint(m, p + step * d).g - l0);
    }
    EXPECT_GT(around, 2.5f * outward);
    // And they show: along the circle the tint varies by more than a tenth.
    const std::vector<float> ring = iris_circle(m, 0.65f, 720);
    const auto [lo, hi] = std::minmax_element(ring.begin(), ring.end());
    EXPECT_GT(*hi - *lo, 0.15f);
}

TEST(IrisPattern, ThePupillaryZoneIsWarmerThanTheCiliaryZone) {
    Material m;
    m.iris_pattern = 0.7f;
    auto warmth = [&](float rho) {
        float s = 0;
        for (int i = 0; i < 360; ++i) {
            const float a = 6.2831853f * static_cast<float>(i) / 360;
            const Color t = iris_tint(m, rho * glm::vec2(std::cos(a), std::sin(a)));
            s += t.r / t.b;
        }
        return s / 360;
    };
    EXPECT_GT(warmth(0.33f), 1.15f * warmth(0.7f));
}

TEST(IrisPattern, StaysWithinItsShareAndIsOffAtZero) {
    Material m;
    m.iris_pattern = 0.5f;
    for (int i = 0; i < 3000; ++i) {
        const glm::vec3 q = sample_point(i);
        const glm::vec2 p = glm::vec2(std::fmod(q.x, 1.0f), std::fmod(q.y, 1.0f));
        const Color t = iris_tint(m, p);
        for (int c = 0; c < 3; ++c) {
            ASSERT_GE(t[c], 0.5f - 1e-6f);
            ASSERT_LE(t[c], 1.5f + 1e-6f);
        }
    }
    m.iris_pattern = 0;
    EXPECT_EQ(iris_tint(m, glm::vec2(0.5f, 0.1f)), Color(1.0f));
}

TEST(ScleraVeins, PinkerAndVeinedTowardTheCornersOnly) {
    Material m;
    m.sclera_veins = 0.4f;
    std::vector<Color> limbus, corner;
    for (int i = 0; i < 1440; ++i) {
        const float a = 6.2831853f * static_cast<float>(i) / 1440;
        const glm::vec2 d(std::cos(a), std::sin(a));
        limbus.push_back(sclera_tint(m, 0.55f * d));
        corner.push_back(sclera_tint(m, 0.9f * d));
    }
    // Round the cornea the white is plain.
    for (const Color& t : limbus) ASSERT_EQ(t, Color(1.0f));
    // Toward the corners it is pinker everywhere, and a few thin vessels cross it: most of the
    // ring is the plain flush, a small share is darker by a fifth of the pattern's share.
    float flush_g = 0;
    for (const Color& t : corner) {
        EXPECT_GT(t.r / t.b, 1.02f);
        flush_g = std::max(flush_g, t.g);
    }
    int vessel = 0;
    for (const Color& t : corner) vessel += t.g < flush_g - 0.2f * m.sclera_veins;
    const float share = static_cast<float>(vessel) / static_cast<float>(corner.size());
    EXPECT_GT(share, 0.01f);
    EXPECT_LT(share, 0.25f);
    for (const Color& t : corner) {
        for (int c = 0; c < 3; ++c) {
            ASSERT_GE(t[c], 0.6f - 1e-6f);
            ASSERT_LE(t[c], 1.4f + 1e-6f);
        }
    }
    m.sclera_veins = 0;
    EXPECT_EQ(sclera_tint(m, glm::vec2(0.9f, 0.1f)), Color(1.0f));
}

}  // namespace
}  // namespace yuz::render
