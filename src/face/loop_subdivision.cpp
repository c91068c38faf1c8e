#include "face/loop_subdivision.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace yuz {

namespace {

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(a) << 32) | b;
}

}  // namespace

LoopRefiner::LoopRefiner(std::size_t vertex_count, const std::vector<glm::uvec3>& triangles,
                         const std::vector<std::uint32_t>& triangle_material, int levels)
    : triangles_(triangles), materials_(triangle_material) {
    constexpr double kTwoPi = 6.28318530717958647692;
    std::size_t count = vertex_count;
    for (int level = 0; level < levels; ++level) {
        // Edges in first-seen order (deterministic), with the vertices opposite them.
        struct Edge {
            std::uint32_t a, b;
            std::uint32_t opposite[2];
            int faces = 0;
        };
        std::vector<Edge> edges;
        std::unordered_map<std::uint64_t, std::uint32_t> edge_index;
        edge_index.reserve(triangles_.size() * 2);
        std::vector<glm::uvec3> tri_edges(triangles_.size());
        for (std::size_t t = 0; t < triangles_.size(); ++t) {
            const glm::uvec3 tri = triangles_[t];
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t a = tri[k], b = tri[(k + 1) % 3], c = tri[(k + 2) % 3];
                auto [it, inserted] = edge_index.try_emplace(
                    edge_key(a, b), static_cast<std::uint32_t>(edges.size()));
                if (inserted) edges.push_back({a, b, {c, c}, 0});
                Edge& e = edges[it->second];
                if (e.faces < 2) e.opposite[e.faces] = c;
                ++e.faces;
                tri_edges[t][k] = it->second;
            }
        }
        // Neighbours of each vertex, and those across boundary edges.
        std::vector<std::vector<std::uint32_t>> ring(count), boundary(count);
        for (const Edge& e : edges) {
            ring[e.a].push_back(e.b);
            ring[e.b].push_back(e.a);
            if (e.faces == 1) {
                boundary[e.a].push_back(e.b);
                boundary[e.b].push_back(e.a);
            }
        }

        Level out;
        out.offsets.push_back(0);
        for (std::size_t v = 0; v < count; ++v) {
            const auto self = static_cast<std::uint32_t>(v);
            if (boundary[v].size() == 2) {
                out.weights.push_back({self, 0.75f});
                out.weights.push_back({boundary[v][0], 0.125f});
                out.weights.push_back({boundary[v][1], 0.125f});
            } else if (boundary[v].empty() && !ring[v].empty()) {
                const double k = static_cast<double>(ring[v].size());
                const double c = 0.375 + 0.25 * std::cos(kTwoPi / k);
                const double beta = (0.625 - c * c) / k;
                out.weights.push_back({self, static_cast<float>(1 - k * beta)});
                for (std::uint32_t n : ring[v])
                    out.weights.push_back({n, static_cast<float>(beta)});
            } else {
                out.weights.push_back({self, 1.0f});  // corner or non-manifold: kept in place
            }
            out.offsets.push_back(static_cast<std::uint32_t>(out.weights.size()));
        }
        for (const Edge& e : edges) {
            if (e.faces == 2) {
                out.weights.push_back({e.a, 0.375f});
                out.weights.push_back({e.b, 0.375f});
                out.weights.push_back({e.opposite[0], 0.125f});
                out.weights.push_back({e.opposite[1], 0.125f});
            } else {
                out.weights.push_back({e.a, 0.5f});
                out.weights.push_back({e.b, 0.5f});
            }
            out.offsets.push_back(static_cast<std::uint32_t>(out.weights.size()));
        }

        std::vector<glm::uvec3> refined;
        std::vector<std::uint32_t> refined_materials;
        refined.reserve(triangles_.size() * 4);
        const auto base = static_cast<std::uint32_t>(count);
        for (std::size_t t = 0; t < triangles_.size(); ++t) {
            const glm::uvec3 v = triangles_[t];
            const glm::uvec3 e = tri_edges[t] + glm::uvec3(base);  // e[k] is edge v[k]-v[k+1]
            refined.emplace_back(v.x, e.x, e.z);
            refined.emplace_back(e.x, v.y, e.y);
            refined.emplace_back(e.z, e.y, v.z);
            refined.emplace_back(e.x, e.y, e.z);
            for (int k = 0; k < 4; ++k)
                refined_materials.push_back(materials_.empty() ? 0 : materials_[t]);
        }
        triangles_ = std::move(refined);
        materials_ = std::move(refined_materials);
        count += edges.size();
        levels_.push_back(std::move(out));
    }
}

std::vector<glm::vec3> LoopRefiner::refine(const std::vector<glm::vec3>& control) const {
    std::vector<glm::vec3> current = control;
    for (const Level& level : levels_) {
        std::vector<glm::vec3> next(level.offsets.size() - 1);
        for (std::size_t v = 0; v + 1 < level.offsets.size(); ++v) {
            glm::vec3 sum(0.0f);
            for (std::uint32_t w = level.offsets[v]; w < level.offsets[v + 1]; ++w)
                sum += level.weights[w].weight * current[level.weights[w].index];
            next[v] = sum;
        }
        current = std::move(next);
    }
    return current;
}

}  // namespace yuz
