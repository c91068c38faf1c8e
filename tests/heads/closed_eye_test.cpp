// The default head's eyes closed (BLINK): the lids cover the inner corner as a real closed
// eye's do, the caruncle tucked in behind them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include "database/database.h"
#include "face/head_loader.h"
#include "face/pose.h"
#include "heads/default_head.h"
#include "heads/head_files.h"
#include "heads/skin_rays.h"

namespace yuz::test {
namespace {


// The default head's skin at rest and its face's vertices with both eyes closed to `level`.
struct ClosedEyes {
    ObjSkin obj;
    Head head;
    std::vector<glm::dvec3> shut;
};
ClosedEyes close_eyes(double level = 1.0, FaceState closed = {}) {
    ClosedEyes e{read_obj_skin(default_head_dir() / "skin.obj"), load_head(default_head_dir()), {}};
    closed.blink_left = closed.blink_right = level;
    e.shut = part_surface(pose(e.head, closed), "face").positions;
    return e;
}

// Seen straight from the front, every point where the caruncle shows in the open eye is
// covered by lid skin once the eyes close: no ray along -z over the caruncle's open extent
// (a 0.25 mm grid) meets the caruncle first. (The lids met only as far as 11 mm from the
// pupil's axis and the caruncle, 14-18 mm in, stayed outside them, a pale mound at each inner
// corner.)
TEST(ClosedEye, TheClosedLidsCoverTheCaruncle) {
    const ClosedEyes eyes = close_eyes();
    const ObjSkin& obj = eyes.obj;
    const std::vector<glm::dvec3>& shut = eyes.shut;
    ASSERT_EQ(shut.size(), obj.positions.size());

    for (int side : {+1, -1}) {
        // The caruncle's extent seen from the front at rest, and the skin near it.
        glm::dvec2 lo{1e9}, hi{-1e9};
        for (std::size_t t = 0; t < obj.triangles.size(); ++t) {
            if (obj.materials[t] != "caruncle") continue;
            for (auto v : obj.triangles[t]) {
                const glm::dvec3 p = obj.positions[v];
                if (side * p.x <= 0) continue;
                lo = glm::min(lo, glm::dvec2(p));
                hi = glm::max(hi, glm::dvec2(p));
            }
        }
        ASSERT_LT(lo.x, hi.x);
        std::vector<std::size_t> near;
        for (std::size_t t = 0; t < obj.triangles.size(); ++t) {
            const glm::dvec3 c = (shut[obj.triangles[t][0]] + shut[obj.triangles[t][1]] +
                                  shut[obj.triangles[t][2]]) /
                                 3.0;
            if (c.x > lo.x - 4 && c.x < hi.x + 4 && c.y > lo.y - 4 && c.y < hi.y + 4 && c.z > 0)
                near.push_back(t);
        }
        int rays = 0, on_caruncle = 0;
        glm::dvec2 example{0.0};
        for (double x = lo.x; x <= hi.x; x += 0.25)
            for (double y = lo.y; y <= hi.y; y += 0.25) {
                const auto hit =
                    nearest_hit_among(shut, obj.triangles, near, {x, y, 300.0}, {0.0, 0.0, -1.0});
                if (!hit) continue;
                ++rays;
                if (obj.materials[hit->triangle] == "caruncle") {
                    if (on_caruncle++ == 0) example = {x, y};
                }
            }
        EXPECT_GT(rays, 100) << "side " << side;
        EXPECT_EQ(on_caruncle, 0) << "side " << side << ": " << on_caruncle << " of " << rays
                                  << " rays meet the caruncle in front of the closed lids, e.g."
                                  << " at x " << example.x << ", y " << example.y;
    }
}

// The closest point of triangle abc to p (Ericson, Real-Time Collision Detection 5.1.5).
glm::dvec3 closest_on_triangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                               const glm::dvec3& c) {
    const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return a;
    const glm::dvec3 bp = p - b;
    const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
    const glm::dvec3 cp = p - c;
    const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
        return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
    const double denom = 1 / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

// The lids round one eye's opening, read from the skin's topology: the opening's rim (the
// margins' inner edges, the skin's boundary loop round the eye), each vertex's ring (edges
// from that rim), the rim vertex it was first reached from (its column across the lids) and
// whether it belongs to the upper lid (its column on the rim's upper half, above the chord
// between the canthi at rest).
struct LidRings {
    std::vector<int> ring;  // -1: not within `depth` rings of the rim
    std::vector<std::uint32_t> column;
    std::vector<bool> upper;
};

LidRings lid_rings(const ObjSkin& obj, const glm::dvec3& eye, int depth) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> count;
    std::vector<std::vector<std::uint32_t>> nb(obj.positions.size());
    for (const auto& t : obj.triangles)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = t[k], b = t[(k + 1) % 3];
            ++count[{std::min(a, b), std::max(a, b)}];
            nb[a].push_back(b);
            nb[b].push_back(a);
        }
    LidRings out{std::vector<int>(obj.positions.size(), -1),
                 std::vector<std::uint32_t>(obj.positions.size(), 0),
                 std::vector<bool>(obj.positions.size(), false)};
    std::vector<std::uint32_t> rim;
    for (const auto& [e, n] : count)
        for (auto v : {e.first, e.second})
            if (n == 1 && glm::length(obj.positions[v] - eye) < 22 && out.ring[v] != 0) {
                out.ring[v] = 0;
                rim.push_back(v);
            }
    if (rim.empty()) return out;
    const auto by_x = [&](auto a, auto b) { return obj.positions[a].x < obj.positions[b].x; };
    const glm::dvec3 p = obj.positions[*std::min_element(rim.begin(), rim.end(), by_x)];
    const glm::dvec3 q = obj.positions[*std::max_element(rim.begin(), rim.end(), by_x)];
    std::vector<std::uint32_t> layer;
    for (auto v : rim) {
        const glm::dvec3 r = obj.positions[v];
        out.upper[v] = r.y > p.y + (q.y - p.y) * (r.x - p.x) / (q.x - p.x);
        out.column[v] = v;
        layer.push_back(v);
    }
    // Ring by ring; a vertex next to several of the ring before takes the lowest-numbered of
    // their columns, so the labels do not depend on the order of the triangles in the file
    // (which groups them by material: taken from whichever neighbour came first, they moved at
    // the inner corner when only the caruncle's material changed).
    for (int ring = 1; ring <= depth && !layer.empty(); ++ring) {
        std::vector<std::uint32_t> next;
        for (auto v : layer)
            for (auto w : nb[v]) {
                if (out.ring[w] >= 0 && out.ring[w] < ring) continue;
                if (out.ring[w] < 0) {
                    out.ring[w] = ring;
                    next.push_back(w);
                } else if (out.column[v] >= out.column[w]) {
                    continue;
                }
                out.upper[w] = out.upper[v];
                out.column[w] = out.column[v];
            }
        layer = std::move(next);
    }
    return out;
}

