// What the default head's features look like from the front: the eye opening over the eyeball,
// its lower lid rounded, its outer corner a point on the eyeball and a caruncle mound in its
// inner one,
// each eyebrow one shape, the jaw level under the chin and a smooth neck.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <vector>

#include <toml++/toml.h>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <glm/vec2.hpp>

#include "heads/head_files.h"

namespace yuz::test {
namespace {

using Edge = std::pair<std::uint32_t, std::uint32_t>;

Edge key(std::uint32_t a, std::uint32_t b) {
    return {std::min(a, b), std::max(a, b)};
}

class DefaultFace : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        skin_ = new ObjSkin(read_obj_skin(default_head_dir() / "skin.obj"));
        const auto toml = toml::parse_file((default_head_dir() / "head.toml").string());
        for (const auto& e : *toml["eye"].as_array()) {
            const auto& c = *e.as_table()->get_as<toml::array>("center");
            const glm::dvec3 p{c[0].value<double>().value(), c[1].value<double>().value(),
                               c[2].value<double>().value()};
            if (p.x > 0) left_eye_ = p;
        }
    }
    static void TearDownTestSuite() { delete skin_; }

    // The left eye opening's edge: the skin's boundary edges on the face's left.
    static std::vector<Edge> left_opening() {
        std::map<Edge, int> count;
        for (const auto& t : skin_->triangles)
            for (int k = 0; k < 3; ++k) ++count[key(t[k], t[(k + 1) % 3])];
        std::vector<Edge> out;
        for (const auto& [e, n] : count)
            if (n == 1 && skin_->positions[e.first].x > 0) out.push_back(e);
        return out;
    }
    // Heights where the opening's edge crosses the vertical line at x.
    static std::vector<double> opening_heights_at(double x) {
        std::vector<double> ys;
        for (const auto& [a, b] : left_opening()) {
            const glm::dvec3 pa = skin_->positions[a], pb = skin_->positions[b];
            if ((pa.x - x) * (pb.x - x) > 0 || pa.x == pb.x) continue;
            ys.push_back(pa.y + (x - pa.x) / (pb.x - pa.x) * (pb.y - pa.y));
        }
        std::sort(ys.begin(), ys.end());
        return ys;
    }

    static ObjSkin* skin_;
    static glm::dvec3 left_eye_;
};
ObjSkin* DefaultFace::skin_ = nullptr;
glm::dvec3 DefaultFace::left_eye_{0.0};

// Seen from the front, the white shows as far towards the nose as away from it, so an eye
// turned 30 degrees towards the nose still shows its iris (its inner edge then lies about
// 10 mm medial of the pupil's axis at rest).
TEST_F(DefaultFace, TheEyeOpeningIsCentredOverTheEyeball) {
    double lo = 1e9, hi = -1e9;
    for (const auto& [a, b] : left_opening())
        for (auto v : {a, b}) {
            lo = std::min(lo, skin_->positions[v].x);
            hi = std::max(hi, skin_->positions[v].x);
        }
    const double medial = left_eye_.x - lo, lateral = hi - left_eye_.x;
    EXPECT_GT(medial, 9.0);
    EXPECT_GT(lateral, 9.0);
    EXPECT_LT(std::abs(medial - lateral), 3.0) << "medial " << medial << ", lateral " << lateral;
}

// Over the pupil the opening is 9-12 mm tall; the upper lid covers the top of the iris
// (radius about 5.9 mm) and the lower lid reaches about its bottom.
TEST_F(DefaultFace, TheEyeOpeningShowsTheIrisBetweenTheLids) {
    const auto ys = opening_heights_at(left_eye_.x);
    ASSERT_EQ(ys.size(), 2u);
    const double top = ys[1] - left_eye_.y, bottom = ys[0] - left_eye_.y;
    EXPECT_GT(top - bottom, 9.0);
    EXPECT_LT(top - bottom, 12.0);
    EXPECT_LT(top, 5.9 - 0.8) << "the upper lid should cover the top of the iris";
    EXPECT_GT(top, 5.9 - 2.5);
    EXPECT_LT(bottom, -5.9 + 1.0);
    EXPECT_GT(bottom, -5.9 - 1.5);
}

