// The default head's eyebrows, eyelashes and scalp hair: grown where they belong, shaped like brows
// and lashes, carried by the skin through blinks and brow raises without stretching, and never
// through the eyes.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

#include "face/groom.h"
#include "face/head_loader.h"
#include "face/mesh_normals.h"
#include "face/pose.h"

namespace yuz {
namespace {

const std::filesystem::path kDefault =
    std::filesystem::path(YUZ_SOURCE_DIR) / "data" / "heads" / "default";

const Head& default_head() {
    static const Head head = load_head(kDefault);
    return head;
}

const PosedCurves& curves_of(const PosedHead& posed, const std::string& part) {
    for (const PosedCurves& c : posed.curves)
        if (c.part == part) return c;
    throw std::runtime_error("no hair " + part);
}

glm::vec3 point(const PosedCurves& c, std::size_t strand, std::size_t k) {
    return glm::vec3(c.points[strand * c.points_per_strand + k]);
}

const Eye& eye_on_side_of(const Head& head, const glm::vec3& p) {
    return (p.x > 0) == (head.eyes[0].center.x > 0) ? head.eyes[0] : head.eyes[1];
}

std::size_t strands(const PosedCurves& c) {
    return c.points.size() / c.points_per_strand;
}

float strand_length(const PosedCurves& c, std::size_t s) {
    float l = 0;
    for (std::size_t k = 1; k < c.points_per_strand; ++k)
        l += glm::distance(point(c, s, k - 1), point(c, s, k));
    return l;
}

TEST(Hair, TheDefaultHeadGrowsBrowsAndLashesOnBothSides) {
    const PosedHead rest = pose(default_head(), FaceState{});
    const PosedCurves& brows = curves_of(rest, "eyebrows");
    const PosedCurves& lashes = curves_of(rest, "eyelashes");
    EXPECT_EQ(strands(brows), 1000u);
    EXPECT_EQ(strands(lashes), 2u * (150 + 45));
    int left = 0;
    for (std::size_t s = 0; s < strands(brows); ++s) left += point(brows, s, 0).x > 0;
    EXPECT_EQ(left, 500);
    // Brow hairs are 3.5-11 mm long (how close they lie to the skin: BrowHairsStayOnTheSkin...).
    for (std::size_t s = 0; s < strands(brows); ++s) {
        const float l = strand_length(brows, s);
        EXPECT_GT(l, 3.5f);
        EXPECT_LT(l, 11.0f);
    }
}

TEST(Hair, LashesLeaveTheLidMarginAwayFromTheEyeAndCurl) {
    const Head& head = default_head();
    const PosedHead rest = pose(head, FaceState{});
    const PosedCurves& lashes = curves_of(rest, "eyelashes");
    int upper_curling_up = 0, lower_curling_down = 0, upper = 0, lower = 0;
    for (std::size_t s = 0; s < strands(lashes); ++s) {
        const glm::vec3 root = point(lashes, s, 0), tip = point(lashes, s, 4);
        const Eye& eye = eye_on_side_of(head, root);
        // Rooted on the opening's edge: just outside the eyeball, in front of its centre.
        const float r = glm::distance(root, eye.center);
        EXPECT_GT(r, eye.eyeball_radius);
        EXPECT_LT(r, eye.eyeball_radius + 4.0f);
        EXPECT_GT(tip.z, root.z + 2.0f) << "lash " << s << " does not point forward";
        const bool is_upper = root.y > eye.center.y;
        (is_upper ? upper : lower) += 1;
        // Curl: the tip turns further up (down) than the lash's first segment heads.
        const glm::vec3 first = point(lashes, s, 1) - root;
        const glm::vec3 last = tip - point(lashes, s, 3);
        const float turn = glm::normalize(last).y - glm::normalize(first).y;
        if (is_upper && turn > 0.05f) ++upper_curling_up;
        if (!is_upper && turn < -0.05f) ++lower_curling_down;
    }
    EXPECT_GE(upper, 280);  // of 300: corner lashes may sit a hair below the centre's height
    EXPECT_GE(lower, 80);
    EXPECT_GT(upper_curling_up, upper * 9 / 10);
    EXPECT_GT(lower_curling_down, lower * 9 / 10);
}

TEST(Hair, ABlinkCarriesTheUpperLashesDownAndKeepsThemOutOfTheEye) {
    const Head& head = default_head();
    const PosedHead open = pose(head, FaceState{});
    FaceState closed_state;
    closed_state.blink_left = closed_state.blink_right = 1;
    const PosedHead closed = pose(head, closed_state);
    const PosedCurves& a = curves_of(open, "eyelashes");
    const PosedCurves& b = curves_of(closed, "eyelashes");
    ASSERT_EQ(a.points.size(), b.points.size());
    int carried = 0, upper = 0;
    for (std::size_t s = 0; s < strands(a); ++s) {
        const glm::vec3 root = point(a, s, 0);
        const Eye& eye = eye_on_side_of(head, root);
        // Same length closed as open (the skin's frame carries it rigidly).
        EXPECT_NEAR(strand_length(a, s), strand_length(b, s), 0.02f * strand_length(a, s));
        for (std::size_t k = 0; k < b.points_per_strand; ++k)
            EXPECT_GT(glm::distance(point(b, s, k), eye.center), eye.eyeball_radius)
                << "closed lash " << s << " point " << k << " inside the eyeball";
        if (root.y > eye.center.y + 3.0f) {
            ++upper;
            carried += point(b, s, 0).y < root.y - 3.0f;
        }
    }
    ASSERT_GT(upper, 100);
    EXPECT_GT(carried, upper * 9 / 10) << "upper lash roots did not come down with the lid";
}

TEST(Hair, RaisedBrowsTakeTheirHairsAlong) {
    const Head& head = default_head();
    const PosedHead rest = pose(head, FaceState{});
    FaceState raised;
    for (const Muscle& m : head.muscles)
        if (m.name.find("Frontalis") != std::string::npos) raised.muscles[m.name] = 1.0;
    const PosedHead up = pose(head, raised);
    const PosedCurves& a = curves_of(rest, "eyebrows");
    const PosedCurves& b = curves_of(up, "eyebrows");
    double rise = 0;
    for (std::size_t s = 0; s < strands(a); ++s) {
        rise += point(b, s, 0).y - point(a, s, 0).y;
        EXPECT_NEAR(strand_length(a, s), strand_length(b, s), 0.03f * strand_length(a, s));
    }
    EXPECT_GT(rise / static_cast<double>(strands(a)), 3.0) << "brows rose too little";
}

TEST(Hair, BrowHairsStayOnTheSkinTheyGrowFrom) {
    const Head& head = default_head();
    const PosedHead rest = pose(head, FaceState{});
    const PosedCurves& brows = curves_of(rest, "eyebrows");
    const auto region = head.material_index("eyebrow");
    ASSERT_TRUE(region);
    const std::vector<glm::vec3> normals = smooth_normals(head.skin.positions, head.skin.triangles);
    for (std::size_t s = 0; s < strands(brows); ++s) {
        const std::uint32_t t = head.hair[0].triangle[s];
        EXPECT_EQ(head.skin.triangle_material[t], *region);
        // No point sinks into the brow nor stands more than 2.5 mm off it (measured along the
        // root's normal: the brow ridge is smooth over a hair's length).
        const glm::uvec3& tri = head.skin.triangles[t];
        const glm::vec3 n = glm::normalize(normals[tri.x] + normals[tri.y] + normals[tri.z]);
        const glm::vec3 root = point(brows, s, 0);
        for (std::size_t k = 1; k < brows.points_per_strand; ++k) {
            const float h = glm::dot(point(brows, s, k) - root, n);
            EXPECT_GT(h, -0.6f) << "brow hair " << s << " dives into the skin";
            EXPECT_LT(h, 2.5f) << "brow hair " << s << " stands off the skin";
        }
    }
}

TEST(Hair, ScalpHairCoversTheCraniumAboveTheHairlineOnly) {
    const Head& head = default_head();
    const PosedHead rest = pose(head, FaceState{});
    const PosedCurves& scalp = curves_of(rest, "scalp_hair");
    ASSERT_EQ(strands(scalp), 60000u);
    const float eyes = head.eyes[0].center.y;
    int front = 0, back = 0, top = 0;
    for (std::size_t s = 0; s < strands(scalp); ++s) {
        const glm::vec3 root = point(scalp, s, 0);
        // Nothing on the face: in front of the eyes' plane only above the forehead's hairline.
        if (root.z > head.eyes[0].center.z) {
            EXPECT_GT(root.y, eyes + 55.0f) << "scalp hair " << s << " on the face";
        }
        front += root.z > 40.0f;
        back += root.z < -40.0f;
        top += root.y > eyes + 90.0f;
        // Cut short: no tip lies more than 15 mm from its root.
        EXPECT_LT(glm::distance(point(scalp, s, 3), root), 15.0f);
    }
    EXPECT_GT(front, 2000);
    EXPECT_GT(back, 10000);
    EXPECT_GT(top, 5000);
}

// A short cut is trimmed round the ears: no scalp strand lies on an ear or within 1.5 mm of
// it (the hairline arches over them; lower, strands combed down lay over the helix).
TEST(Hair, ScalpHairLeavesTheEarsBare) {
    const Head& head = default_head();
    const auto ear = head.material_index("ear");
    ASSERT_TRUE(ear.has_value());
    std::vector<bool> on_ear(head.skin.positions.size(), false);
    for (std::size_t t = 0; t < head.skin.triangles.size(); ++t)
        if (head.skin.triangle_material[t] == *ear)
            for (int k = 0; k < 3; ++k) on_ear[head.skin.triangles[t][k]] = true;
    std::vector<glm::vec3> ear_points;
    glm::vec3 lo(1e9f), hi(-1e9f);  // the ears' box, |x| for both sides
    for (std::size_t v = 0; v < on_ear.size(); ++v)
        if (on_ear[v]) {
            const glm::vec3& p = head.skin.positions[v];
            ear_points.push_back(p);
            const glm::vec3 a(std::abs(p.x), p.y, p.z);
            lo = glm::min(lo, a);
            hi = glm::max(hi, a);
        }
    ASSERT_FALSE(ear_points.empty());
    const PosedHead rest = pose(head, FaceState{});
    const PosedCurves& scalp = curves_of(rest, "scalp_hair");
    float nearest = 1e9f;
    int close = 0;
    for (std::size_t s = 0; s < strands(scalp); ++s)
        for (std::size_t k = 0; k < scalp.points_per_strand; ++k) {
            const glm::vec3 q = point(scalp, s, k);
            const glm::vec3 a(std::abs(q.x), q.y, q.z);
            if (glm::any(glm::lessThan(a, lo - 2.0f)) || glm::any(glm::greaterThan(a, hi + 2.0f)))
                continue;  // far from either ear
            float d = 1e9f;
            for (const glm::vec3& e : ear_points) d = std::min(d, glm::distance(q, e));
            nearest = std::min(nearest, d);
            close += d < 1.5f;
        }
    EXPECT_EQ(close, 0) << "scalp strand points within 1.5 mm of an ear; nearest " << nearest;
    std::printf("nearest scalp strand point to an ear: %.2f mm\n", nearest);
}

TEST(Hair, GrowingIsDeterministic) {
    const Head& head = default_head();
    const std::vector<HairBinding> again = grow_hair(head);
    ASSERT_EQ(again.size(), head.hair.size());
    for (std::size_t i = 0; i < again.size(); ++i) {
        EXPECT_EQ(again[i].triangle, head.hair[i].triangle);
        EXPECT_TRUE(again[i].local == head.hair[i].local);
    }
}

}  // namespace
}  // namespace yuz