// The seam between the lids of one eye as posed in `eyes`, column by column of the upper lid
// (keyed by its rim vertex's x): the deepest point of the upper lid (its margin's strip, from
// its inner edge against the eye to its outer edge, and the lid's skin beyond, as far as it
// moves in a blink) below the lower lid's surface (signed: positive in front of it, negative
// inside), and its nearest point to it.
struct SeamColumn {
    double deepest = 1e300, nearest = 1e300;
    glm::dvec3 at{0.0};  // the deepest point's place at rest
};
std::map<double, SeamColumn> seam(const ClosedEyes& eyes, const Eye& eye) {
    const ObjSkin& obj = eyes.obj;
    const std::vector<glm::dvec3>& shut = eyes.shut;
    // The lid's skin that moves in a blink lies within kLid rings of the rim.
    constexpr int kLid = 12;
    const LidRings lids = lid_rings(obj, glm::dvec3(eye.center), kLid);
    std::vector<std::size_t> lower;
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;  // the lower lid's, counted
    for (std::size_t t = 0; t < obj.triangles.size(); ++t) {
        bool in = true;
        for (auto v : obj.triangles[t]) in = in && lids.ring[v] >= 0 && !lids.upper[v];
        if (!in) continue;
        lower.push_back(t);
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = obj.triangles[t][k], b = obj.triangles[t][(k + 1) % 3];
            ++edges[{std::min(a, b), std::max(a, b)}];
        }
    }
    // Signed distance to the lower lid: negative where the point lies behind its skin. A
    // point whose nearest point of the lower lid is on that lid's border (its rim against the
    // eye, or at the inner corner where the two lids' margins are one strip) is not inside it:
    // there the skin's side says nothing (at rest, the caruncle's mound, convex, has the upper
    // half of it "behind" the lower half's faces by up to 3 mm).
    const auto to_lower = [&](const glm::dvec3& p) {
        double best = 1e300;
        glm::dvec3 normal{0.0}, at{0.0};
        bool on_border = false;
        for (std::size_t t : lower) {
            const auto& tr = obj.triangles[t];
            const glm::dvec3 c = closest_on_triangle(p, shut[tr[0]], shut[tr[1]], shut[tr[2]]);
            const glm::dvec3 n =
                glm::normalize(glm::cross(shut[tr[1]] - shut[tr[0]], shut[tr[2]] - shut[tr[0]]));
            const double d = glm::length(p - c);
            bool border = false;
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t a = tr[k], b = tr[(k + 1) % 3];
                if (edges[{std::min(a, b), std::max(a, b)}] != 1) continue;
                const glm::dvec3 e = shut[b] - shut[a];
                const double s = std::clamp(glm::dot(c - shut[a], e) / glm::dot(e, e), 0.0, 1.0);
                border = border || glm::length(shut[a] + s * e - c) < 1e-6;
            }
            if (d < best - 1e-6) {
                best = d, normal = n, at = c, on_border = border;
            } else if (d < best + 1e-6) {
                normal += n;  // on an edge or corner: the faces' mean side
                on_border = on_border || border;
            }
        }
        return glm::dot(p - at, normal) < 0 && !on_border ? -best : best;
    };
    // The rim's lateral end, as a distance from the midline: the outer canthus, where the two
    // margins are one, is no seam. (The inner canthus is: there the margins widen into the
    // caruncle's hollow, and the closed upper one must land on the lower there too.)
    double lateral = 0;
    for (std::size_t v = 0; v < obj.positions.size(); ++v)
        if (lids.ring[v] == 0) lateral = std::max(lateral, std::abs(obj.positions[v].x));
    std::map<double, SeamColumn> out;
    for (std::size_t v = 0; v < obj.positions.size(); ++v) {
        if (lids.ring[v] < 0 || !lids.upper[v]) continue;
        const double col = obj.positions[lids.column[v]].x;
        if (std::abs(col) > lateral - 1.0) continue;
        const double d = to_lower(shut[v]);
        SeamColumn& c = out[col];
        if (d < c.deepest) c.deepest = d, c.at = obj.positions[v];
        c.nearest = std::min(c.nearest, std::abs(d));
    }
    return out;
}