// The largest turn, in degrees, between neighbouring triangles within 3 mm of the middle of
// the upper (side > 0) or lower (side < 0) lid's edge.
double sharpest_turn_along_lid(const ObjSkin& skin, const std::vector<Edge>& opening,
                               const glm::dvec3& eye, int side) {
    std::vector<glm::dvec3> edge;
    for (const auto& [a, b] : opening)
        for (auto v : {a, b}) {
            const glm::dvec3 p = skin.positions[v];
            if (side * (p.y - eye.y) > 3 && std::abs(p.x - eye.x) < 6) edge.push_back(p);
        }
    EXPECT_GT(edge.size(), 10u);
    const auto near_edge = [&](const glm::dvec3& p) {
        for (const auto& q : edge)
            if (glm::length(p - q) < 3.0) return true;
        return false;
    };
    std::map<Edge, std::vector<glm::dvec3>> normals;
    for (const auto& t : skin.triangles) {
        const auto &a = skin.positions[t[0]], &b = skin.positions[t[1]], &c = skin.positions[t[2]];
        if (!near_edge(a) || !near_edge(b) || !near_edge(c)) continue;
        const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
        for (int k = 0; k < 3; ++k) normals[key(t[k], t[(k + 1) % 3])].push_back(n);
    }
    double worst = 0;
    std::size_t inner = 0;
    for (const auto& [e, ns] : normals) {
        if (ns.size() != 2) continue;
        ++inner;
        worst = std::max(worst, std::acos(std::clamp(glm::dot(ns[0], ns[1]), -1.0, 1.0)));
    }
    EXPECT_GT(inner, 50u);
    return worst * 180 / M_PI;
}

// The upper lid's highest point lies at or a little medial of the pupil's centre, as a real
// one's: a parabola fitted to the opening's upper edge within 5.5 mm of the pupil's axis peaks
// between 2 mm medial and 0.5 mm lateral of it (the canthi's tilt leaned the plain curve, its
// peak 2.2 mm lateral).
TEST_F(DefaultFace, TheUpperLidPeaksAtOrMedialOfThePupil) {
    // Least squares for y = a + b x + c x^2, x from the pupil's axis (+ lateral).
    double sx[5] = {}, sy[3] = {};
    std::set<std::uint32_t> seen;
    for (const auto& [a, b] : left_opening())
        for (auto v : {a, b}) {
            const glm::dvec3 p = skin_->positions[v] - left_eye_;
            if (p.y < 2 || std::abs(p.x) > 5.5 || !seen.insert(v).second) continue;
            double xk = 1;
            for (int k = 0; k < 5; ++k, xk *= p.x) {
                sx[k] += xk;
                if (k < 3) sy[k] += xk * p.y;
            }
        }
    ASSERT_GT(sx[0], 6);
    const glm::dmat3 m(sx[0], sx[1], sx[2], sx[1], sx[2], sx[3], sx[2], sx[3], sx[4]);
    const glm::dvec3 abc = glm::inverse(m) * glm::dvec3(sy[0], sy[1], sy[2]);
    ASSERT_LT(abc.z, 0) << "the upper edge should arch";
    const double peak = -abc.y / (2 * abc.z);
    EXPECT_LT(peak, 0.5) << "peak " << peak << " mm lateral of the pupil";
    EXPECT_GT(peak, -2.0) << "peak " << -peak << " mm medial of the pupil";
}

// The lids' margins are rounded: along the middle of the lower lid no two neighbouring
// triangles within 3 mm of the opening's edge turn more than 35 degrees from each other, of
// the upper lid more than 45 (each margin was one flat strip against the lid's skin, the
// lower folded 142 degrees, a sharp edge under the iris, the upper 98).
TEST_F(DefaultFace, TheLidMarginsAreRoundedNotFolded) {
    EXPECT_LT(sharpest_turn_along_lid(*skin_, left_opening(), left_eye_, -1), 35.0) << "lower";
    EXPECT_LT(sharpest_turn_along_lid(*skin_, left_opening(), left_eye_, +1), 45.0) << "upper";
}

// The outer corner lies against the eyeball's side, where the lids meet on it: seen from the
// front the white reaches the eyeball's outline there (over 11.9 mm lateral of the pupil's
// axis, within 13 mm of the eye's centre). It stopped 11.6 mm out, where a funnel of lid
// margin standing 3.4 mm off the eyeball filled the rest of the fissure as a pale wedge.
TEST_F(DefaultFace, TheOuterCornerLiesAgainstTheEyeballsSide) {
    glm::dvec3 corner(0.0);
    for (const auto& [a, b] : left_opening())
        for (auto v : {a, b})
            if (skin_->positions[v].x > corner.x) corner = skin_->positions[v];
    EXPECT_GT(corner.x - left_eye_.x, 11.9);
    EXPECT_LT(glm::length(corner - left_eye_), 13.0);
}

