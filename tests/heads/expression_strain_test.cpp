// Expressions squeeze the default head's skin where real faces crease, so the renderer's
// expression wrinkles (render/expression_wrinkles.h) have something to act on: raised brows
// (SURPRISE, the EYEBROW overlay) shorten the forehead vertically and a frown (ANGER) squeezes
// the skin between the brows across; the face at rest is not squeezed anywhere; the cheeks and
// jaw, which bunch instead of creasing, draw no furrows (the head's wrinkle map); a smile
// squeezes the skin beside the eyes' outer corners up and down, for crow's feet; and the
// forehead's furrow guide lies along the raised brows' squeeze (its lines are drawn) and across
// a frown's (whose own upright lines are).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "database/database.h"
#include "face/pose.h"
#include "face/skin_strain.h"
#include "heads/default_head.h"

namespace yuz::test {
namespace {

// The mean, over the skin's vertices in a region (rest position), of the
// compression along x and y (the tensor's xx and yy) and in all (its trace).
struct Squeeze {
    double across = 0, up = 0, total = 0, largest = 0;
    int vertices = 0;
};

Squeeze squeeze(const FaceState& state, const std::function<bool(const glm::vec3&)>& in) {
    const PosedHead posed = pose(default_head(), state);
    Squeeze s;
    const PosedMesh& m = posed_mesh(posed, "face");
    for (std::size_t v = 0; v < m.reference.size(); ++v) {
        if (!in(m.reference[v])) continue;
        const glm::mat3& t = m.compression[v];
        const double trace = t[0][0] + t[1][1] + t[2][2];
        s.across += t[0][0];
        s.up += t[1][1];
        s.total += trace;
        s.largest = std::max(s.largest, trace);
        ++s.vertices;
    }
    if (s.vertices > 0) s.across /= s.vertices, s.up /= s.vertices, s.total /= s.vertices;
    return s;
}

FaceState expression(Expression e, int level) {
    FaceState s;
    add_pose(s, pose_at_level(default_database().expression(e), level));
    return s;
}

void report(const char* name, const Squeeze& s) {
    if (std::getenv("YUZ_TEST_VERBOSE"))
        std::printf("%s: %d vertices, mean compression %.3f (across %.3f, up %.3f), most %.3f\n",
                    name, s.vertices, s.total, s.across, s.up, s.largest);
}

// The forehead: above the brows, below the hairline, off the temples.
bool forehead(const glm::vec3& p) { return std::abs(p.x) < 30 && p.y > 32 && p.y < 60 && p.z > 60; }
// Between the brows: the glabella above the nose's root.
bool glabella(const glm::vec3& p) { return std::abs(p.x) < 9 && p.y > 14 && p.y < 30 && p.z > 60; }

TEST(ExpressionStrain, TheFaceAtRestIsNotSqueezed) {
    const Squeeze s = squeeze(FaceState{}, [](const glm::vec3&) { return true; });
    EXPECT_LT(s.largest, 1e-4);
}

TEST(ExpressionStrain, RaisedBrowsShortenTheForeheadVertically) {
    for (const auto& [name, state] :
         {std::pair{"SURPRISE 10", expression(Expression::Surprise, 10)}, std::pair{"EYEBROW 10", [] {
              FaceState s;
              add_pose(s, pose_at_level(default_database().overlay(LevelOverlay::Eyebrow), 10));
              return s;
          }()}}) {
        const Squeeze s = squeeze(state, forehead);
        report(name, s);
        // Shortened by over a tenth on average (furrows from 2%, at full depth from 20%), and
        // mostly up and down, so the furrows run across the forehead.
        EXPECT_GT(s.total, 0.1) << name;
        EXPECT_GT(s.up, 0.75 * s.total) << name;
        EXPECT_LT(s.across, 0.1 * s.total) << name;
    }
}

// A frown squeezes the skin between the brows, drawn together and down, and mostly across,
// so the lines there stand upright, as a frown's do. Before the rig had Procerus the skin was
// squeezed three times as much up and down as across (the lowered brows pressing down on it),
// and a frown drew no upright lines between the brows.
TEST(ExpressionStrain, AFrownSqueezesTheSkinBetweenTheBrowsAcross) {
    const Squeeze rest = squeeze(FaceState{}, glabella);
    const Squeeze anger = squeeze(expression(Expression::Anger, 10), glabella);
    report("ANGER 10 between the brows", anger);
    EXPECT_LT(rest.largest, 1e-4);
    EXPECT_GT(anger.total, 0.08);
    EXPECT_GT(anger.across, 0.75 * anger.total);
}

// The cheeks and the jaw's sides, beside and below the nose, off the lips.
bool cheeks_and_jaw(const glm::vec3& p) {
    return std::abs(p.x) > 22 && p.y < -15 && p.y > -115 && p.z > 20;
}

// A smile and an open jaw squeeze the cheeks and the jaw's sides by a third or more, but skin
// there bunches into folds instead of creasing: the head's wrinkle map leaves it no squeeze to
// draw furrows with (under 2%, where none are drawn). Without the map a smile drew rows of
// furrows over the cheeks like scratches, and every open vowel faint lines along the jaw.
TEST(ExpressionStrain, ASmileAndAnOpenJawDrawNoFurrowsOnTheCheeks) {
    FaceState smile = expression(Expression::Happiness, 10);
    add_pose(smile, pose_at_level(default_database().overlay(LevelOverlay::Smile), 10));
    FaceState open;
    add_pose(open, default_database().posture(VisualClass::A));
    for (const auto& [name, state] : {std::pair{"HAPPINESS 10 + SMILE 10", smile},
                                      std::pair{"a", open}}) {
        const Squeeze s = squeeze(state, cheeks_and_jaw);
        report(name, s);
        EXPECT_GT(s.vertices, 1000) << name;
        EXPECT_LT(s.largest, 0.02) << name;
    }
    // The map is what holds it back: the same skin without it is squeezed (by the measure
    // itself, on the posed and rest positions).
    const PosedHead posed = pose(default_head(), smile);
    const PosedMesh& m = posed_mesh(posed, "face");
    const auto raw = compression_tensors(m.reference, m.positions, m.triangles);
    double largest = 0;
    for (std::size_t v = 0; v < raw.size(); ++v)
        if (cheeks_and_jaw(m.reference[v]))
            largest = std::max(largest, double(raw[v][0][0] + raw[v][1][1] + raw[v][2][2]));
    EXPECT_GT(largest, 0.3);
}

// Beside the eyes' outer corners, where crow's feet run out from them: 6.5-14.5 mm out from
// the corner (about 43.5 mm off the midline), within 2.5 mm of its height.
bool beside_outer_corners(const glm::vec3& p) {
    return std::abs(p.x) > 50 && std::abs(p.x) < 58 && std::abs(p.y - 0.7f) < 2.5f && p.z > 40;
}
// The same band's outer half, 9.5-14.5 mm out: the lines reach that far.
bool outer_half(const glm::vec3& p) { return beside_outer_corners(p) && std::abs(p.x) > 53; }

// A genuine smile contracts Orbicularis Oculi's orbital part, which gathers the skin beside
// the eyes' outer corners up and down, so it creases in lines running out from the corners
// (crow's feet). Before the rig had the muscle, no smile moved the skin there at all.
TEST(ExpressionStrain, ASmileSqueezesTheSkinBesideTheEyesOuterCornersVertically) {
    const Squeeze rest = squeeze(FaceState{}, beside_outer_corners);
    const Squeeze smile = squeeze(expression(Expression::Happiness, 10), beside_outer_corners);
    report("HAPPINESS 10 beside the outer corners", smile);
    const Squeeze outer = squeeze(expression(Expression::Happiness, 10), outer_half);
    report("HAPPINESS 10 9.5-14.5 mm out", outer);
    EXPECT_GT(rest.vertices, 40);
    EXPECT_LT(rest.largest, 1e-4);
    // Furrows from 2%, at full depth from 20%; mostly up and down (the lines fan out a
    // little from the corner, so not all of it), so they run out from the corner.
    EXPECT_GT(smile.total, 0.1);
    EXPECT_GT(smile.largest, 0.2);
    EXPECT_GT(smile.up, 0.6 * smile.total);
    EXPECT_LT(smile.across, 0.25 * smile.total);
    EXPECT_GT(outer.total, 0.05);
    EXPECT_GT(outer.up, 0.75 * outer.total);
}

// Over a region's vertices, the share of the squeeze along the head's furrow guide's gradient
// (1: the guide draws the furrows, 0: the squeeze's own straight lines do), weighted by the
// squeeze; and the part of the squeeze where that share is over 0.65 (the guide's weight at
// least half).
struct GuideShare {
    double mean = 0, guided = 0;
};
GuideShare guide_share(const FaceState& state, const std::function<bool(const glm::vec3&)>& in) {
    const PosedHead posed = pose(default_head(), state);
    const PosedMesh& m = posed_mesh(posed, "face");
    GuideShare g;
    EXPECT_EQ(m.furrow_guide.size(), m.reference.size());
    if (m.furrow_guide.size() != m.reference.size()) return g;
    // Each vertex's gradient: its triangles' (the guide is linear across each), by area.
    std::vector<glm::vec3> gradient(m.reference.size(), glm::vec3(0.0f));
    for (const glm::uvec3& t : m.triangles) {
        const glm::vec3 e1 = m.reference[t.y] - m.reference[t.x];
        const glm::vec3 e2 = m.reference[t.z] - m.reference[t.x];
        const glm::vec3 n = glm::cross(e1, e2);
        if (glm::dot(n, n) < 1e-12f) continue;
        const float f0 = m.furrow_guide[t.x].x;
        const glm::vec3 grad = ((m.furrow_guide[t.y].x - f0) * glm::cross(e2, n) +
                                (m.furrow_guide[t.z].x - f0) * glm::cross(n, e1)) /
                               glm::dot(n, n);
        for (int k = 0; k < 3; ++k) gradient[t[k]] += glm::length(n) * grad;
    }
    double total = 0;
    for (std::size_t v = 0; v < m.reference.size(); ++v) {
        if (!in(m.reference[v]) || m.furrow_guide[v].y < 0.99f) continue;
        const glm::mat3& t = m.compression[v];
        const double trace = t[0][0] + t[1][1] + t[2][2];
        if (trace < 0.02 || glm::length(gradient[v]) < 1e-6f) continue;
        const glm::vec3 d = glm::normalize(gradient[v]);
        const double share = glm::dot(d, t * d) / trace;
        g.mean += trace * share;
        if (share > 0.65) g.guided += trace;
        total += trace;
    }
    EXPECT_GT(total, 0);
    if (total > 0) g.mean /= total, g.guided /= total;
    return g;
}

// The forehead's lines follow the head's furrow guide, level across its middle and falling
// over the temples, where raised brows squeeze it along the guide's gradient: there straight
// across the squeeze, whose direction turns 10-30 degrees from one spot to the next with the
// frontalis muscles' pull, they bent into a chevron over the middle and broke into dashes. A
// frown squeezes the skin between the brows across the guide, which leaves its upright lines
// to the squeeze.
TEST(ExpressionStrain, RaisedBrowsSqueezeTheForeheadAlongItsFurrowGuideAndAFrownAcrossIt) {
    for (const auto& [name, state] :
         {std::pair{"SURPRISE 10", expression(Expression::Surprise, 10)},
          std::pair{"FEAR 10", expression(Expression::Fear, 10)},
          std::pair{"SADNESS 10", expression(Expression::Sadness, 10)}}) {
        const GuideShare g = guide_share(state, forehead);
        if (std::getenv("YUZ_TEST_VERBOSE"))
            std::printf("%s on the forehead: share along the guide %.2f, guided %.2f\n", name,
                        g.mean, g.guided);
        EXPECT_GT(g.mean, 0.8) << name;
        EXPECT_GT(g.guided, 0.9) << name;
    }
    const GuideShare frown = guide_share(expression(Expression::Anger, 10), glabella);
    if (std::getenv("YUZ_TEST_VERBOSE"))
        std::printf("ANGER 10 between the brows: share along the guide %.2f, guided %.2f\n",
                    frown.mean, frown.guided);
    EXPECT_LT(frown.mean, 0.3);
    EXPECT_LT(frown.guided, 0.1);
}

// Beside the eyes' outer corners the guide fans out from the corner, and a smile squeezes the
// skin across the fan's lines, so they are drawn as crow's feet radiating from it (straight
// across the squeeze, the lines of two planes' families blended there into a star of short
// lines meeting at the corner).
TEST(ExpressionStrain, ASmileSqueezesTheSkinBesideTheEyesAcrossTheGuidesFan) {
    const GuideShare smile = guide_share(expression(Expression::Happiness, 10), beside_outer_corners);
    if (std::getenv("YUZ_TEST_VERBOSE"))
        std::printf("HAPPINESS 10 beside the outer corners: share along the guide %.2f, "
                    "guided %.2f\n",
                    smile.mean, smile.guided);
    EXPECT_GT(smile.mean, 0.8);
    EXPECT_GT(smile.guided, 0.9);
}

}  // namespace
}  // namespace yuz::test
