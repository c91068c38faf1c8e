// The six expressions of the database on the default head, at levels 3 and 10, move the
// features a viewer reads them by (issue 4): the mouth's corners, the inner and outer brows,
// the upper lip and the jaw, each by a visible amount already at level 3.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <glm/geometric.hpp>

#include "database/database.h"
#include "face/head_loader.h"
#include "face/pose.h"
#include "heads/default_head.h"
#include "heads/head_files.h"
#include "heads/skin_folds.h"

namespace yuz::test {
namespace {

// Where the features are, in millimetres.
struct Features {
    glm::dvec3 corner;      // left corner of the mouth
    glm::dvec3 inner_brow;  // left eyebrow's medial end
    glm::dvec3 outer_brow;  // left eyebrow's lateral part
    glm::dvec3 upper_lip;   // the upper lip's middle
    glm::dvec3 lower_lip;   // the lower lip's middle
};

class Expressions : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        const double st = default_head().stomion.value().y;  // the lip line (generator)
        // Skin vertices at rest nearest to each landmark, outermost first.
        const auto nearest = [](glm::dvec3 at) {
            std::size_t best = 0;
            double best_d = 1e9;
            for (std::size_t v = 0; v < default_head().skin.positions.size(); ++v) {
                const glm::dvec3 p(default_head().skin.positions[v]);
                if (p.z < 60) continue;
                const double d = std::hypot(p.x - at.x, p.y - at.y) - 0.01 * p.z;
                if (d < best_d) best = v, best_d = d;
            }
            return best;
        };
        ids_ = new std::array<std::size_t, 5>{nearest({25.0, st - 0.8, 0}),
                                              nearest({15.0, 19.5, 0}), nearest({45.0, 20.0, 0}),
                                              nearest({0.0, st + 4, 0}), nearest({0.0, st - 5, 0})};
    }
    static void TearDownTestSuite() {
        delete ids_;
    }
    static Features features(const FaceState& s) {
        const PosedHead posed = pose(default_head(), s);
        const PosedMesh& m = posed_mesh(posed, "face");
        const auto at = [&](int i) { return glm::dvec3(m.positions[(*ids_)[i]]); };
        return {at(0), at(1), at(2), at(3), at(4)};
    }
    static Features at_level(Expression e, int level) {
        FaceState s;
        add_pose(s, pose_at_level(default_database().expression(e), level));
        return features(s);
    }

    static std::array<std::size_t, 5>* ids_;
};
std::array<std::size_t, 5>* Expressions::ids_ = nullptr;

TEST_F(Expressions, HappinessLiftsAndWidensTheCorners) {
    const Features rest = features(FaceState{});
    for (int level : {3, 10}) {
        const Features f = at_level(Expression::Happiness, level);
        EXPECT_GT(f.corner.y - rest.corner.y, level == 3 ? 1.5 : 3.0) << level;
        EXPECT_GT(f.corner.x - rest.corner.x, level == 3 ? 0.5 : 1.0) << level;
    }
}