// The outer corner is a point, where the lids meet at an angle, not the rounded end of an
// ellipse: seen from the eye's centre, 6 degrees (of turn about the vertical) in from the
// corner the lids' edges lie less than 90 degrees apart as seen from the corner (it was 112;
// 2 degrees in, 141, a round end).
TEST_F(DefaultFace, TheOuterCornerIsAPoint) {
    const auto yaw_pitch = [&](const glm::dvec3& p) {
        const glm::dvec3 d = p - left_eye_;
        return glm::dvec2{std::atan2(d.x, d.z), std::atan2(d.y, std::hypot(d.x, d.z))} * 180.0 /
               M_PI;
    };
    std::vector<std::pair<glm::dvec2, glm::dvec2>> edges;
    glm::dvec2 corner{-1e9, 0};
    for (const auto& [a, b] : left_opening()) {
        edges.push_back({yaw_pitch(skin_->positions[a]), yaw_pitch(skin_->positions[b])});
        for (const auto& q : {edges.back().first, edges.back().second})
            if (q.x > corner.x) corner = q;
    }
    const double in = 6.0, yaw = corner.x - in;
    double upper = -1e9, lower = 1e9;
    for (const auto& [pa, pb] : edges) {
        if ((pa.x - yaw) * (pb.x - yaw) > 0 || pa.x == pb.x) continue;
        const double pitch = pa.y + (yaw - pa.x) / (pb.x - pa.x) * (pb.y - pa.y);
        upper = std::max(upper, pitch);
        lower = std::min(lower, pitch);
    }
    ASSERT_GT(upper, corner.y);
    ASSERT_LT(lower, corner.y);
    const double angle =
        (std::atan2(upper - corner.y, in) + std::atan2(corner.y - lower, in)) * 180 / M_PI;
    EXPECT_LT(angle, 90.0);
}

// The inner corner holds a caruncle: its own material, on each side, in the corner.
TEST_F(DefaultFace, TheInnerCornerHoldsACaruncle) {
    double inner_x = 1e9;
    for (const auto& [a, b] : left_opening())
        for (auto v : {a, b}) inner_x = std::min(inner_x, skin_->positions[v].x);
    int left = 0, right = 0;
    for (std::size_t t = 0; t < skin_->triangles.size(); ++t) {
        if (skin_->materials[t] != "caruncle") continue;
        const glm::dvec3 c =
            (skin_->positions[skin_->triangles[t][0]] + skin_->positions[skin_->triangles[t][1]] +
             skin_->positions[skin_->triangles[t][2]]) /
            3.0;
        (c.x > 0 ? left : right)++;
        // Between the white's medial end and the medial canthus, 8 mm beyond it; the inner
        // corner lies about 2 mm below the eye's centre.
        EXPECT_LT(std::abs(c.x), inner_x) << "caruncle on the white";
        EXPECT_LT(inner_x - std::abs(c.x), 9.0) << "caruncle away from the corner";
        EXPECT_LT(std::abs(c.y - left_eye_.y + 2.0), 4.0) << "caruncle away from the corner";
    }
    EXPECT_GT(left, 20);
    EXPECT_EQ(left, right);
}

// The canthi seen from the front: the medial one where the caruncle meets the lids' skin (its
// end nearest the nose), the lateral one where the lids meet on the eyeball.
struct Canthi {
    glm::dvec3 medial{1e9}, lateral{-1e9};
};

// The fissure is 28-32 mm wide from canthus to canthus (HEAD-NOTES; it was 27.4, which read
// as small, squinting eyes), and the outer canthus lies a little higher than the inner.
TEST_F(DefaultFace, TheFissureIsAsWideAsARealOnes) {
    Canthi c;
    for (const auto& [a, b] : left_opening())
        for (auto v : {a, b})
            if (skin_->positions[v].x > c.lateral.x) c.lateral = skin_->positions[v];
    for (std::size_t t = 0; t < skin_->triangles.size(); ++t) {
        if (skin_->materials[t] != "caruncle") continue;
        for (auto v : skin_->triangles[t]) {
            const glm::dvec3 p = skin_->positions[v];
            if (p.x > 0 && p.x < c.medial.x) c.medial = p;
        }
    }
    const double width = std::hypot(c.lateral.x - c.medial.x, c.lateral.y - c.medial.y);
    const auto figures = [&] {
        return ::testing::Message() << "medial canthus " << (left_eye_.x - c.medial.x)
                                    << " mm in from the eye's centre, lateral "
                                    << (c.lateral.x - left_eye_.x) << " out";
    };
    EXPECT_GT(width, 28.5) << figures();
    EXPECT_LT(width, 32.0) << figures();
    const double rise = c.lateral.y - c.medial.y;
    EXPECT_GT(rise, 1.0) << "the outer corner should lie higher than the inner";
    EXPECT_LT(rise, 3.5);
}

