#pragma once
// How sharply a pose folds the skin: a crease shows as a fold between neighbouring triangles far
// sharper than the skin's curve at rest.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include "face/head.h"
#include "face/posed_head.h"

namespace yuz::test {

// The largest change, from rest to the posture, of the angle (degrees) between two neighbouring
// triangles whose shared edge starts at a rest point `inside` takes in (called with the point
// and the two triangles' indices); `where` gets that rest point.
template <class Inside>
double sharpest_new_fold(const Head& head, const PosedHead& posed, const Inside& inside,
                         glm::dvec3* where = nullptr) {
    std::vector<glm::dvec3> face;
    for (const auto& m : posed.meshes)
        if (m.part == "face")
            for (const auto& p : m.positions)
                face.emplace_back(glm::dvec3(m.transform * glm::vec4(p, 1.0f)));
    const auto& rest = head.skin.positions;
    const auto& tris = head.skin.triangles;
    const auto normal = [&](const auto& p, const glm::uvec3& t) {
        const glm::dvec3 a(p[t.x]), b(p[t.y]), c(p[t.z]);
        return glm::normalize(glm::cross(b - a, c - a));
    };
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::size_t>> edges;
    for (std::size_t t = 0; t < tris.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = tris[t][k], b = tris[t][(k + 1) % 3];
            edges[{std::min(a, b), std::max(a, b)}].push_back(t);
        }
    double most = 0;
    for (const auto& [edge, ts] : edges) {
        if (ts.size() != 2) continue;
        const glm::dvec3 p(rest[edge.first]);
        if (!inside(p, ts[0], ts[1])) continue;
        const auto angle = [&](const auto& pos) {
            const double c = glm::dot(normal(pos, tris[ts[0]]), normal(pos, tris[ts[1]]));
            return std::acos(std::clamp(c, -1.0, 1.0)) * 180 / 3.14159265358979;
        };
        const double fold = angle(face) - angle(rest);
        if (fold > most) {
            most = fold;
            if (where) *where = p;
        }
    }
    return most;
}

}  // namespace yuz::test
