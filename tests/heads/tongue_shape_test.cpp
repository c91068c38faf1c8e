// The default head's tongue reads as a tongue, not as the thesis's stack of boxes: seen from
// above its tip is rounded (a half-ellipse, not a flat front as wide as the body) and it widens
// convexly from there to the back (no shoulders), its surface bends smoothly (no box edges),
// lying at rest and where d t n and l raise the tip, and at rest it is as thick as HEAD-NOTES'
// 15-20 mm and at least 40 mm wide (HEAD-NOTES: 45-50).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "database/database.h"
#include "face/head_loader.h"
#include "face/pose.h"
#include "heads/default_head.h"
#include "heads/head_files.h"
#include "script/letters.h"

namespace yuz::test {
namespace {

class TongueShapeOnDefaultHead : public ::testing::Test {
  protected:
    // The tongue, in the jaw's frame (mm), at rest and in d t n and l (`every_letter`: in
    // every letter's posture).
    static std::vector<std::pair<std::string, PosedMesh>> tongues(bool every_letter = false) {
        std::vector<std::pair<std::string, std::optional<VisualClass>>> postures{
            {"rest", std::nullopt}, {"d", VisualClass::DTN}, {"l", VisualClass::L}};
        if (every_letter) {
            postures.resize(1);
            for (int i = 0; i < kVisualClassCount; ++i) {
                const auto c = static_cast<VisualClass>(i);
                postures.emplace_back(visual_class_key(c), c);
            }
        }
        std::vector<std::pair<std::string, PosedMesh>> out;
        for (const auto& [name, c] : postures) {
            FaceState s;
            if (c) {
                add_pose(s, default_database().posture(*c));
                s.tongue = default_database().posture(*c).tongue;
            }
            for (PosedMesh& m : pose(default_head(), s).meshes)
                if (m.part == "tongue") out.emplace_back(name, std::move(m));
        }
        return out;
    }
};

// Where the plane `axis` = `at` cuts the mesh's edges.
std::vector<glm::dvec3> cut(const PosedMesh& m, int axis, double at) {
    std::vector<glm::dvec3> out;
    for (const auto& t : m.triangles)
        for (int k = 0; k < 3; ++k) {
            const glm::dvec3 a(m.positions[t[k]]), b(m.positions[t[(k + 1) % 3]]);
            if ((a[axis] - at) * (b[axis] - at) > 0 || a[axis] == b[axis]) continue;
            out.push_back(a + (b - a) * ((at - a[axis]) / (b[axis] - a[axis])));
        }
    return out;
}

// The tongue's front-back extent: its rearmost and frontmost z.
std::pair<double, double> z_extent(const PosedMesh& m) {
    double back = 1e9, tip = -1e9;
    for (const auto& p : m.positions)
        back = std::min(back, double(p.z)), tip = std::max(tip, double(p.z));
    return {back, tip};
}

// The x extent of the cut through the tongue square to the front-back axis at z.
std::pair<double, double> sides_at(const PosedMesh& m, double z) {
    double lo = 1e9, hi = -1e9;
    for (const glm::dvec3& p : cut(m, 2, z)) lo = std::min(lo, p.x), hi = std::max(hi, p.x);
    return {lo, hi};
}

// How wide the tongue is `behind` mm behind its tip (its frontmost point).
double width_behind_tip(const PosedMesh& m, double behind) {
    const auto [lo, hi] = sides_at(m, z_extent(m).second - behind);
    return hi - lo;
}

// The tongue's greatest thickness: the most, over its length, between the top and the bottom
// of the cut through it square to the front-back axis (every 0.5 mm from the back to the tip).
double thickest(const PosedMesh& m) {
    const auto [back, tip] = z_extent(m);
    double most = 0;
    for (double z = back + 0.05; z < tip; z += 0.5) {
        double lo = 1e9, hi = -1e9;
        for (const glm::dvec3& p : cut(m, 2, z)) lo = std::min(lo, p.y), hi = std::max(hi, p.y);
        if (hi > lo) most = std::max(most, hi - lo);
    }
    return most;
}

// How far the plan outline (seen from above, in the jaw's frame) falls inside its convex hull:
// the deepest dent, in mm, of either side's edge x(z) (0 for an outline that is convex). The
// sides are read every 0.25 mm from just in front of the open back to just behind the tip.
double deepest_dent_in_plan(const PosedMesh& m) {
    const auto [back, tip] = z_extent(m);
    double deepest = 0;
    for (const double side : {-1.0, 1.0}) {
        std::vector<glm::dvec2> edge;  // (z, outward x)
        for (double z = back + 0.05; z < tip - 0.05; z += 0.25) {
            const auto [lo, hi] = sides_at(m, z);
            edge.emplace_back(z, side > 0 ? hi : -lo);
        }
        // The hull over the edge (Andrew's monotone chain, the outer half), then each point's
        // distance below it.
        std::vector<glm::dvec2> hull;
        for (const glm::dvec2& p : edge) {
            while (hull.size() >= 2) {
                const glm::dvec2 a = hull[hull.size() - 2], b = hull.back();
                if ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x) < 0) break;
                hull.pop_back();
            }
            hull.push_back(p);
        }
        std::size_t k = 0;
        for (const glm::dvec2& p : edge) {
            while (k + 2 < hull.size() && hull[k + 1].x < p.x) ++k;
            const glm::dvec2 a = hull[k], b = hull[std::min(k + 1, hull.size() - 1)];
            const double s = b.x > a.x ? (p.x - a.x) / (b.x - a.x) : 0.0;
            deepest = std::max(deepest, a.y + s * (b.y - a.y) - p.y);
        }
    }
    return deepest;
}

