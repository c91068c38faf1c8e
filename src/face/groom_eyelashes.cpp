// Eyelashes: strands rooted along the lid margins, which are the edges of the skin's eye
// openings (its only boundary loops). Each opening is split at its corners (the canthi) into
// an upper and a lower margin; lashes leave the margin away from the eye, curl up (upper) or
// down (lower), are longest a little outside the middle and fan out toward the temple.

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "face/groom.h"

namespace yuz {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr int kPoints = 5;

struct BoundaryEdge {
    std::uint32_t a, b, triangle;
    int opposite;  // 0..2: the triangle's corner that is not on the edge
};

// The skin's boundary edges, as the triangles see them (a -> b counter-clockwise).
std::vector<BoundaryEdge> boundary_edges(const SkinMesh& skin) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> count;
    for (const glm::uvec3& t : skin.triangles) {
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = t[k], b = t[(k + 1) % 3];
            ++count[{std::min(a, b), std::max(a, b)}];
        }
    }
    std::vector<BoundaryEdge> edges;
    for (std::size_t i = 0; i < skin.triangles.size(); ++i) {
        const glm::uvec3& t = skin.triangles[i];
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = t[k], b = t[(k + 1) % 3];
            if (count[{std::min(a, b), std::max(a, b)}] == 1)
                edges.push_back({a, b, static_cast<std::uint32_t>(i), (k + 2) % 3});
        }
    }
    return edges;
}

// Chains edges into closed loops.
std::vector<std::vector<BoundaryEdge>> loops_of(const std::vector<BoundaryEdge>& edges) {
    std::map<std::uint32_t, std::size_t> from;
    for (std::size_t i = 0; i < edges.size(); ++i) from[edges[i].a] = i;
    std::vector<bool> used(edges.size(), false);
    std::vector<std::vector<BoundaryEdge>> loops;
    for (std::size_t start = 0; start < edges.size(); ++start) {
        if (used[start]) continue;
        std::vector<BoundaryEdge> loop;
        std::size_t e = start;
        while (!used[e]) {
            used[e] = true;
            loop.push_back(edges[e]);
            auto next = from.find(edges[e].b);
            if (next == from.end()) break;
            e = next->second;
        }
        loops.push_back(std::move(loop));
    }
    return loops;
}

// One lid margin, from the inner corner to the outer: its edges and their lengths.
struct Margin {
    std::vector<BoundaryEdge> edges;
    std::vector<float> cumulative;  // arc length at the end of each edge
    bool reversed = false;          // the edges run b -> a along the margin
};

Margin margin_between(const std::vector<BoundaryEdge>& loop, std::size_t from, std::size_t to,
                      const SkinMesh& skin, bool reverse) {
    Margin m;
    const std::size_t n = loop.size();
    for (std::size_t i = from; i != to; i = (i + 1) % n) m.edges.push_back(loop[i]);
    if (reverse) std::reverse(m.edges.begin(), m.edges.end());
    m.reversed = reverse;
    float total = 0;
    for (const BoundaryEdge& e : m.edges) {
        total += glm::distance(skin.positions[e.a], skin.positions[e.b]);
        m.cumulative.push_back(total);
    }
    return m;
}

float mean_height(const Margin& m, const SkinMesh& skin) {
    float y = 0;
    for (const BoundaryEdge& e : m.edges) y += skin.positions[e.a].y;
    return m.edges.empty() ? 0 : y / static_cast<float>(m.edges.size());
}

struct LashShape {
    int count;
    float length;
    float curl;  // +1 curls up, -1 down
    float rise;  // how far the base leans up (+) or down (-) off the outward direction
};

