#include "hole_zip.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include <glm/geometric.hpp>

namespace yuz::headgen {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

std::vector<std::uint32_t> left_hole_near(const SkinMesh& mesh, const dvec3& near) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> count;
    for (const auto& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = t[k], b = t[(k + 1) % 3];
            ++count[{std::min(a, b), std::max(a, b)}];
        }
    std::map<std::uint32_t, std::uint32_t> next;
    for (const auto& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = t[k], b = t[(k + 1) % 3];
            if (count[{std::min(a, b), std::max(a, b)}] != 1) continue;
            if (mesh.positions[a].x <= 0 && mesh.positions[b].x >= 0)
                throw std::logic_error(
                    "a patch's hole reaches the midline: the patch is too large");
            if (mesh.positions[a].x > 0) {
                if (next.count(a)) throw std::logic_error("a hole's boundary is not a simple loop");
                next[a] = b;
            }
        }
    std::vector<std::uint32_t> best;
    double best_distance = 1e300;
    while (!next.empty()) {
        std::vector<std::uint32_t> loop;
        std::uint32_t v = next.begin()->first;
        while (true) {
            const auto it = next.find(v);
            if (it == next.end()) break;
            loop.push_back(v);
            v = it->second;
            next.erase(it);
        }
        if (v != loop.front()) throw std::logic_error("a hole's boundary is open");
        dvec3 mean(0.0);
        for (auto u : loop) mean += mesh.positions[u];
        mean /= static_cast<double>(loop.size());
        const double d = glm::length(mean - near);
        if (d < best_distance) best_distance = d, best = std::move(loop);
    }
    if (best.empty()) throw std::logic_error("no hole in the skin for a patch");
    return best;
}

std::vector<std::array<std::uint32_t, 3>> zip_loops(
    const SkinMesh& mesh, const std::vector<std::uint32_t>& outer, std::vector<std::uint32_t> hole,
    const std::function<double(const dvec3&)>& angle_of) {
    const auto winding = [&](const std::vector<std::uint32_t>& loop) {
        double turn = 0;
        for (std::size_t i = 0; i < loop.size(); ++i) {
            double d = angle_of(mesh.positions[loop[(i + 1) % loop.size()]]) -
                       angle_of(mesh.positions[loop[i]]);
            while (d > kPi) d -= 2 * kPi;
            while (d < -kPi) d += 2 * kPi;
            turn += d;
        }
        return turn;
    };
    if ((winding(outer) > 0) != (winding(hole) > 0)) std::reverse(hole.begin(), hole.end());
    std::size_t start = 0;
    double best = 1e300;
    for (std::size_t i = 0; i < hole.size(); ++i) {
        const double d = glm::length(mesh.positions[hole[i]] - mesh.positions[outer[0]]);
        if (d < best) best = d, start = i;
    }
    std::rotate(hole.begin(), hole.begin() + static_cast<std::ptrdiff_t>(start), hole.end());
    std::vector<std::array<std::uint32_t, 3>> tris;
    const std::size_t na = outer.size(), nb = hole.size();
    std::size_t i = 0, j = 0;
    while (i < na || j < nb) {
        const std::uint32_t a0 = outer[i % na], a1 = outer[(i + 1) % na];
        const std::uint32_t b0 = hole[j % nb], b1 = hole[(j + 1) % nb];
        const bool advance_a =
            j >= nb || (i < na && glm::length(mesh.positions[a1] - mesh.positions[b0]) <
                                      glm::length(mesh.positions[a0] - mesh.positions[b1]));
        if (advance_a) {
            tris.push_back({a0, a1, b0});
            ++i;
        } else {
            tris.push_back({a0, b1, b0});
            ++j;
        }
    }
    return tris;
}

void add_mirrored(SkinMesh& mesh, const std::vector<std::array<std::uint32_t, 3>>& tris,
                  const std::vector<Part>& parts) {
    for (std::size_t t = 0; t < tris.size(); ++t) {
        mesh.triangles.push_back(tris[t]);
        mesh.parts.push_back(parts[t]);
    }
    for (std::size_t t = 0; t < tris.size(); ++t) {
        const auto& tr = tris[t];
        mesh.triangles.push_back({mesh.mirror[tr[0]], mesh.mirror[tr[2]], mesh.mirror[tr[1]]});
        mesh.parts.push_back(parts[t]);
    }
}

}  // namespace yuz::headgen