// A smile bunches the cheeks without drawing a line down each of them: over the cheek 30-60 mm
// off the midline, from the nose's base to the jaw, the skin bends little more than at rest,
// and least where Zygomatic Major's zone ends (44-60 mm off the midline) and, beside the nose
// (34-42 mm), where Levator Anguli Oris's does. (Each field stopped with a kink there: with
// the Parke-Waters formula a line showed down each cheek, 4.2 degrees of new fold at level 10,
// 11.8 with Zygomatic Major 12 mm under the skin; with SMILE over it one beside the nose, 7.4.
// With the smooth formula 2.9 and 4.5; the sharpest fold left, 6.4, is where the corner's
// bulge meets the chin.)
TEST_F(Expressions, ASmileDrawsNoLineDownTheCheeks) {
    const std::uint32_t skin = *default_head().material_index("skin");
    const auto cheek = [&](const glm::dvec3& p, std::size_t t0, std::size_t t1) {
        if (default_head().skin.triangle_material[t0] != skin ||
            default_head().skin.triangle_material[t1] != skin)
            return false;
        const double ax = std::abs(p.x);
        return p.z >= 30 && ax >= 30 && ax <= 60 && p.y <= -48 && p.y >= -95;
    };
    // The cheek from `from` to `to` mm off the midline, above the mouth's corners' height.
    const auto band = [&](double from, double to) {
        return [&, from, to](const glm::dvec3& p, std::size_t t0, std::size_t t1) {
            const double ax = std::abs(p.x);
            return cheek(p, t0, t1) && ax >= from && ax <= to && p.y >= -80;
        };
    };
    const auto check = [&](const FaceState& s, const std::string& name) {
        const PosedHead posed = pose(default_head(), s);
        glm::dvec3 at{0.0};
        const double fold = sharpest_new_fold(default_head(), posed, cheek, &at);
        const double zygomatic = sharpest_new_fold(default_head(), posed, band(44, 60));
        const double beside_nose = sharpest_new_fold(default_head(), posed, band(34, 42));
        if (std::getenv("YUZ_TEST_VERBOSE"))
            std::printf("%s: sharpest new fold on the cheeks %.1f degrees at (%.1f %.1f %.1f); "
                        "44-60 mm off the midline %.1f, 34-42 mm %.1f\n",
                        name.c_str(), fold, at.x, at.y, at.z, zygomatic, beside_nose);
        EXPECT_LT(fold, 8.0) << name << ": a line down the cheek";
        EXPECT_LT(zygomatic, 3.5) << name << ": a line where Zygomatic Major's pull ends";
        EXPECT_LT(beside_nose, 6.0) << name << ": a line beside the nose";
    };
    for (int level : {3, 10}) {
        FaceState s;
        add_pose(s, pose_at_level(default_database().expression(Expression::Happiness), level));
        check(s, "HAPPINESS " + std::to_string(level));
        add_pose(s, pose_at_level(default_database().overlay(LevelOverlay::Smile), 10));
        check(s, "HAPPINESS " + std::to_string(level) + " and SMILE 10");
    }
}

// The left eye, and its lower lid and the skin just under it (from 3 to 16 mm under the eye's
// centre, within 16 mm of it across, in front of it), where a muscle's pull may crease the lid.
const Eye& left_eye(const Head& head) {
    return head.eyes[0].side == Side::Left ? head.eyes[0] : head.eyes[1];
}
bool on_lower_lid(const Eye& eye, const glm::dvec3& p) {
    const glm::dvec3 c(eye.center);
    return std::abs(p.x - c.x) < 16 && p.y < c.y - 3 && p.y > c.y - 16 && p.z > c.z;
}

