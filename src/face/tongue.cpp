#include "face/tongue.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>

#include "core/monotone_cubic.h"

namespace yuz {

TongueSectionVertices tongue_section_vertices(const TongueShape& shape, int i) {
    const auto& tb = shape.base;
    const TongueSection& s = shape.sections[i];
    // The back edge of a section is the front edge of the one behind it; the first section's
    // back edge uses its own parameters.
    const TongueSection& p = i == 0 ? s : shape.sections[i - 1];
    double z = tb[2];
    for (int j = 0; j <= i; ++j) z += shape.sections[j].length;

    TongueSectionVertices v;
    v.m = {tb[0], tb[1] + s.height + s.midline, z};
    v.m_prime = {v.m.x, v.m.y - s.midline, v.m.z};
    v.m_prev = {v.m.x, tb[1] + p.height + p.midline, v.m.z - s.length};
    v.m_prime_prev = {v.m_prev.x, tb[1] + p.height, v.m_prev.z};
    v.a = {v.m_prev.x - p.width / 3, tb[1] + p.height + p.thickness, v.m_prev.z};
    v.b = {v.a.x - p.width / 3, v.a.y, v.m_prev.z};
    v.c = {v.b.x - p.width / 3, tb[1] + p.height + p.thickness / 2, v.b.z};
    v.d = {v.b.x, tb[1] + p.height, v.b.z};
    v.e = {v.m.x - 2 * s.width / 3, tb[1] + s.height, v.m.z};
    v.f = {v.e.x - s.width / 3, tb[1] + s.height + s.thickness / 2, v.m.z};
    v.g = {v.e.x, tb[1] + s.height + s.thickness, v.m.z};
    v.h = {v.m.x - s.width / 3, tb[1] + s.height + s.thickness, v.m.z};
    return v;
}

namespace {

// A section's edge across the tongue, read off Table 4.2's ring there: its height above the
// base's floor and, above that, its thickness at the sides (g, h) and on the midline (m).
struct SectionEdge {
    double z, bottom, half_width, thickness, midline;
};

SectionEdge edge_of(const glm::dvec3& m, const glm::dvec3& top, const glm::dvec3& side,
                    const glm::dvec3& m_prime) {
    return {m.z, m_prime.y, m.x - side.x, top.y - m_prime.y, m.y - m_prime.y};
}

// The edges from the back to the tip: the first section's back edge, then each front edge. A
// section of no length (the thesis closes its tongue with one, a front face of no depth) only
// narrows and thins the tongue towards its tip: its edge replaces the one it coincides with.
std::vector<SectionEdge> section_edges(const TongueShape& shape) {
    const TongueSectionVertices first = tongue_section_vertices(shape, 0);
    std::vector<SectionEdge> edges{
        edge_of(first.m_prev, first.b, first.c, first.m_prime_prev)};
    for (int i = 0; i < 4; ++i) {
        const TongueSectionVertices v = tongue_section_vertices(shape, i);
        const SectionEdge e = edge_of(v.m, v.g, v.f, v.m_prime);
        if (e.z - edges.back().z < 1e-6)
            edges.back() = e;
        else
            edges.push_back(e);
    }
    if (edges.size() == 1) {  // no length at all: a sliver rather than nothing
        edges.push_back(edges.back());
        edges.back().z += 1e-3;
    }
    return edges;
}

// sqrt(1 - (1 - d/r)^2): a quarter ellipse of radius r ending at d = 0 (1 from d = r on).
double rounding(double d, double r) {
    if (d >= r) return 1.0;
    const double u = 1.0 - std::max(d, 0.0) / r;
    return std::sqrt(std::max(0.0, 1.0 - u * u));
}

// A tongue's edges are soft: its sides never thinner than this (tongue units, 1.7 mm on the
// default head), so no section comes out as a knife edge.
constexpr double kThinnest = 0.1;
// The cross-section's roundness: 2 is an ellipse, larger is boxier (Table 4.2's outline).
constexpr double kRoundness = 2.6;

// Half a cross-section, from the top of the midline round the side to the bottom, sampled
// finely: kFine + 1 points at phi from 0 to pi.
constexpr int kFine = 120;

// The unit superellipse at those points, as (out from the midline, up from the centre); the
// same for every ring, so worked out once.
const std::array<glm::dvec2, kFine + 1>& unit_outline() {
    static const std::array<glm::dvec2, kFine + 1> unit = [] {
        std::array<glm::dvec2, kFine + 1> u;
        for (int i = 0; i <= kFine; ++i) {
            const double phi = M_PI * i / kFine, c = std::cos(phi);
            u[i] = {std::pow(std::abs(std::sin(phi)), 2 / kRoundness),
                    std::copysign(std::pow(std::abs(c), 2 / kRoundness), c)};
        }
        return u;
    }();
    return unit;
}

// Point i of the half cross-section, as (distance out from the midline, height above the
// centre): the superellipse through Table 4.2's m', f and g, with the midline's height against
// the sides' laid over its top: a groove along the middle third (m between the h's) where it
// is lower, a dome where higher.
glm::dvec2 outline_point(int i, double half_width, double thickness, double midline) {
    const double across = unit_outline()[i].x, up = unit_outline()[i].y;
    double y = thickness / 2 * up;
    if (up > 0) {
        const double g = 1 - 9 * across * across, dome = 1 - across * across;
        const double groove = across < 1.0 / 3 ? g * g : 0.0;
        const double bump = midline < thickness ? groove : dome * dome;
        y += (midline - thickness) * bump * up;
    }
    return {half_width * across, y};
}

// `count` + 1 points along that half outline, spaced half by length and half by how much it
// turns, so the tight curve of the sides gets as many as the flat top and the edges stay
// smooth.
std::vector<glm::dvec2> spaced_outline(int count, double half_width, double thickness,
                                       double midline, double tall) {
    std::vector<glm::dvec2> fine;
    for (int i = 0; i <= kFine; ++i) {
        glm::dvec2 p = outline_point(i, half_width, thickness, midline);
        fine.emplace_back(p.x, p.y * tall);
    }
    std::vector<double> length(kFine + 1, 0.0), turn(kFine + 1, 0.0);
    for (int i = 1; i <= kFine; ++i) {
        const glm::dvec2 d = fine[i] - fine[i - 1];
        length[i] = length[i - 1] + std::hypot(d.x, d.y);
        double a = 0;
        if (i >= 2) {
            const glm::dvec2 e = fine[i - 1] - fine[i - 2];
            a = std::abs(std::atan2(e.x * d.y - e.y * d.x, e.x * d.x + e.y * d.y));
        }
        turn[i] = turn[i - 1] + a;
    }
    std::vector<double> measure(kFine + 1, 0.0);
    for (int i = 0; i <= kFine; ++i)
        measure[i] = (length.back() > 0 ? 0.5 * length[i] / length.back() : 0.5 * i / kFine) +
                     (turn.back() > 0 ? 0.5 * turn[i] / turn.back() : 0.5 * i / kFine);
    std::vector<glm::dvec2> out;
    int i = 0;
    for (int k = 0; k <= count; ++k) {
        const double target = measure.back() * k / count;
        while (i + 1 < kFine && measure[i + 1] < target) ++i;
        const double span = measure[i + 1] - measure[i];
        const double s = span > 0 ? std::clamp((target - measure[i]) / span, 0.0, 1.0) : 0.0;
        out.push_back(fine[i] + s * (fine[i + 1] - fine[i]));
    }
    out.front().x = out.back().x = 0;  // on the midline exactly, so the mirror halves meet
    return out;
}

}  // namespace

TongueMesh build_tongue(const TongueShape& shape) {
    const std::vector<SectionEdge> edges = section_edges(shape);
    std::vector<double> z, bottom, half_width, thickness, midline;
    for (const SectionEdge& e : edges) {
        z.push_back(e.z);
        bottom.push_back(e.bottom);
        half_width.push_back(std::max(e.half_width, 0.0));
        thickness.push_back(std::max(e.thickness, kThinnest));
        midline.push_back(std::max(e.midline, kThinnest));
    }
    const MonotoneCubic width_at(z, half_width), thickness_at(z, thickness),
        midline_at(z, midline), bottom_at(z, bottom);
    const double x0 = shape.base[0], z_back = z.front(), z_tip = z.back();
    const double length = z_tip - z_back;
    // The tip is a half-ellipse in plan, a quarter deeper than it is wide (a broad tip for a
    // wide tongue, a narrow one for a pointed tongue), and rounded in profile over about its
    // own thickness.
    const double plan_radius = std::clamp(1.25 * half_width.back(), 0.15 * length, 0.6 * length);
    const double profile_radius =
        std::min(plan_radius, 0.6 * std::max(thickness.back(), midline.back()));

    TongueMesh mesh;
    constexpr int half = kTongueRingSize / 2;
    for (int r = 0; r < kTongueRings; ++r) {
        // Denser towards the tip, where the outline turns.
        const double along = std::sin(0.5 * M_PI * r / kTongueRings);
        const double zr = z_back + length * along;
        const double to_tip = z_tip - zr;
        const double round_off = rounding(to_tip, plan_radius);
        const double w = width_at(zr) * round_off;
        const double tall = rounding(to_tip, profile_radius);
        const double t = thickness_at(zr);
        // The groove (or dome) along the midline fades out where the tip rounds off, so it
        // does not pinch into a crease at the point.
        const double fade = round_off * round_off;
        const double mid = t + (midline_at(zr) - t) * fade;
        const double centre = bottom_at(zr) + t / 2;
        const std::vector<glm::dvec2> outline = spaced_outline(half, w, t, mid, tall);
        for (int j = 0; j < kTongueRingSize; ++j) {
            // From the top of the midline round the -x side to the bottom, then back up +x.
            const glm::dvec2& o = outline[j <= half ? j : kTongueRingSize - j];
            const double side = j <= half ? -1.0 : 1.0;
            mesh.positions.emplace_back(x0 + side * o.x, centre + o.y, zr);
        }
    }
    const double tip_centre = bottom_at(z_tip) + thickness.back() / 2;
    mesh.positions.emplace_back(x0, tip_centre, z_tip);

    // Quads between rings, wound outward: going round a ring (top, -x, bottom, +x) and
    // forward to the next one, the outside is on the left.
    const auto at = [](int ring, int j) {
        return static_cast<std::uint32_t>(ring * kTongueRingSize + (j % kTongueRingSize));
    };
    for (int r = 0; r + 1 < kTongueRings; ++r)
        for (int j = 0; j < kTongueRingSize; ++j) {
            mesh.triangles.emplace_back(at(r, j), at(r, j + 1), at(r + 1, j + 1));
            mesh.triangles.emplace_back(at(r, j), at(r + 1, j + 1), at(r + 1, j));
        }
    const auto tip = static_cast<std::uint32_t>(mesh.positions.size() - 1);
    for (int j = 0; j < kTongueRingSize; ++j)
        mesh.triangles.emplace_back(at(kTongueRings - 1, j), at(kTongueRings - 1, j + 1), tip);
    return mesh;
}

}  // namespace yuz
