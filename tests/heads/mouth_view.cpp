#include "heads/mouth_view.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include "heads/skin_rays.h"

namespace yuz::test {

FrontRayGrid::FrontRayGrid(const PosedHead& posed, glm::dvec2 lo, glm::dvec2 hi) {
    for (const auto& m : posed.materials) materials_.push_back(m.name);
    for (const auto& m : posed.meshes) {
        const int part = static_cast<int>(parts_.size());
        parts_.push_back(m.part);
        std::vector<glm::dvec3> p;
        for (const auto& q : m.positions) p.emplace_back(m.transform * glm::vec4(q, 1.0f));
        for (std::size_t t = 0; t < m.triangles.size(); ++t) {
            const glm::dvec3 &a = p[m.triangles[t].x], &b = p[m.triangles[t].y],
                             &c = p[m.triangles[t].z];
            if (std::max({a.x, b.x, c.x}) < lo.x || std::min({a.x, b.x, c.x}) > hi.x ||
                std::max({a.y, b.y, c.y}) < lo.y || std::min({a.y, b.y, c.y}) > hi.y)
                continue;
            const int material =
                t < m.triangle_material.size() ? static_cast<int>(m.triangle_material[t]) : -1;
            tris_.push_back({a, b, c, part, material});
        }
    }
    lo_ = lo;
    nx_ = std::max(1, static_cast<int>(std::ceil(hi.x - lo.x)));
    ny_ = std::max(1, static_cast<int>(std::ceil(hi.y - lo.y)));
    cells_.resize(static_cast<std::size_t>(nx_ * ny_));
    const auto clamp_cell = [](double v, int n) {
        return std::clamp(static_cast<int>(std::floor(v)), 0, n - 1);
    };
    for (std::size_t k = 0; k < tris_.size(); ++k) {
        const Tri& t = tris_[k];
        const int x0 = clamp_cell(std::min({t.a.x, t.b.x, t.c.x}) - lo.x, nx_);
        const int x1 = clamp_cell(std::max({t.a.x, t.b.x, t.c.x}) - lo.x, nx_);
        const int y0 = clamp_cell(std::min({t.a.y, t.b.y, t.c.y}) - lo.y, ny_);
        const int y1 = clamp_cell(std::max({t.a.y, t.b.y, t.c.y}) - lo.y, ny_);
        for (int iy = y0; iy <= y1; ++iy)
            for (int ix = x0; ix <= x1; ++ix)
                cells_[static_cast<std::size_t>(iy * nx_ + ix)].push_back(
                    static_cast<std::uint32_t>(k));
    }
}

SeenPoint FrontRayGrid::seen(double x, double y) const { return nearest(x, y, -1); }

SeenPoint FrontRayGrid::first_of(double x, double y, const std::string& part) const {
    const auto it = std::find(parts_.begin(), parts_.end(), part);
    if (it == parts_.end()) return {};
    return nearest(x, y, static_cast<int>(it - parts_.begin()));
}

SeenPoint FrontRayGrid::nearest(double x, double y, int only_part) const {
    // Off any vertex or edge by an odd amount, so a ray does not slip between two triangles.
    const double px = x + 1.37e-5, py = y + 2.71e-5;
    double best_z = -1e30;
    const Tri* best = nullptr;
    const double cx = std::floor(px - lo_.x), cy = std::floor(py - lo_.y);
    if (cx < 0 || cy < 0 || cx >= nx_ || cy >= ny_) return {};
    for (std::uint32_t k : cells_[static_cast<std::size_t>(cy * nx_ + cx)]) {
        const Tri& t = tris_[k];
        if (only_part >= 0 && t.part != only_part) continue;
        const auto z = axis_line_hit(t.a, t.b, t.c, glm::dvec3(px, py, 0.0), 2, true);
        if (z && *z > best_z) best_z = *z, best = &t;
    }
    SeenPoint out;
    if (!best) return out;
    out.part = parts_[static_cast<std::size_t>(best->part)];
    if (best->material >= 0 && static_cast<std::size_t>(best->material) < materials_.size())
        out.material = materials_[static_cast<std::size_t>(best->material)];
    out.at = {x, y, best_z};
    return out;
}

double FrontRayGrid::visible_height(double x, double y0, double y1, const std::string& part,
                                    const std::string& material, double dy) const {
    double h = 0;
    for (double y = y0; y <= y1; y += dy) {
        const SeenPoint s = seen(x, y);
        if (s.part == part && s.material == material) h += dy;
    }
    return h;
}

std::string FrontRayGrid::map(double x0, double x1, double dx, double y0, double y1,
                              double dy) const {
    std::string out;
    for (double y = y1; y >= y0; y -= dy) {
        for (double x = x0; x <= x1; x += dx) {
            const SeenPoint s = seen(x, y);
            char c = ' ';
            if (s.part == "face")
                c = s.material == "lips" ? 'L' : s.material == "inner_mouth" ? 'm' : '.';
            else if (s.part == "teeth_upper")
                c = s.material == "teeth" ? 'U' : 'u';
            else if (s.part == "teeth_lower")
                c = s.material == "teeth" ? 'W' : 'w';
            else if (s.part == "tongue")
                c = 'T';
            out += c;
        }
        out += '\n';
    }
    return out;
}

}  // namespace yuz::test
