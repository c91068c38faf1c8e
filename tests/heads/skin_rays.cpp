#include "heads/skin_rays.h"

#include <cmath>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace yuz::test {

namespace {
constexpr double kCell = 1.0;
long long cell_key(long long i, long long j) {
    return i * 1000003LL + j;
}
}  // namespace

std::optional<double> axis_line_hit(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                                    const glm::dvec3& from, int axis, bool with_edges) {
    // 2D point-in-triangle in the other two axes (either winding), then the hit's position
    // along the axis from the barycentric weights.
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const double ax = a[u] - from[u], ay = a[v] - from[v];
    const double bx = b[u] - from[u], by = b[v] - from[v];
    const double cx = c[u] - from[u], cy = c[v] - from[v];
    const double w0 = bx * cy - by * cx, w1 = cx * ay - cy * ax, w2 = ax * by - ay * bx;
    const bool inside = with_edges
                            ? (w0 >= 0 && w1 >= 0 && w2 >= 0) || (w0 <= 0 && w1 <= 0 && w2 <= 0)
                            : (w0 > 0 && w1 > 0 && w2 > 0) || (w0 < 0 && w1 < 0 && w2 < 0);
    const double s = w0 + w1 + w2;
    if (!inside || std::abs(s) < 1e-14) return std::nullopt;
    return (w0 * a[axis] + w1 * b[axis] + w2 * c[axis]) / s;
}

AxisRays::AxisRays(const std::vector<glm::dvec3>& positions,
                   const std::vector<std::array<std::uint32_t, 3>>& triangles, int axis, int sign)
    : p_(positions),
      t_(triangles),
      axis_(axis),
      sign_(sign),
      u_((axis + 1) % 3),
      v_((axis + 2) % 3) {
    for (std::uint32_t t = 0; t < triangles.size(); ++t) {
        double lo_u = 1e9, hi_u = -1e9, lo_v = 1e9, hi_v = -1e9;
        for (auto i : triangles[t]) {
            lo_u = std::min(lo_u, positions[i][u_]);
            hi_u = std::max(hi_u, positions[i][u_]);
            lo_v = std::min(lo_v, positions[i][v_]);
            hi_v = std::max(hi_v, positions[i][v_]);
        }
        for (auto i = static_cast<long long>(std::floor(lo_u / kCell));
             i <= std::floor(hi_u / kCell); ++i)
            for (auto j = static_cast<long long>(std::floor(lo_v / kCell));
                 j <= std::floor(hi_v / kCell); ++j)
                cells_[cell_key(i, j)].push_back(t);
    }
}

int AxisRays::crossings(const glm::dvec3& query) const {
    // Off any mesh edge or vertex by an odd amount, so no crossing is counted twice or missed.
    glm::dvec3 from = query;
    from[u_] += 1.37e-5;
    from[v_] += 2.71e-5;
    const auto it = cells_.find(cell_key(static_cast<long long>(std::floor(from[u_] / kCell)),
                                         static_cast<long long>(std::floor(from[v_] / kCell))));
    if (it == cells_.end()) return 0;
    int n = 0;
    for (std::uint32_t t : it->second) {
        const auto h = axis_line_hit(p_[t_[t][0]], p_[t_[t][1]], p_[t_[t][2]], from, axis_, false);
        if (h && (*h - from[axis_]) * sign_ > 0) ++n;
    }
    return n;
}

namespace {

// Moller-Trumbore: the distance along the ray to triangle abc, if it is hit in front.
std::optional<double> ray_triangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                                   const glm::dvec3& origin, const glm::dvec3& dir) {
    const glm::dvec3 e1 = b - a, e2 = c - a, h = glm::cross(dir, e2);
    const double det = glm::dot(e1, h);
    if (std::abs(det) < 1e-14) return std::nullopt;
    const glm::dvec3 s = origin - a;
    const double u = glm::dot(s, h) / det;
    if (u < 0 || u > 1) return std::nullopt;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(dir, q) / det;
    if (v < 0 || u + v > 1) return std::nullopt;
    const double t = glm::dot(e2, q) / det;
    if (t <= 0) return std::nullopt;
    return t;
}

}  // namespace

std::optional<double> nearest_hit(const std::vector<glm::dvec3>& positions,
                                  const std::vector<std::array<std::uint32_t, 3>>& triangles,
                                  const glm::dvec3& origin, const glm::dvec3& dir, bool* leaving) {
    std::optional<double> best;
    for (const auto& tr : triangles) {
        const glm::dvec3 &a = positions[tr[0]], &b = positions[tr[1]], &c = positions[tr[2]];
        const auto t = ray_triangle(a, b, c, origin, dir);
        if (t && (!best || *t < *best)) {
            best = t;
            if (leaving) *leaving = glm::dot(glm::cross(b - a, c - a), dir) > 0;
        }
    }
    return best;
}

std::optional<TriangleHit> nearest_hit_among(
    const std::vector<glm::dvec3>& positions,
    const std::vector<std::array<std::uint32_t, 3>>& triangles,
    const std::vector<std::size_t>& candidates, const glm::dvec3& origin, const glm::dvec3& dir) {
    std::optional<TriangleHit> best;
    for (std::size_t k : candidates) {
        const auto& tr = triangles[k];
        const auto t =
            ray_triangle(positions[tr[0]], positions[tr[1]], positions[tr[2]], origin, dir);
        if (t && (!best || *t < best->t)) best = TriangleHit{*t, k};
    }
    return best;
}

double front_z_among(const std::vector<glm::dvec3>& positions,
                     const std::vector<std::array<std::uint32_t, 3>>& triangles,
                     const std::vector<std::size_t>& candidates, double x, double y) {
    constexpr double kFrom = 200.0;  // mm, in front of every face
    const auto hit = nearest_hit_among(positions, triangles, candidates, {x, y, kFrom}, {0, 0, -1});
    EXPECT_TRUE(hit) << "no skin at (" << x << ", " << y << ")";
    return hit ? kFrom - hit->t : 0.0;
}

std::optional<TriangleHit> SkinFront::hit(double x, double y) const {
    return nearest_hit_among(skin.positions, skin.triangles, near, {x, y, 200.0}, {0.0, 0.0, -1.0});
}

double SkinFront::front_z(double x, double y) const {
    return front_z_among(skin.positions, skin.triangles, near, x, y);
}

}  // namespace yuz::test