void grow_margin(HairBinding& hair, const SkinMesh& skin, const Margin& margin, const Eye& eye,
                 const LashShape& shape, float radius, GroomRandom& random) {
    if (margin.edges.empty() || margin.cumulative.back() <= 0) return;
    const float sx = eye.side == Side::Left ? 1.0f : -1.0f;
    const glm::vec3 up(0, shape.curl, 0);
    for (int i = 0; i < shape.count; ++i) {
        const float s = (static_cast<float>(i) + 0.5f + random.between(-0.35f, 0.35f)) /
                        static_cast<float>(shape.count);
        // The edge this far along, and the point on it.
        const float at = s * margin.cumulative.back();
        const auto it = std::lower_bound(margin.cumulative.begin(), margin.cumulative.end(), at);
        const std::size_t e =
            std::min<std::size_t>(it - margin.cumulative.begin(), margin.edges.size() - 1);
        const BoundaryEdge& edge = margin.edges[e];
        const float start = e == 0 ? 0.0f : margin.cumulative[e - 1];
        const float len = margin.cumulative[e] - start;
        float t = len > 0 ? (at - start) / len : 0.5f;
        if (margin.reversed) t = 1 - t;  // t runs from the edge's a to its b
        // Rows: staggered a little into the lid, off the very edge.
        const float inset = 0.08f + 0.25f * static_cast<float>(i % 3) / 2.0f;
        const glm::uvec3& tri = skin.triangles[edge.triangle];
        glm::vec3 bary(0.0f);
        const int ka = (edge.opposite + 1) % 3, kb = (edge.opposite + 2) % 3;
        bary[ka] = (1 - t) * (1 - inset);
        bary[kb] = t * (1 - inset);
        bary[edge.opposite] = inset;
        const glm::vec3 root = bary.x * skin.positions[tri.x] + bary.y * skin.positions[tri.y] +
                               bary.z * skin.positions[tri.z];

        // Forward, off the eye, leaning up or down and fanning toward the temple near the
        // outer end (the eye looks down +z).
        const glm::vec3 out = glm::normalize(root - eye.center);
        const glm::vec3 base = glm::normalize(glm::vec3(0, 0, 1) + 0.5f * out +
                                              glm::vec3(sx * 0.5f * s * s, shape.rise, 0));
        const float length = shape.length * (0.55f + 0.45f * std::sin(kPi * (0.12f + 0.78f * s))) *
                             random.between(0.85f, 1.1f);
        const float curl = random.between(0.8f, 1.2f);
        std::vector<glm::vec3> points{root};
        std::vector<float> radii{radius};
        for (int p = 1; p < kPoints; ++p) {
            const float u = static_cast<float>(p) / (kPoints - 1);
            const glm::vec3 dir = glm::normalize(base + 1.1f * curl * u * u * up);
            points.push_back(points.back() + (length / (kPoints - 1)) * dir);
            radii.push_back(radius * (1.0f - 0.8f * u));
        }
        bind_strand(hair, skin, edge.triangle, bary, points, radii);
    }
}

}  // namespace

HairBinding grow_eyelashes(const Head& head, const EyelashGroom& groom) {
    const SkinMesh& skin = head.skin;
    HairBinding hair = new_binding(head, "eyelashes", groom.material, kPoints);

    const std::vector<std::vector<BoundaryEdge>> loops = loops_of(boundary_edges(skin));
    for (const Eye& eye : head.eyes) {
        // The opening around this eye: the loop whose centre lies nearest the eye's axis.
        const std::vector<BoundaryEdge>* best = nullptr;
        float best_distance = INFINITY;
        for (const auto& loop : loops) {
            glm::vec3 c(0.0f);
            for (const BoundaryEdge& e : loop) c += skin.positions[e.a];
            c /= static_cast<float>(loop.size());
            const float d = glm::length(glm::vec2(c.x - eye.center.x, c.y - eye.center.y));
            if (d < best_distance) {
                best_distance = d;
                best = &loop;
            }
        }
        if (!best || best_distance > 2 * eye.eyeball_radius) continue;
        const auto& loop = *best;
        // The corners: the nasal and temporal extremes of the opening.
        std::size_t inner = 0, outer = 0;
        for (std::size_t i = 0; i < loop.size(); ++i) {
            const float x = std::abs(skin.positions[loop[i].a].x);
            if (x < std::abs(skin.positions[loop[inner].a].x)) inner = i;
            if (x > std::abs(skin.positions[loop[outer].a].x)) outer = i;
        }
        // Two arcs between them; both run inner -> outer once the second is reversed.
        const Margin one = margin_between(loop, inner, outer, skin, false);
        const Margin two = margin_between(loop, outer, inner, skin, true);
        const bool one_is_upper = mean_height(one, skin) > mean_height(two, skin);
        const Margin& upper = one_is_upper ? one : two;
        const Margin& lower = one_is_upper ? two : one;
        GroomRandom random(groom.seed * 2 + (eye.side == Side::Left ? 0u : 1u));
        // The upper lashes leave the lid nearly level, forwards, and curl up towards their
        // tips, so seen from the front they are a short dark fringe along the margin (at 0.35
        // up and a stronger curl they stood up from the lid like the teeth of a comb).
        grow_margin(hair, skin, upper, eye, {groom.upper, groom.upper_length, 0.75f, 0.12f},
                    groom.radius, random);
        grow_margin(hair, skin, lower, eye, {groom.lower, groom.lower_length, -1.0f, -0.25f},
                    groom.radius * 0.8f, random);
    }
    return hair;
}

}  // namespace yuz