// The sharpest fold of the surface: the largest angle between the faces either side of an
// edge, in degrees.
double sharpest_fold_degrees(const PosedMesh& m) {
    std::map<std::pair<unsigned, unsigned>, std::vector<glm::dvec3>> faces;
    for (const auto& t : m.triangles) {
        const glm::dvec3 a(m.positions[t.x]), b(m.positions[t.y]), c(m.positions[t.z]);
        const glm::dvec3 n = glm::cross(b - a, c - a);
        if (glm::length(n) < 1e-12) continue;
        for (int k = 0; k < 3; ++k) {
            const unsigned u = t[k], v = t[(k + 1) % 3];
            faces[{std::min(u, v), std::max(u, v)}].push_back(glm::normalize(n));
        }
    }
    double sharpest = 0;
    for (const auto& [edge, n] : faces)
        if (n.size() == 2)
            sharpest = std::max(
                sharpest, glm::degrees(std::acos(std::clamp(glm::dot(n[0], n[1]), -1.0, 1.0))));
    return sharpest;
}

// In plan the tip is a rounded arc: half a millimetre behind it the tongue is under 40% as
// wide as 10 mm behind it, 2 mm behind under 65% (a half-ellipse gives about 25% and 50%; the
// thesis's boxes, with their flat front, gave 94% and 95% at rest).
TEST_F(TongueShapeOnDefaultHead, TheTipIsRoundedInPlan) {
    for (const auto& [name, m] : tongues()) {
        const double at10 = width_behind_tip(m, 10.0);
        if (std::getenv("YUZ_TEST_VERBOSE"))
            std::printf("%s: %.1f mm wide 0.5 mm behind the tip, %.1f at 2 mm, %.1f at 10 mm\n",
                        name.c_str(), width_behind_tip(m, 0.5), width_behind_tip(m, 2.0), at10);
        ASSERT_GT(at10, 10.0) << name;
        EXPECT_LT(width_behind_tip(m, 0.5), 0.40 * at10) << name;
        EXPECT_LT(width_behind_tip(m, 2.0), 0.65 * at10) << name;
    }
}

// The surface is rounded, not faceted into boxes: no two neighbouring faces of the tongue
// meet at more than 35 degrees (the boxes' edges and flat front met at 90 and more), so its
// smooth normals shade it as one soft body.
TEST_F(TongueShapeOnDefaultHead, ItBendsSmoothlyWithNoBoxEdges) {
    for (const auto& [name, m] : tongues()) {
        const double fold = sharpest_fold_degrees(m);
        if (std::getenv("YUZ_TEST_VERBOSE"))
            std::printf("%s: sharpest fold %.1f degrees\n", name.c_str(), fold);
        EXPECT_LT(fold, 35.0) << name;
    }
}

// Seen from above the tongue widens smoothly and convexly from its rounded tip to its back, in
// every letter: no side of its outline dents more than 0.3 mm inside the outline's convex hull
// (the narrow front once met the 41 mm back in concave shoulders behind the canines, 1.6 mm
// deep at rest, 2.1 in d).
TEST_F(TongueShapeOnDefaultHead, ItWidensConvexlyFromTheTipToTheBack) {
    for (const auto& [name, m] : tongues(true)) {
        const double dent = deepest_dent_in_plan(m);
        if (std::getenv("YUZ_TEST_VERBOSE"))
            std::printf("%s: deepest dent of the plan outline %.2f mm\n", name.c_str(), dent);
        EXPECT_LT(dent, 0.3) << name;
    }
}

// At rest the tongue is as thick as a real one, 15-20 mm at its thickest (HEAD-NOTES); it was
// 8.5.
TEST_F(TongueShapeOnDefaultHead, AtRestItIsFifteenToTwentyMillimetresThick) {
    const auto rest = tongues().front();
    ASSERT_EQ(rest.first, "rest");
    const double thick = thickest(rest.second);
    if (std::getenv("YUZ_TEST_VERBOSE")) std::printf("rest: %.1f mm thick\n", thick);
    EXPECT_GE(thick, 15.0);
    EXPECT_LE(thick, 20.0);
}

// At rest the tongue is as wide as a person's (HEAD-NOTES: 45-50 mm): at least 40 mm across
// its widest part, and it fills the lower arch where an open mouth shows it, 27 mm or more
// across 20 mm behind its tip. It was 26.5 mm at its back and 23.4 20 mm behind its tip, a
// strip with the floor of the mouth showing either side of it (tongue_in_mouth_test.cpp keeps
// it inside the lower teeth).
TEST_F(TongueShapeOnDefaultHead, AtRestItIsAsWideAsAPersons) {
    const auto rest = tongues().front();
    ASSERT_EQ(rest.first, "rest");
    const auto [back, tip] = z_extent(rest.second);
    double widest = 0;
    for (double z = back + 0.05; z < tip; z += 0.5) {
        const auto [lo, hi] = sides_at(rest.second, z);
        widest = std::max(widest, hi - lo);
    }
    const double at20 = width_behind_tip(rest.second, 20.0);
    if (std::getenv("YUZ_TEST_VERBOSE"))
        std::printf("rest: %.1f mm wide at its widest, %.1f 20 mm behind the tip\n", widest, at20);
    EXPECT_GE(widest, 40.0);
    EXPECT_LE(widest, 50.0);
    EXPECT_GE(at20, 27.0);
}

}  // namespace
}  // namespace yuz::test