// The caruncle is a small pink mound, 3-4 mm across seen from the front from the inner canthus
// to the white (it spread about 7 mm, a pink wedge filling the inner third of the fissure).
TEST_F(DefaultFace, TheCaruncleIsSmall) {
    double lo = 1e9, hi = -1e9;
    for (std::size_t t = 0; t < skin_->triangles.size(); ++t) {
        if (skin_->materials[t] != "caruncle") continue;
        for (auto v : skin_->triangles[t]) {
            const glm::dvec3 p = skin_->positions[v];
            if (p.x <= 0) continue;
            lo = std::min(lo, p.x);
            hi = std::max(hi, p.x);
        }
    }
    ASSERT_LT(lo, hi);
    EXPECT_LT(hi - lo, 4.5) << "from " << left_eye_.x - lo << " to " << left_eye_.x - hi
                            << " mm in from the eye's centre";
    EXPECT_GT(hi - lo, 2.5);
}

// The caruncle's edge towards the white is a smooth curve, not a staircase: seen from the
// front, the edge between its triangles and the lid margin's skin beside the white, over the
// 4 mm about the caruncle's middle height, is less than 1.45 times as long as it is tall (1.3:
// it still zigzags a little where it crosses the strip's quads against their diagonals). (Cut
// by the quads as they stood, the pink edge was a staircase of 1-1.5 mm steps across the
// strip's rings, 1.7 times as long as tall.)
TEST_F(DefaultFace, TheCaruncleEndsInASmoothCurveTowardsTheWhite) {
    std::map<Edge, std::vector<std::size_t>> by_edge;
    double lo = 1e9, hi = -1e9, ylo = 1e9, yhi = -1e9;
    for (std::size_t t = 0; t < skin_->triangles.size(); ++t) {
        const auto& tr = skin_->triangles[t];
        if (skin_->positions[tr[0]].x <= 0) continue;
        for (int k = 0; k < 3; ++k) by_edge[key(tr[k], tr[(k + 1) % 3])].push_back(t);
        if (skin_->materials[t] != "caruncle") continue;
        for (auto v : tr) {
            const glm::dvec3& p = skin_->positions[v];
            lo = std::min(lo, p.x), hi = std::max(hi, p.x);
            ylo = std::min(ylo, p.y), yhi = std::max(yhi, p.y);
        }
    }
    const double mid_x = 0.5 * (lo + hi), mid_y = 0.5 * (ylo + yhi);
    double length = 0, top = -1e9, bottom = 1e9;
    for (const auto& [e, ts] : by_edge) {
        if (ts.size() != 2) continue;
        if ((skin_->materials[ts[0]] == "caruncle") == (skin_->materials[ts[1]] == "caruncle"))
            continue;
        const glm::dvec2 a(skin_->positions[e.first]), b(skin_->positions[e.second]);
        if (std::min(a.x, b.x) < mid_x || std::abs(a.y - mid_y) > 2 || std::abs(b.y - mid_y) > 2)
            continue;
        length += glm::length(a - b);
        top = std::max({top, a.y, b.y}), bottom = std::min({bottom, a.y, b.y});
    }
    ASSERT_GT(top - bottom, 3.0);
    if (std::getenv("YUZ_TEST_VERBOSE"))
        std::printf("caruncle's edge: %.2f mm long over %.2f mm of height\n", length, top - bottom);
    EXPECT_LT(length, 1.45 * (top - bottom));
}