// A genuine smile also contracts Orbicularis Oculi's palpebral part, which raises the lower
// lids: under the pupil their margin rises, sliding over the eyeball and never into it, and
// stops short of the pupil, without creasing the lid or the skin under it. (Before, a smile
// left the eyes as they were at rest, wide open over a smiling mouth; the muscle as first laid
// out moved the lid's skin up more than its margin and folded it over the iris, and the hold
// off the eyeball, ended with a step, drew a line under the lid.) Disgust narrows the eyes
// the same way, a little less.
TEST_F(Expressions, HappinessAndDisgustRaiseTheLowerLidsOverTheEyeball) {
    const Head& head = default_head();
    const Eye& eye = left_eye(head);
    const glm::dvec3 c(eye.center);
    const double radius = eye.eyeball_radius;
    // The lower margin's inner edge under the pupil: the skin nearest the eye's centre there
    // (over the cornea's edge, 2.7 mm off the eyeball).
    double nearest = 1e9;
    const auto under_pupil = [&](const glm::dvec3& p) {
        return p.y < c.y - 3 && p.y > c.y - 12 && std::abs(p.x - c.x) < 3 && p.z > c.z;
    };
    for (const auto& q : head.skin.positions)
        if (under_pupil(glm::dvec3(q))) nearest = std::min(nearest, glm::length(glm::dvec3(q) - c));
    std::vector<std::size_t> margin;
    for (std::size_t v = 0; v < head.skin.positions.size(); ++v) {
        const glm::dvec3 p(head.skin.positions[v]);
        if (under_pupil(p) && glm::length(p - c) < nearest + 0.3) margin.push_back(v);
    }
    ASSERT_GT(margin.size(), 3u);
    const auto lower_lid = [&](const glm::dvec3& p, std::size_t, std::size_t) {
        return on_lower_lid(eye, p);
    };
    struct Case {
        const char* name;
        Expression expression;
        int level;
        double rise;  // at least, mm
    };
    for (const Case& k : {Case{"HAPPINESS", Expression::Happiness, 3, 0.3},
                          Case{"HAPPINESS", Expression::Happiness, 10, 1.0},
                          Case{"DISGUST", Expression::Disgust, 3, 0.2},
                          Case{"DISGUST", Expression::Disgust, 10, 0.7}}) {
        const int level = k.level;
        FaceState s;
        add_pose(s, pose_at_level(default_database().expression(k.expression), level));
        const PosedHead posed = pose(head, s);
        const std::vector<glm::dvec3> face = part_surface(posed, "face").positions;
        ASSERT_EQ(face.size(), head.skin.positions.size());
        double rise = 0, top = -1e9, deepest = 1e9;
        for (std::size_t v : margin) {
            rise += (face[v].y - head.skin.positions[v].y) / margin.size();
            top = std::max(top, face[v].y);
        }
        for (std::size_t v = 0; v < face.size(); ++v)
            if (glm::length(glm::dvec3(head.skin.positions[v]) - c) >= radius)
                deepest = std::min(deepest, glm::length(face[v] - c));
        glm::dvec3 at{0.0};
        const double fold = sharpest_new_fold(head, posed, lower_lid, &at);
        if (std::getenv("YUZ_TEST_VERBOSE"))
            std::printf("%s %d: the lower margin rises %.2f mm, to %.2f mm under the eye's "
                        "centre; nearest skin to the eye's centre %.3f mm; sharpest new fold on "
                        "the lower lid %.1f degrees at (%.1f %.1f %.1f)\n",
                        k.name, level, rise, c.y - top, deepest, fold, at.x, at.y, at.z);
        EXPECT_GT(rise, k.rise) << k.name << " " << level;
        EXPECT_LT(top, c.y - 0.5 * eye.pupil_diameter - 0.5)
            << k.name << " " << level << ": over the pupil";
        EXPECT_GT(deepest, radius - 0.01) << k.name << " " << level << ": skin inside the eyeball";
        EXPECT_LT(fold, 10.0) << k.name << " " << level << ": a crease on the lower lid";
    }
}

// No expression creases the lower lid or the eye's inner corner, where the margin the blink
// turns (EYEBLINK, which no muscle moves) meets skin the muscles do move. (Levator Labii
// Superioris Alaeque Nasi, attached beside the nose's root above the corner, pulled the skin
// under the corner up past the margin: 80 degrees of new fold there in DISGUST 10 and a dark
// notch at the caruncle's tip; attached lower, beside the corner, it leaves the corner be.)
TEST_F(Expressions, NoExpressionCreasesTheLowerLid) {
    const Head& head = default_head();
    const Eye& eye = left_eye(head);
    const auto lower_lid = [&](const glm::dvec3& p, std::size_t, std::size_t) {
        return on_lower_lid(eye, p);
    };
    for (Expression e : all_expressions()) {
        FaceState s;
        add_pose(s, pose_at_level(default_database().expression(e), 10));
        glm::dvec3 at{0.0};
        const double fold = sharpest_new_fold(head, pose(head, s), lower_lid, &at);
        if (std::getenv("YUZ_TEST_VERBOSE"))
            std::printf("%s 10: sharpest new fold on the lower lid %.1f degrees at (%.1f %.1f "
                        "%.1f)\n",
                        expression_name(e), fold, at.x, at.y, at.z);
        EXPECT_LT(fold, 10.0) << expression_name(e);
    }
}