// Closed, the upper lid lands on the lower lid along the whole seam, inner corner included:
// every point of it that moves in a blink (its margin's strip and the skin beyond) lies in
// front of the lower lid's surface, never behind it, and in every column of it one point
// touches it (over most of the seam the margin's; at the inner corner, where the strip widens
// into the caruncle and is tucked in behind the closed lids with it, the lid's skin). (The
// upper margin's medial third dipped up to 1 mm into the lower lid, and the light scattered
// under the lower lid's skin showed through it as a thin orange fringe along the closed seam's
// inner third; then, in the last 4 mm at the inner corner, the strip and the skin over it
// still sank 0.7-1.6 mm into it, a short orange-red line at each inner corner.)
void expect_the_upper_margin_lands_on_the_lower_lid(const ClosedEyes& eyes) {
    ASSERT_EQ(eyes.shut.size(), eyes.obj.positions.size());
    for (const Eye& eye : eyes.head.eyes) {
        const auto columns = seam(eyes, eye);
        ASSERT_GT(columns.size(), 25u);
        for (const auto& [col, d] : columns) {
            if (std::getenv("YUZ_TEST_VERBOSE"))
                std::printf("x %6.2f: deepest %+.3f nearest %.3f (ring point %.2f %.2f %.2f)\n",
                            col, d.deepest, d.nearest, d.at.x, d.at.y, d.at.z);
            EXPECT_GT(d.deepest, -0.1) << "at x " << col << " the closed upper lid lies "
                                       << -d.deepest << " mm inside the lower lid (at "
                                       << d.at.x << ", " << d.at.y << ", " << d.at.z
                                       << " at rest)";
            EXPECT_LT(d.nearest, 0.3) << "at x " << col << " the closed upper lid stands "
                                      << d.nearest << " mm off the lower lid";
        }
    }
}

TEST(ClosedEye, TheUpperMarginLandsOnTheLowerLid) {
    expect_the_upper_margin_lands_on_the_lower_lid(close_eyes(1.0));
}

// In a smile too, which raises the lower lids: as the eye closes their raiser relaxes, so the
// upper lid still lands on the lower one. (Closed onto the raised lower lid, it ended up to
// 1.4 mm behind its margin, whose top showed between the lids as a thin pale line.)
TEST(ClosedEye, TheUpperMarginLandsOnTheLowerLidInASmile) {
    FaceState smile;
    add_pose(smile, pose_at_level(default_database().expression(Expression::Happiness), 10));
    expect_the_upper_margin_lands_on_the_lower_lid(close_eyes(1.0, smile));
}

// On its way down, at every level of a blink, the upper margin stays out of the lower lid, the
// inner corner's strip included (the lids move by levels of their turn, each point by its own
// share, and a point that lands only at the end may not pass through the lower lid before).
TEST(ClosedEye, TheUpperMarginNeverPassesIntoTheLowerLid) {
    for (int level = 1; level < 10; ++level) {
        const ClosedEyes eyes = close_eyes(level / 10.0);
        double deepest = 1e300;
        for (const Eye& eye : eyes.head.eyes)
            for (const auto& [col, d] : seam(eyes, eye)) {
                deepest = std::min(deepest, d.deepest);
                EXPECT_GT(d.deepest, -0.1)
                    << "at blink level " << level << "/10, at x " << col
                    << " the upper lid lies " << -d.deepest << " mm inside the lower lid";
            }
        if (std::getenv("YUZ_TEST_VERBOSE"))
            std::printf("level %d/10: deepest %+.3f\n", level, deepest);
    }
}

}  // namespace
}  // namespace yuz::test
