#include "region_borders.h"

#include <algorithm>
#include <functional>
#include <map>

#include <glm/geometric.hpp>

namespace yuz::headgen {

namespace {

using Field = std::function<double(const dvec3&)>;

// Outer skin, whose part follows the region fields (the caruncle keeps the eye patch's).
bool outer(const SkinMesh& m, std::size_t t) {
    if (m.parts[t] == Part::InnerMouth || m.parts[t] == Part::Caruncle || m.parts[t] == Part::Ear)
        return false;
    for (auto v : m.triangles[t])
        if (m.info[v].origin == Origin::Mouth) return false;
    return true;
}

// Where the border crosses the edge a-b, as a fraction from a. Kept away from the ends so no
// triangle becomes a sliver (the border then misses the true curve by a tenth of an edge).
double crossing(const Field& f, const dvec3& a, const dvec3& b) {
    double lo = 0, hi = 1;
    const bool a_in = f(a) < 0;
    for (int i = 0; i < 40; ++i) {
        const double mid = 0.5 * (lo + hi);
        ((f(a + mid * (b - a)) < 0) == a_in ? lo : hi) = mid;
    }
    return std::clamp(0.5 * (lo + hi), 0.12, 0.88);
}

VertexInfo between(const VertexInfo& a, const VertexInfo& b, double t) {
    VertexInfo v = a;
    if (a.origin == Origin::Eye && b.origin == Origin::Eye) {
        v.lid_weight = a.lid_weight + t * (b.lid_weight - a.lid_weight);
    } else {
        // Outside the eye patches the rig places a vertex by its position alone.
        v = VertexInfo{};
        v.origin = Origin::Face;
        v.ring = std::max(a.ring, b.ring);
    }
    return v;
}

void cut_along(SkinMesh& m, const Field& f) {
    std::vector<double> value(m.positions.size());
    for (std::size_t v = 0; v < m.positions.size(); ++v) value[v] = f(m.positions[v]);
    const auto key = [](std::uint32_t a, std::uint32_t b) {
        return std::pair{std::min(a, b), std::max(a, b)};
    };
    // The new vertex of every crossed edge. An edge and its mirror image get their point from
    // the same computation on the left one, so positions mirror exactly.
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> split;
    const std::size_t triangles = m.triangles.size();
    for (std::size_t t = 0; t < triangles; ++t) {
        if (!outer(m, t)) continue;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = m.triangles[t][k], b = m.triangles[t][(k + 1) % 3];
            if ((value[a] < 0) == (value[b] < 0) || split.count(key(a, b))) continue;
            const std::uint32_t ma = m.mirror[a], mb = m.mirror[b];
            // The canonical edge: the left one, its lower index first.
            auto [ca, cb] = key(a, b);
            bool mirrored = false;
            if (m.positions[a].x + m.positions[b].x < 0) {
                std::tie(ca, cb) = key(ma, mb);
                mirrored = true;
            }
            const double s = crossing(f, m.positions[ca], m.positions[cb]);
            dvec3 p = m.positions[ca] + s * (m.positions[cb] - m.positions[ca]);
            const VertexInfo info = between(m.info[ca], m.info[cb], s);
            const bool self_mirror = key(ma, mb) == key(a, b);
            if (self_mirror) p.x = 0;
            const auto add = [&](const dvec3& q) {
                m.positions.push_back(q);
                m.info.push_back(info);
                m.mirror.push_back(UINT32_MAX);
                return static_cast<std::uint32_t>(m.positions.size() - 1);
            };
            const std::uint32_t here = add(mirrored ? dvec3{-p.x, p.y, p.z} : p);
            split[key(a, b)] = here;
            if (self_mirror) {
                m.mirror[here] = here;
            } else {
                const std::uint32_t there = add(mirrored ? p : dvec3{-p.x, p.y, p.z});
                split[key(ma, mb)] = there;
                m.mirror[here] = there;
                m.mirror[there] = here;
            }
        }
    }
    value.resize(m.positions.size(), 0.0);
    // Each crossed triangle becomes three: the lone corner's, and the other two's as two
    // triangles split along the shorter diagonal.
    for (std::size_t t = 0; t < triangles; ++t) {
        if (!outer(m, t)) continue;
        const auto tri = m.triangles[t];
        int lone = -1;
        for (int k = 0; k < 3; ++k) {
            const bool in = value[tri[k]] < 0;
            if (in != (value[tri[(k + 1) % 3]] < 0) && in != (value[tri[(k + 2) % 3]] < 0))
                lone = k;
        }
        if (lone < 0) continue;
        const std::uint32_t l = tri[lone], a = tri[(lone + 1) % 3], b = tri[(lone + 2) % 3];
        const std::uint32_t la = split.at(key(l, a)), lb = split.at(key(l, b));
        const Part part = m.parts[t];
        m.triangles[t] = {l, la, lb};
        const double d1 = glm::length(m.positions[la] - m.positions[b]);
        const double d2 = glm::length(m.positions[a] - m.positions[lb]);
        if (d1 <= d2) {
            m.triangles.push_back({la, a, b});
            m.triangles.push_back({la, b, lb});
        } else {
            m.triangles.push_back({la, a, lb});
            m.triangles.push_back({a, b, lb});
        }
        m.parts.push_back(part);
        m.parts.push_back(part);
    }
}

// The cut's points from vertex `first` on, moved out onto the skin along the rays from the
// star centre that place it (the left one's, mirrored for the right). A cut point lies on the
// chord between the vertices either side of the border, inside a ridge narrower than the
// triangles: there it would shave the ridge off.
void put_cut_points_on_skin(const HeadShape& shape, SkinMesh& mesh, std::size_t first) {
    const dvec3 star = shape.measures().star_center;
    for (std::size_t v = first; v < mesh.positions.size(); ++v) {
        const dvec3 p = mesh.positions[v];
        if (p.x < 0) continue;
        const dvec3 q = shape.cast(glm::normalize(p - star));
        mesh.positions[v] = q;
        const std::uint32_t m = mesh.mirror[v];
        if (m == v)
            mesh.positions[v].x = 0;
        else
            mesh.positions[m] = {-q.x, q.y, q.z};
    }
}

}  // namespace