// Raised brows draw no band across the nose's root: between the eyes, 3-12 mm off the midline,
// from under the upper lids' height to the brows' medial ends, the skin bends little more than
// at rest. (The inner frontalis's pull ended at the eyes' height with a kink, and SURPRISE,
// FEAR and SADNESS drew a pale band across the root there: 7.5, 7.9 and 5.3 degrees of new
// fold with the Parke-Waters formula, 3.2-3.9 with the smooth one. On the midline itself the
// raised brows still fold the nasion's skin by 5.4-6.6 degrees, as before: 6.3-7.9.)
TEST_F(Expressions, RaisedBrowsDrawNoBandAcrossTheNoseRoot) {
    const std::uint32_t skin = *default_head().material_index("skin");
    const auto root = [&](const glm::dvec3& p, std::size_t t0, std::size_t t1) {
        return default_head().skin.triangle_material[t0] == skin &&
               default_head().skin.triangle_material[t1] == skin && p.z >= 70 &&
               std::abs(p.x) >= 3 && std::abs(p.x) <= 12 && p.y >= -8 && p.y <= 14;
    };
    for (Expression e : {Expression::Surprise, Expression::Fear, Expression::Sadness}) {
        FaceState s;
        add_pose(s, pose_at_level(default_database().expression(e), 10));
        glm::dvec3 at{0.0};
        const double fold = sharpest_new_fold(default_head(), pose(default_head(), s), root, &at);
        if (std::getenv("YUZ_TEST_VERBOSE"))
            std::printf("%d: sharpest new fold on the nose's root %.1f degrees at (%.1f %.1f %.1f)"
                        "\n",
                        static_cast<int>(e), fold, at.x, at.y, at.z);
        EXPECT_LT(fold, 5.0) << static_cast<int>(e) << ": a band across the nose's root";
    }
}

TEST_F(Expressions, SadnessLowersTheCornersAndRaisesTheInnerBrows) {
    const Features rest = features(FaceState{});
    for (int level : {3, 10}) {
        const Features f = at_level(Expression::Sadness, level);
        EXPECT_LT(f.corner.y - rest.corner.y, level == 3 ? -1.0 : -2.0) << level;
        EXPECT_GT(f.inner_brow.y - rest.inner_brow.y, level == 3 ? 1.0 : 2.5) << level;
        // The inner end rises more than the outer part: the brows slant.
        EXPECT_GT(f.inner_brow.y - rest.inner_brow.y, f.outer_brow.y - rest.outer_brow.y + 0.5)
            << level;
    }
}

TEST_F(Expressions, AngerLowersTheBrowsAndPressesTheLips) {
    const Features rest = features(FaceState{});
    for (int level : {3, 10}) {
        const Features f = at_level(Expression::Anger, level);
        EXPECT_LT(f.inner_brow.y - rest.inner_brow.y, level == 3 ? -1.5 : -3.0) << level;
        EXPECT_LT(f.outer_brow.y - rest.outer_brow.y, level == 3 ? -1.0 : -2.0) << level;
        EXPECT_LT(std::abs((f.upper_lip.y - f.lower_lip.y) - (rest.upper_lip.y - rest.lower_lip.y)),
                  2.0)
            << level << ": the lips part";
    }
}

TEST_F(Expressions, FearRaisesTheBrowsAndStretchesTheMouth) {
    const Features rest = features(FaceState{});
    for (int level : {3, 10}) {
        const Features f = at_level(Expression::Fear, level);
        EXPECT_GT(f.inner_brow.y - rest.inner_brow.y, level == 3 ? 1.0 : 2.5) << level;
        EXPECT_GT(f.corner.x - rest.corner.x, level == 3 ? 0.7 : 1.5) << level;
        EXPECT_GT((f.upper_lip.y - f.lower_lip.y) - (rest.upper_lip.y - rest.lower_lip.y),
                  level == 3 ? 0.5 : 3.0)
            << level << ": the mouth stays shut";
    }
}

TEST_F(Expressions, SurpriseRaisesTheWholeBrowAndDropsTheJaw) {
    const Features rest = features(FaceState{});
    for (int level : {3, 10}) {
        const Features f = at_level(Expression::Surprise, level);
        EXPECT_GT(f.inner_brow.y - rest.inner_brow.y, level == 3 ? 1.0 : 2.5) << level;
        EXPECT_GT(f.outer_brow.y - rest.outer_brow.y, level == 3 ? 0.7 : 2.0) << level;
        EXPECT_LT(f.lower_lip.y - rest.lower_lip.y, level == 3 ? -1.0 : -4.0) << level;
    }
}

TEST_F(Expressions, DisgustRaisesTheUpperLip) {
    const Features rest = features(FaceState{});
    for (int level : {3, 10}) {
        const Features f = at_level(Expression::Disgust, level);
        EXPECT_GT(f.upper_lip.y - rest.upper_lip.y, level == 3 ? 0.5 : 1.5) << level;
    }
}

}  // namespace
}  // namespace yuz::test