// The caruncle is a small mound, not a hollow: across most of the edges between its
// triangles (on the left) the surface bends away from the outside, convex (the margin's strip
// across the inner corner's hollow made it a concave funnel, 40% of its edges convex).
TEST_F(DefaultFace, TheCaruncleIsAMound) {
    std::map<Edge, std::vector<std::size_t>> by_edge;
    for (std::size_t t = 0; t < skin_->triangles.size(); ++t) {
        const auto& tr = skin_->triangles[t];
        if (skin_->materials[t] != "caruncle" || skin_->positions[tr[0]].x < 0) continue;
        for (int k = 0; k < 3; ++k) by_edge[key(tr[k], tr[(k + 1) % 3])].push_back(t);
    }
    int convex = 0, concave = 0;
    for (const auto& [e, ts] : by_edge) {
        if (ts.size() != 2) continue;
        const auto& t1 = skin_->triangles[ts[0]];
        const auto& t2 = skin_->triangles[ts[1]];
        const auto& p = skin_->positions;
        const glm::dvec3 n1 = glm::normalize(glm::cross(p[t1[1]] - p[t1[0]], p[t1[2]] - p[t1[0]]));
        for (auto v : t2)
            if (v != e.first && v != e.second) {
                const double d = glm::dot(p[v] - p[e.first], n1);
                if (d < -1e-4) ++convex;
                if (d > 1e-4) ++concave;
            }
    }
    ASSERT_GT(convex + concave, 100);
    EXPECT_GT(convex, 1.4 * concave) << convex << " convex, " << concave << " concave";
}

// Each eyebrow is one shape (its triangles joined edge to edge), not a band with dots at its
// tail.
TEST_F(DefaultFace, EachEyebrowIsOneShape) {
    std::map<Edge, std::vector<std::size_t>> by_edge;
    std::vector<std::size_t> brow;
    for (std::size_t t = 0; t < skin_->triangles.size(); ++t) {
        if (skin_->materials[t] != "eyebrow") continue;
        brow.push_back(t);
        const auto& tr = skin_->triangles[t];
        for (int k = 0; k < 3; ++k) by_edge[key(tr[k], tr[(k + 1) % 3])].push_back(t);
    }
    ASSERT_GT(brow.size(), 100u);
    std::set<std::size_t> seen;
    int left = 0, right = 0;
    for (std::size_t seed : brow) {
        if (seen.count(seed)) continue;
        (skin_->positions[skin_->triangles[seed][0]].x > 0 ? left : right)++;
        std::vector<std::size_t> stack{seed};
        seen.insert(seed);
        while (!stack.empty()) {
            const auto& tr = skin_->triangles[stack.back()];
            stack.pop_back();
            for (int k = 0; k < 3; ++k)
                for (std::size_t u : by_edge[key(tr[k], tr[(k + 1) % 3])])
                    if (seen.insert(u).second) stack.push_back(u);
        }
    }
    EXPECT_EQ(left, 1);
    EXPECT_EQ(right, 1);
}

// Seen from the front the chin's underside is nearly level (a jaw line rising straight from
// the chin met the neck in a V). (The neck's width against the jaw's: front_view_test.cpp.)
TEST_F(DefaultFace, TheJawIsLevelUnderTheChin) {
    const auto lowest_front = [&](double ax) {
        double y = 1e9;
        for (const auto& p : skin_->positions)
            if (std::abs(std::abs(p.x) - ax) < 1.5 && p.z > 50) y = std::min(y, p.y);
        return y;
    };
    const double chin = lowest_front(0.75);
    EXPECT_LT(lowest_front(25) - chin, 3.0);
    // Across the chin's front the underside is level: no point hangs under its middle (the
    // midline reached 1.6 mm below the chin 8 mm beside it). Within 0.5 mm out to 12 mm from
    // the midline, 1 mm at 16: the under-chin's middle falls towards the throat for a
    // cervicomental angle of 105-120 degrees (profile_test.cpp), a shallow cushion between
    // the jaw's borders rather than a flat plate.
    for (double ax : {4.0, 8.0, 12.0, 16.0})
        EXPECT_LT(std::abs(lowest_front(ax) - chin), ax > 12.0 ? 1.0 : 0.5)
            << ax << " mm off the midline";
}

// The front of the neck is made of triangles no longer than 30 mm: there the rays that place
// the skin graze it, and its triangles were up to 65 mm long and a few wide, which showed as
// ripples down the neck.
TEST_F(DefaultFace, TheNeckHasNoLongThinTriangles) {
    double longest = 0;
    std::size_t count = 0;
    for (const auto& t : skin_->triangles) {
        const glm::dvec3 a = skin_->positions[t[0]], b = skin_->positions[t[1]],
                         c = skin_->positions[t[2]];
        const glm::dvec3 centre = (a + b + c) / 3.0;
        if (centre.z < 0 || centre.y > -130 || std::abs(centre.x) > 30) continue;
        ++count;
        longest = std::max({longest, glm::length(b - a), glm::length(c - b), glm::length(a - c)});
    }
    ASSERT_GT(count, 100u);
    EXPECT_LT(longest, 30.0);
}

}  // namespace
}  // namespace yuz::test
