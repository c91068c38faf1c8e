// Expression wrinkles: skin squeezed along one direction gets furrows across it (the normal
// tips along the squeeze, hardly across it), deeper the more it is squeezed; skin that is not
// squeezed, or squeezed under 2%, keeps its normal exactly; and the furrows stay in place as they deepen.

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "render/expression_wrinkles.h"

namespace yuz::render {
namespace {

// Scattered points over a flat 60 x 40 mm patch facing +z (a forehead seen from the front).
glm::vec3 patch_point(int i) {
    return {std::fmod(i * 0.7548776f * 17.0f, 60.0f) - 30.0f,
            std::fmod(i * 0.5698403f * 13.0f, 40.0f) + 20.0f, 90.0f};
}

Material wrinkled_skin() {
    Material m;
    m.wrinkles = 0.5f;
    m.wrinkle_spacing = 7.0f;
    return m;
}

// The mean tilt of the bent normal toward x and toward y (radians, about), over the patch.
glm::dvec2 mean_tilt(const Material& m, const glm::mat3& squeeze) {
    glm::dvec2 sum(0.0);
    const glm::vec3 n(0, 0, 1);
    const int count = 4000;
    for (int i = 0; i < count; ++i) {
        const WrinkleDetail w = wrinkle_detail(m, patch_point(i), squeeze, n);
        EXPECT_NEAR(glm::length(w.normal), 1.0f, 1e-5f);
        sum += glm::dvec2(std::abs(w.normal.x), std::abs(w.normal.y));
    }
    return sum / double(count);
}

glm::mat3 squeezed(float amount, const glm::vec3& direction) {
    const glm::vec3 d = glm::normalize(direction);
    return amount * glm::outerProduct(d, d);
}

TEST(ExpressionWrinkles, SkinSqueezedVerticallyFurrowsAcrossIt) {
    const glm::dvec2 tilt = mean_tilt(wrinkled_skin(), squeezed(0.25f, {0, 1, 0}));
    // Horizontal furrows: their walls tip the normal up and down.
    EXPECT_GT(tilt.y, 0.04);
    EXPECT_GT(tilt.y, 5 * tilt.x);
}

TEST(ExpressionWrinkles, SkinSqueezedAcrossFurrowsUpAndDown) {
    const glm::dvec2 tilt = mean_tilt(wrinkled_skin(), squeezed(0.25f, {1, 0, 0}));
    EXPECT_GT(tilt.x, 0.04);
    EXPECT_GT(tilt.x, 5 * tilt.y);
}

TEST(ExpressionWrinkles, DeeperTheMoreTheSkinIsSqueezed) {
    const double slight = mean_tilt(wrinkled_skin(), squeezed(0.06f, {0, 1, 0})).y;
    const double strong = mean_tilt(wrinkled_skin(), squeezed(0.25f, {0, 1, 0})).y;
    EXPECT_GT(slight, 0.002);
    EXPECT_GT(strong, 3 * slight);
}

TEST(ExpressionWrinkles, SkinNotSqueezedKeepsItsNormal) {
    const Material m = wrinkled_skin();
    const glm::vec3 n = glm::normalize(glm::vec3(0.2f, 0.3f, 0.9f));
    for (int i = 0; i < 500; ++i) {
        const glm::vec3 p = patch_point(i);
        for (const glm::mat3& squeeze : {glm::mat3(0.0f), squeezed(0.015f, {0, 1, 0})}) {
            const WrinkleDetail w = wrinkle_detail(m, p, squeeze, n);
            EXPECT_EQ(w.normal, n);
            EXPECT_EQ(w.tint, Color(1.0f));
        }
    }
}

TEST(ExpressionWrinkles, NoneWithoutTheMaterialsWrinkles) {
    Material m = wrinkled_skin();
    m.wrinkles = 0;
    const glm::vec3 n(0, 0, 1);
    for (int i = 0; i < 200; ++i)
        EXPECT_EQ(wrinkle_detail(m, patch_point(i), squeezed(0.3f, {0, 1, 0}), n).normal, n);
}

// As an expression builds up the furrows deepen where they are: drawn on the rest surface,
// their places do not depend on how much the skin is squeezed (furrows sliding over the skin
// as the brows rise would read as ripples crawling up the forehead).
TEST(ExpressionWrinkles, FurrowsDeepenInPlaceAsTheSqueezeGrows) {
    const Material m = wrinkled_skin();
    const glm::vec3 n(0, 0, 1);
    int tilted = 0;
    for (int i = 0; i < 400; ++i) {
        const glm::vec3 p(3.0f, 20.0f + 0.1f * static_cast<float>(i), 90.0f);  // up the forehead
        const float slight = wrinkle_detail(m, p, squeezed(0.08f, {0, 1, 0}), n).normal.y;
        const float strong = wrinkle_detail(m, p, squeezed(0.25f, {0, 1, 0}), n).normal.y;
        if (std::abs(strong) < 1e-3f) continue;
        ++tilted;
        EXPECT_GT(slight * strong, 0.0f) << "at y = " << p.y;
        EXPECT_GT(std::abs(strong), std::abs(slight)) << "at y = " << p.y;
    }
    EXPECT_GT(tilted, 100);
}

// How often the normal's tilt up the patch changes sign along vertical lines over it (twice
// a furrow), with the skin squeezed up and down.
int tilt_reversals(float spacing_share) {
    const Material m = wrinkled_skin();
    const glm::mat3 squeeze = squeezed(0.25f, {0, 1, 0});
    int reversals = 0;
    for (float x = -25; x <= 25; x += 5) {
        float last = 0;
        for (float y = 20; y < 60; y += 0.05f) {
            const float t =
                wrinkle_detail(m, {x, y, 90}, squeeze, {0, 0, 1}, spacing_share).normal.y;
            if (std::abs(t) < 1e-3f) continue;
            if (last != 0 && (t > 0) != (last > 0)) ++reversals;
            last = t;
        }
    }
    return reversals;
}

// The head's map can ask for finer furrows (crow's feet beside the eyes): half the share,
// about twice as many; a share between halvings blends the two, so it is finer than the
// material's too.
TEST(ExpressionWrinkles, ASmallerSpacingShareDrawsFinerFurrows) {
    const int full = tilt_reversals(1.0f), half = tilt_reversals(0.5f);
    EXPECT_GT(full, 20);
    EXPECT_GT(half, 1.6 * full);
    EXPECT_LT(half, 2.5 * full);
    EXPECT_GT(tilt_reversals(0.7f), 1.5 * full);
}

// A forehead's guide: level sets of the height plus a parabola across, 6 mm lower 45 mm out.
FurrowGuide forehead_guide(const glm::vec3& p, float weight = 1.0f) {
    constexpr float kFall = 6.0f / (45.0f * 45.0f);
    return {p.y + kFall * p.x * p.x, {2 * kFall * p.x, 1, 0}, weight};
}

// How dark the furrows' grooves are on average, over the patch's points near (within a
// twentieth of the spacing) and half-way between the guide's level sets a spacing apart.
struct GrooveShade {
    double on_lines = 0, between = 0;
};
GrooveShade shade_by_guide(const glm::mat3& squeeze, bool guided) {
    const Material m = wrinkled_skin();
    GrooveShade s;
    int on = 0, off = 0;
    for (int i = 0; i < 20000; ++i) {
        const glm::vec3 p = patch_point(i);
        const FurrowGuide g = forehead_guide(p);
        const WrinkleDetail w =
            wrinkle_detail(m, p, squeeze, {0, 0, 1}, 1.0f, guided ? g : FurrowGuide{});
        const float phase = g.value / m.wrinkle_spacing;
        const float from_line = std::abs(phase - std::round(phase));
        const double dark = 1.0 - w.tint.x;
        if (from_line < 0.05f) s.on_lines += dark, ++on;
        if (from_line > 0.45f) s.between += dark, ++off;
    }
    s.on_lines /= on;
    s.between /= off;
    return s;
}

// Guided, the grooves lie along the guide's curved level sets, however the squeeze turns
// within about 25 degrees of its gradient; unguided, straight across a turned squeeze, they
// cross those curves (squeezed straight up they run near them over the middle).
TEST(ExpressionWrinkles, GuidedFurrowsFollowTheGuidesLevelSets) {
    for (const float degrees : {0.0f, 12.0f, -12.0f}) {
        const float a = glm::radians(degrees);
        const glm::mat3 squeeze = squeezed(0.25f, {std::sin(a), std::cos(a), 0});
        const GrooveShade guided = shade_by_guide(squeeze, true);
        EXPECT_GT(guided.on_lines, 0.02) << degrees;
        EXPECT_GT(guided.on_lines, 10 * guided.between) << degrees;
        if (degrees == 0) continue;
        const GrooveShade straight = shade_by_guide(squeeze, false);
        EXPECT_LT(straight.on_lines, 3 * straight.between) << degrees;
    }
}

// The guided pattern is the same whichever way the skin is squeezed within about 20 degrees of
// the guide's gradient, so the lines keep their course where the muscles' pull turns from one
// spot of skin to the next.
TEST(ExpressionWrinkles, GuidedFurrowsKeepTheirCourseAsTheSqueezeTurns) {
    const Material m = wrinkled_skin();
    const glm::mat3 up = squeezed(0.25f, {0, 1, 0});
    const glm::mat3 turned = squeezed(0.25f, {std::sin(0.2f), std::cos(0.2f), 0});
    int differ_unguided = 0;
    for (int i = 0; i < 2000; ++i) {
        const glm::vec3 p = patch_point(i);
        const FurrowGuide g = forehead_guide(p);
        EXPECT_EQ(wrinkle_detail(m, p, up, {0, 0, 1}, 1.0f, g).normal,
                  wrinkle_detail(m, p, turned, {0, 0, 1}, 1.0f, g).normal);
        if (glm::length(wrinkle_detail(m, p, up, {0, 0, 1}).normal -
                        wrinkle_detail(m, p, turned, {0, 0, 1}).normal) > 1e-3f)
            ++differ_unguided;
    }
    EXPECT_GT(differ_unguided, 200);
}

// Squeezed across the guide's gradient (a frown between the brows, where the forehead's guide
// still reaches), the furrows are the squeeze's own, upright: the guide does not draw them.
TEST(ExpressionWrinkles, SkinSqueezedAcrossTheGuideFurrowsAcrossTheSqueeze) {
    const Material m = wrinkled_skin();
    const glm::mat3 across = squeezed(0.25f, {1, 0, 0});
    for (int i = 0; i < 500; ++i) {
        const glm::vec3 p = patch_point(i);
        EXPECT_EQ(wrinkle_detail(m, p, across, {0, 0, 1}, 1.0f, forehead_guide(p)).normal,
                  wrinkle_detail(m, p, across, {0, 0, 1}).normal);
    }
}

}  // namespace
}  // namespace yuz::render