void cut_region_borders(const HeadShape& shape, SkinMesh& mesh) {
    const Field nostrils = [&](const dvec3& p) { return shape.nostril_field(p); };
    const Field lips = [&](const dvec3& p) { return shape.lips_field(p); };
    const Field eyebrows = [&](const dvec3& p) { return shape.eyebrow_field(p); };
    cut_along(mesh, nostrils);
    const std::size_t before_lips = mesh.positions.size();
    cut_along(mesh, lips);
    // The lips' border carries the white roll, a ridge narrower than the triangles.
    put_cut_points_on_skin(shape, mesh, before_lips);
    cut_along(mesh, eyebrows);
    // Each triangle takes the region its centre lies in. The cut leaves no triangle across a
    // border, but the cut points sit a little off the true curve (see `crossing`), so where a
    // band is about as narrow as the triangles (an eyebrow's tail) the mean of the corners'
    // values came out positive for triangles inside it and the band broke into dots.
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        if (!outer(mesh, t)) continue;
        const auto& tri = mesh.triangles[t];
        const dvec3 centre =
            (mesh.positions[tri[0]] + mesh.positions[tri[1]] + mesh.positions[tri[2]]) / 3.0;
        const auto inside = [&](const Field& f) { return f(centre) < 0; };
        if (inside(nostrils))
            mesh.parts[t] = Part::Nostril;
        else if (inside(lips))
            mesh.parts[t] = Part::Lips;
        else if (inside(eyebrows))
            mesh.parts[t] = Part::Eyebrow;
        else
            mesh.parts[t] = Part::Skin;
    }
}

}  // namespace yuz::headgen
