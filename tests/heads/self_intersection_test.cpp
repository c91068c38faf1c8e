// No two triangles of the default head's neutral skin cross or touch unless they share a
// vertex (a uniform grid finds the candidate pairs).

#include <gtest/gtest.h>

#include <cmath>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "heads/head_files.h"

namespace yuz::test {
namespace {

// Whether segment pq crosses triangle abc (Moller-Trumbore, end points included).
bool segment_hits_triangle(const glm::dvec3& p, const glm::dvec3& q, const glm::dvec3& a,
                           const glm::dvec3& b, const glm::dvec3& c) {
    const glm::dvec3 d = q - p, e1 = b - a, e2 = c - a;
    const glm::dvec3 h = glm::cross(d, e2);
    const double det = glm::dot(e1, h);
    if (std::abs(det) < 1e-14) return false;  // parallel: coplanar overlaps show up via other edges
    const double inv = 1.0 / det;
    const glm::dvec3 s = p - a;
    const double u = glm::dot(s, h) * inv;
    if (u < 0 || u > 1) return false;
    const glm::dvec3 qv = glm::cross(s, e1);
    const double v = glm::dot(d, qv) * inv;
    if (v < 0 || u + v > 1) return false;
    const double t = glm::dot(e2, qv) * inv;
    return t >= 0 && t <= 1;
}

bool triangles_intersect(const ObjSkin& m, const std::array<std::uint32_t, 3>& x,
                         const std::array<std::uint32_t, 3>& y) {
    const auto& P = m.positions;
    for (int k = 0; k < 3; ++k) {
        if (segment_hits_triangle(P[x[k]], P[x[(k + 1) % 3]], P[y[0]], P[y[1]], P[y[2]]))
            return true;
        if (segment_hits_triangle(P[y[k]], P[y[(k + 1) % 3]], P[x[0]], P[x[1]], P[x[2]]))
            return true;
    }
    return false;
}

TEST(DefaultHeadNeutral, SkinDoesNotIntersectItself) {
    const ObjSkin skin = read_obj_skin(default_head_dir() / "skin.obj");
    const double cell = 2.0;
    const auto cell_of = [&](double v) { return static_cast<long long>(std::floor(v / cell)); };
    const auto key = [](long long i, long long j, long long k) {
        return (i * 73856093LL) ^ (j * 19349663LL) ^ (k * 83492791LL);
    };
    std::unordered_map<long long, std::vector<std::uint32_t>> grid;
    std::vector<std::array<long long, 6>> boxes(skin.triangles.size());
    for (std::uint32_t t = 0; t < skin.triangles.size(); ++t) {
        glm::dvec3 lo(1e9), hi(-1e9);
        for (auto v : skin.triangles[t]) {
            lo = glm::min(lo, skin.positions[v]);
            hi = glm::max(hi, skin.positions[v]);
        }
        boxes[t] = {cell_of(lo.x), cell_of(lo.y), cell_of(lo.z),
                    cell_of(hi.x), cell_of(hi.y), cell_of(hi.z)};
        for (long long i = boxes[t][0]; i <= boxes[t][3]; ++i)
            for (long long j = boxes[t][1]; j <= boxes[t][4]; ++j)
                for (long long k = boxes[t][2]; k <= boxes[t][5]; ++k)
                    grid[key(i, j, k)].push_back(t);
    }
    std::vector<std::uint32_t> last(skin.triangles.size(), UINT32_MAX);
    std::size_t crossings = 0;
    for (std::uint32_t t = 0; t < skin.triangles.size(); ++t) {
        const auto& a = skin.triangles[t];
        for (long long i = boxes[t][0]; i <= boxes[t][3]; ++i)
            for (long long j = boxes[t][1]; j <= boxes[t][4]; ++j)
                for (long long k = boxes[t][2]; k <= boxes[t][5]; ++k) {
                    const auto it = grid.find(key(i, j, k));
                    if (it == grid.end()) continue;
                    for (std::uint32_t u : it->second) {
                        if (u <= t || last[u] == t) continue;
                        last[u] = t;
                        const auto& b = skin.triangles[u];
                        bool shares = false;
                        for (auto x : a)
                            for (auto y : b) shares |= x == y;
                        if (shares) continue;
                        if (triangles_intersect(skin, a, b)) {
                            if (crossings < 10)
                                ADD_FAILURE()
                                    << "triangles " << t << " and " << u << " cross near ("
                                    << skin.positions[a[0]].x << ", " << skin.positions[a[0]].y
                                    << ", " << skin.positions[a[0]].z << ")";
                            ++crossings;
                        }
                    }
                }
    }
    EXPECT_EQ(crossings, 0u);
}

}  // namespace
}  // namespace yuz::test
