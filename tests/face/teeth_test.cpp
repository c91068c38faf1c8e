// The teeth: 32 closed teeth, two rows of 16, mirror-symmetric; the lower row smaller and
// behind; detail 0 is the thesis's five-sided prism.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "face/mesh_checks.h"
#include "face/teeth.h"

namespace yuz {
namespace {

TeethRow tooth_of(const TeethRow& row, std::size_t i) {
    const std::uint32_t first = row.tooth_first_vertex[i];
    const std::uint32_t end = i + 1 < row.tooth_first_vertex.size()
                                  ? row.tooth_first_vertex[i + 1]
                                  : static_cast<std::uint32_t>(row.positions.size());
    TeethRow one;
    one.positions.assign(row.positions.begin() + first, row.positions.begin() + end);
    for (const auto& t : row.triangles)
        if (t.x >= first && t.x < end) one.triangles.push_back(t - glm::uvec3(first));
    return one;
}

class Teeth : public ::testing::TestWithParam<int> {};

TEST_P(Teeth, ThirtyTwoClosedTeethInMirroredRows) {
    TeethParams params;
    params.detail = GetParam();
    const TeethMeshes teeth = build_teeth(params);
    ASSERT_EQ(teeth.upper.tooth_first_vertex.size(), 16u);
    ASSERT_EQ(teeth.lower.tooth_first_vertex.size(), 16u);
    for (const TeethRow* row : {&teeth.upper, &teeth.lower}) {
        std::size_t triangles = 0;
        for (std::size_t i = 0; i < 16; ++i) {
            const TeethRow tooth = tooth_of(*row, i);
            triangles += tooth.triangles.size();
            EXPECT_TRUE(test::closed_and_consistent(tooth.triangles)) << i;
            EXPECT_GT(test::signed_volume(tooth.positions, tooth.triangles), 0) << i;
        }
        EXPECT_EQ(triangles, row->triangles.size());  // no triangle spans two teeth
        // Symmetric across the sagittal plane x = 0.
        for (const auto& p : row->positions) {
            bool found = false;
            for (const auto& q : row->positions)
                found = found || glm::length(q - glm::vec3(-p.x, p.y, p.z)) < 1e-4f;
            ASSERT_TRUE(found) << p.x << " " << p.y << " " << p.z;
        }
    }
    // Upper crowns rise from the cutting edge; lower ones hang below it, smaller and behind.
    glm::vec3 upper_min(1e9f), upper_max(-1e9f), lower_min(1e9f), lower_max(-1e9f);
    for (const auto& p : teeth.upper.positions)
        upper_min = glm::min(upper_min, p), upper_max = glm::max(upper_max, p);
    for (const auto& p : teeth.lower.positions)
        lower_min = glm::min(lower_min, p), lower_max = glm::max(lower_max, p);
    EXPECT_NEAR(upper_min.y, 0.0f, 1e-4);
    EXPECT_LT(lower_max.y, 0.0f);
    EXPECT_LT(lower_max.z, upper_max.z);
    EXPECT_LT(lower_max.x - lower_min.x, upper_max.x - upper_min.x);
    // The upper incisors' front is at the incisor point (their inner corners, turned with the
    // arch, stand a little further forward).
    EXPECT_NEAR(upper_max.z, 0.0f, 1.5f);
}

INSTANTIATE_TEST_SUITE_P(Details, Teeth, ::testing::Values(0, 1, 3));

// What a viewer reads as teeth, on the default tessellation in millimetres: upper central
// incisors broad with a flat cutting edge, laterals smaller, canines pointed, lower incisors
// narrow and flat-edged, all set along the arch without meeting each other.
struct Box {
    glm::vec3 lo{1e9f}, hi{-1e9f};
};
Box box_of(const TeethRow& tooth) {
    Box b;
    for (const auto& p : tooth.positions) b.lo = glm::min(b.lo, p), b.hi = glm::max(b.hi, p);
    return b;
}

// A placed tooth's mesiodistal direction: the main horizontal axis of its crown's last 3 mm
// towards the edge (there a crown is far wider than it is thick).
glm::vec3 across_of(const TeethRow& tooth, bool upper) {
    const Box b = box_of(tooth);
    glm::dvec2 mean(0.0);
    std::vector<glm::dvec2> q;
    for (const auto& p : tooth.positions)
        if (upper ? p.y < b.lo.y + 3 : p.y > b.hi.y - 3) q.emplace_back(p.x, p.z);
    for (const auto& v : q) mean += v / static_cast<double>(q.size());
    double xx = 0, xz = 0, zz = 0;
    for (const auto& v : q) {
        const glm::dvec2 d = v - mean;
        xx += d.x * d.x, xz += d.x * d.y, zz += d.y * d.y;
    }
    const double angle = 0.5 * std::atan2(2 * xz, xx - zz);
    return {static_cast<float>(std::cos(angle)), 0.0f, static_cast<float>(std::sin(angle))};
}

// The lowest (upper row) or highest (lower row) point of the tooth's edge in each of `bins`
// strips across the middle `share` of its width (along across_of), measured from the edge's
// extreme, mesial strip first for teeth left of the midline.
std::vector<float> edge_profile(const TeethRow& tooth, bool upper, int bins, float share) {
    const Box b = box_of(tooth);
    const glm::vec3 d = across_of(tooth, upper);
    float lo = 1e9f, hi = -1e9f;
    for (const auto& p : tooth.positions)
        lo = std::min(lo, glm::dot(p, d)), hi = std::max(hi, glm::dot(p, d));
    const float mid = 0.5f * (lo + hi), half = 0.5f * share * (hi - lo);
    std::vector<float> edge(static_cast<std::size_t>(bins), 1e9f);
    // Points along every triangle's edges, so that a strip between two vertices is measured.
    for (const auto& t : tooth.triangles) {
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 a = tooth.positions[t[k]], c = tooth.positions[t[(k + 1) % 3]];
            for (int i = 0; i < 8; ++i) {
                const glm::vec3 p = a + (c - a) * (i / 8.0f);
                const float f = (glm::dot(p, d) - (mid - half)) / (2 * half);
                if (f < 0 || f >= 1) continue;
                auto& e = edge[static_cast<std::size_t>(f * bins)];
                e = std::min(e, upper ? p.y - b.lo.y : b.hi.y - p.y);
            }
        }
    }
    return edge;
}

TEST(TeethShape, UpperCentralIncisorsHaveAFlatThinCuttingEdge) {
    const TeethMeshes teeth = build_teeth(TeethParams{});
    const TeethRow central = tooth_of(teeth.upper, 0);
    // The central incisor sits beside the midline; its edge is level across 80% of its width.
    const std::vector<float> edge = edge_profile(central, true, 12, 0.8f);
    for (std::size_t i = 0; i < edge.size(); ++i) EXPECT_LT(edge[i], 1.0f) << "strip " << i;
    // A blade, not a bead: within 0.5 mm of the edge it is at most 1.6 mm thick front to back
    // and over 6 mm wide.
    const Box b = box_of(central);
    const glm::vec3 d = across_of(central, true), n(-d.z, 0.0f, d.x);
    const glm::vec3 c = 0.5f * (b.lo + b.hi);
    float wide = 0, thick_lo = 1e9f, thick_hi = -1e9f;
    for (const auto& p : central.positions) {
        if (p.y > b.lo.y + 0.5f) continue;
        wide = std::max(wide, 2 * std::abs(glm::dot(p - c, d)));
        if (std::abs(glm::dot(p - c, d)) > 1.5f) continue;
        thick_lo = std::min(thick_lo, glm::dot(p, n)),
        thick_hi = std::max(thick_hi, glm::dot(p, n));
    }
    EXPECT_LT(thick_hi - thick_lo, 1.6f);
    EXPECT_GT(wide, 6.0f);
    // Its front is at the incisor point; the crown leans back to its neck.
    EXPECT_NEAR(b.hi.z, 0.0f, 0.6f);
    EXPECT_GT(b.hi.y - b.lo.y, 10.0f);
}

TEST(TeethShape, LateralsAreSmallerAndCaninesPointed) {
    const TeethMeshes teeth = build_teeth(TeethParams{});
    const Box central = box_of(tooth_of(teeth.upper, 0));
    const Box lateral = box_of(tooth_of(teeth.upper, 1));
    EXPECT_LT(lateral.hi.y - lateral.lo.y, central.hi.y - central.lo.y);
    EXPECT_LT(glm::length(lateral.hi - lateral.lo), glm::length(central.hi - central.lo) - 1.0f);
    // The lateral's edge is a little above the central's (the smile line), and still flat.
    EXPECT_GT(lateral.lo.y, central.lo.y + 0.3f);
    for (float e : edge_profile(tooth_of(teeth.upper, 1), true, 8, 0.7f)) EXPECT_LT(e, 1.0f);
    // A canine comes to a cusp: its sides stand well above its tip.
    const std::vector<float> canine = edge_profile(tooth_of(teeth.upper, 2), true, 8, 0.9f);
    EXPECT_GT(canine.front(), 1.2f);
    EXPECT_GT(canine.back(), 1.5f);
    EXPECT_LT(*std::min_element(canine.begin(), canine.end()), 0.3f);
    // Cusp tip to cusp tip the arch is about 35 mm wide (HEAD-NOTES: 35 mm at the canines).
    glm::vec3 tip(0.0f, 1e9f, 0.0f);
    for (const auto& p : tooth_of(teeth.upper, 2).positions)
        if (p.y < tip.y) tip = p;
    EXPECT_NEAR(2 * tip.x, 34.0f, 3.0f);
}

TEST(TeethShape, LowerIncisorsAreNarrowAndFlatEdged) {
    const TeethMeshes teeth = build_teeth(TeethParams{});
    const Box upper = box_of(tooth_of(teeth.upper, 0));
    const Box lower = box_of(tooth_of(teeth.lower, 0));
    EXPECT_LT(lower.hi.x - lower.lo.x, 0.75f * (upper.hi.x - upper.lo.x));
    for (float e : edge_profile(tooth_of(teeth.lower, 0), false, 8, 0.8f)) EXPECT_LT(e, 1.0f);
}

// Whether p is inside a closed mesh: crossings of a ray from p, counted by parity.
bool inside(const TeethRow& mesh, const glm::vec3& p) {
    const glm::dvec3 o(p), d = glm::normalize(glm::dvec3(0.31, 0.53, 0.79));
    int crossings = 0;
    for (const auto& t : mesh.triangles) {
        const glm::dvec3 a(mesh.positions[t.x]), b(mesh.positions[t.y]), c(mesh.positions[t.z]);
        const glm::dvec3 e1 = b - a, e2 = c - a, q = glm::cross(d, e2);
        const double det = glm::dot(e1, q);
        if (std::abs(det) < 1e-12) continue;
        const glm::dvec3 s = o - a;
        const double u = glm::dot(s, q) / det;
        const glm::dvec3 r = glm::cross(s, e1);
        const double v = glm::dot(d, r) / det;
        if (u < 0 || v < 0 || u + v > 1) continue;
        if (glm::dot(e2, r) / det > 0) ++crossings;
    }
    return crossings % 2 == 1;
}

// How many vertices of `a` lie inside `b`.
int vertices_inside(const TeethRow& a, const TeethRow& b) {
    int n = 0;
    for (const auto& p : a.positions) n += inside(b, p) ? 1 : 0;
    return n;
}

TEST(TeethShape, NoToothMeetsItsNeighbourOrTheOtherRow) {
    TeethParams params;
    params.lower_offset = {0.0f, 2.0f, -2.5f};  // closed jaw, 2 mm overbite (the default head's)
    const TeethMeshes teeth = build_teeth(params);
    for (const TeethRow* row : {&teeth.upper, &teeth.lower}) {
        // Teeth 0-7 are the left half from the midline out, 8-15 their mirror images.
        for (std::size_t i = 0; i < 16; ++i) {
            const std::size_t next = i == 0 ? 8 : i == 7 || i == 15 ? 16 : i + 1;
            if (next == 16) continue;
            const TeethRow a = tooth_of(*row, i), b = tooth_of(*row, next);
            EXPECT_EQ(vertices_inside(a, b) + vertices_inside(b, a), 0) << i << " and " << next;
        }
    }
    for (std::size_t i : {0u, 1u, 2u, 3u, 5u}) {
        const TeethRow upper = tooth_of(teeth.upper, i);
        for (std::size_t j = 0; j < 8; ++j)
            EXPECT_EQ(vertices_inside(tooth_of(teeth.lower, j), upper), 0) << i << " " << j;
    }
}

// The narrowest gap between two neighbouring crowns (vertex to vertex, at detail 4, where
// vertices lie under 0.4 mm apart) within `band` mm of the upper row's edge level.
float gap_near_edge(const TeethRow& a, const TeethRow& b, float edge_y, float band) {
    float best = 1e9f;
    for (const auto& p : a.positions) {
        if (p.y > edge_y + band) continue;
        for (const auto& q : b.positions)
            if (q.y <= edge_y + band) best = std::min(best, glm::length(p - q));
    }
    return best;
}

// Neighbouring front teeth touch at their contact areas, in the half of the crown by the
// edge, as a real row does: from in front the dark of the mouth shows only in the small
// notches between the edges' rounded corners, not as a slot between every pair (gaps of
// 0.8 mm between the centrals read as a diastema and spaced pegs in every open posture).
TEST(TeethShape, FrontTeethTouchTheirNeighboursNearTheEdge) {
    TeethParams params;
    params.detail = 4;
    const TeethMeshes teeth = build_teeth(params);
    const float edge = box_of(tooth_of(teeth.upper, 0)).lo.y;
    // The centrals across the midline (0 and 8) and each central and its lateral. (Between
    // lateral and canine, where the arch turns and the canine's mesial ridge rises, 0.4-0.5 mm
    // stays open: a canine wide enough to close it meets the first premolar.)
    const std::pair<std::size_t, std::size_t> pairs[] = {{0, 8}, {0, 1}};
    for (auto [i, j] : pairs) {
        const float g = gap_near_edge(tooth_of(teeth.upper, i), tooth_of(teeth.upper, j),
                                      edge, 5.0f);
        EXPECT_LT(g, 0.3f) << "upper " << i << " and " << j;
    }
    const float lower_edge = box_of(tooth_of(teeth.lower, 0)).hi.y;
    for (auto [i, j] : pairs) {
        const TeethRow a = tooth_of(teeth.lower, i), b = tooth_of(teeth.lower, j);
        // The lower row the other way up: mirror y so the edge is the lowest point.
        TeethRow fa = a, fb = b;
        for (auto& p : fa.positions) p.y = 2 * lower_edge - p.y;
        for (auto& p : fb.positions) p.y = 2 * lower_edge - p.y;
        EXPECT_LT(gap_near_edge(fa, fb, lower_edge, 5.0f), 0.3f) << "lower " << i << " and " << j;
    }
}

TEST(TeethShape, TeethFollowTheArchOutwardFromTheMidline) {
    const TeethParams params;
    const TeethMeshes teeth = build_teeth(params);
    for (const TeethRow* row : {&teeth.upper, &teeth.lower}) {
        glm::vec3 prev(0.0f, 0.0f, 1.0f);
        for (std::size_t i = 0; i < 8; ++i) {
            const Box b = box_of(tooth_of(*row, i));
            const glm::vec3 c = 0.5f * (b.lo + b.hi);
            // Each further from the midline or further back than the one before, none in front
            // of the incisors or beyond the arch's width.
            EXPECT_GT(c.x, 0.0f) << i;
            EXPECT_LT(c.z, prev.z) << i;
            EXPECT_GE(c.x, prev.x - 0.5f) << i;
            EXPECT_LT(b.hi.z, params.incisor_point.z + 0.6f) << i;
            EXPECT_LT(b.hi.x, params.arch_width / 2 + 7.0f) << i;
            EXPECT_GT(c.z, params.incisor_point.z - params.arch_depth - 12.0f) << i;
            prev = c;
        }
    }
}

TEST(Tooth, DetailZeroIsAFiveSidedPrism) {
    const TeethRow prism = build_tooth(8.5f, 10.5f, 7.0f, 0, 0);
    EXPECT_EQ(prism.positions.size(), 10u);  // a pentagon front and back
    EXPECT_EQ(prism.triangles.size(), 16u);  // 3 + 3 for the pentagons, 2 per side for 5 sides
    // Finer levels are finer.
    EXPECT_GT(build_tooth(8.5f, 10.5f, 7.0f, 0, 2).triangles.size(),
              build_tooth(8.5f, 10.5f, 7.0f, 0, 1).triangles.size());
}

TEST(TeethShape, EachRowHasAClosedGumOverItsNecks) {
    const TeethParams params;
    const TeethMeshes teeth = build_teeth(params);
    for (const auto& [row, gum, upper] : {std::tuple{&teeth.upper, &teeth.upper_gum, true},
                                          std::tuple{&teeth.lower, &teeth.lower_gum, false}}) {
        ASSERT_FALSE(gum->triangles.empty());
        EXPECT_TRUE(test::closed_and_consistent(gum->triangles));
        EXPECT_GT(test::signed_volume(gum->positions, gum->triangles), 0);
        for (const auto& p : gum->positions) {
            bool found = false;
            for (const auto& q : gum->positions)
                found = found || glm::length(q - glm::vec3(-p.x, p.y, p.z)) < 1e-3f;
            ASSERT_TRUE(found) << "gum not symmetric at " << p.x << " " << p.y << " " << p.z;
        }
        // The gum leaves a central incisor's crown in view (its margin over 7 mm from the
        // edge) but comes over the neck: beside the tooth's middle it reaches below the neck.
        const Box tooth = box_of(tooth_of(*row, 0));
        const float edge = upper ? tooth.lo.y : tooth.hi.y, neck = upper ? tooth.hi.y : tooth.lo.y;
        float reach = upper ? 1e9f : -1e9f;
        for (const auto& p : gum->positions) {
            if (p.x < tooth.lo.x || p.x > tooth.hi.x) continue;
            reach = upper ? std::min(reach, p.y) : std::max(reach, p.y);
        }
        EXPECT_GT(std::abs(reach - edge), 4.0f) << (upper ? "upper" : "lower");
        EXPECT_GT(std::abs(neck - edge), std::abs(reach - edge) + 1.0f)
            << (upper ? "upper" : "lower");
    }
}

}  // namespace
}  // namespace yuz
