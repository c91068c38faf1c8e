#include "face/teeth.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace yuz {

namespace {

constexpr float kPi = 3.14159265358979f;

// Kinds of teeth, which shape their crowns.
enum Kind { kIncisor = 0, kCanine = 1, kPremolar = 2, kMolar = 3 };

struct ToothSize {
    float width, height, thickness;  // crown, millimetres (adult means)
    int kind;
    float level;  // cutting edge or cusp tip above the central incisors' edge (mm)
    float tilt;   // crown's lean, degrees: the edge ahead of the neck (upper incisors most)
};

// From the midline out: central and lateral incisor, canine, two premolars, three molars.
// The edges and cusps rise a little towards the back (the smile line follows the lower lip).
constexpr std::array<ToothSize, 8> kUpperHalf{{{8.5f, 10.5f, 7.0f, kIncisor, 0.0f, 16},
                                               {6.5f, 9.0f, 6.0f, kIncisor, 0.7f, 18},
                                               {7.5f, 10.0f, 8.0f, kCanine, 0.4f, 10},
                                               {7.0f, 8.5f, 9.0f, kPremolar, 1.0f, 6},
                                               {6.5f, 8.0f, 9.0f, kPremolar, 1.2f, 5},
                                               {10.0f, 7.5f, 11.0f, kMolar, 1.5f, 3},
                                               {9.0f, 7.0f, 10.5f, kMolar, 1.8f, 3},
                                               {8.5f, 6.5f, 10.0f, kMolar, 2.1f, 3}}};
// The lower row: narrow incisors, wider molars; its back teeth sit a little below its
// incisors' edge (the curve of Spee), so they meet the upper ones' cusps.
constexpr std::array<ToothSize, 8> kLowerHalf{{{5.2f, 9.0f, 6.0f, kIncisor, 0.0f, 8},
                                               {5.8f, 9.5f, 6.5f, kIncisor, 0.2f, 8},
                                               {7.0f, 11.0f, 7.5f, kCanine, 0.3f, 6},
                                               {7.0f, 8.5f, 7.5f, kPremolar, 1.0f, 4},
                                               {7.0f, 8.0f, 8.0f, kPremolar, 1.3f, 3},
                                               {11.0f, 7.5f, 10.5f, kMolar, 1.6f, 2},
                                               {10.5f, 7.0f, 10.0f, kMolar, 1.8f, 2},
                                               {10.0f, 6.5f, 9.5f, kMolar, 2.0f, 2}}};

void add_quad(TeethRow& row, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    row.triangles.emplace_back(a, b, c);
    row.triangles.emplace_back(a, c, d);
}

// The thesis's tooth: a five-sided outline (cutting edge, two sides, a point towards the
// root) extruded through the tooth's thickness.
TeethRow prism_tooth(float w, float h, float t) {
    TeethRow row;
    const std::array<glm::vec2, 5> outline{
        {{-w / 2, 0}, {w / 2, 0}, {w / 2, 0.7f * h}, {0, h}, {-w / 2, 0.7f * h}}};
    for (float z : {0.0f, -t})
        for (const auto& p : outline) row.positions.emplace_back(p.x, p.y, z);
    // Front (z = 0) seen from +z is counter-clockwise in outline order.
    for (std::uint32_t k = 1; k + 1 < 5; ++k) row.triangles.emplace_back(0, k, k + 1);
    for (std::uint32_t k = 1; k + 1 < 5; ++k) row.triangles.emplace_back(5, 5 + k + 1, 5 + k);
    for (std::uint32_t k = 0; k < 5; ++k) {
        const std::uint32_t n = (k + 1) % 5;
        add_quad(row, k, k + 5, n + 5, n);
    }
    return row;
}

// How a crown of one kind is shaped, as functions of the height fraction s (0 at the cutting
// edge or cusp tips, 1 at the neck) and of the place across the tooth xn (-1 mesial, towards
// the midline, to +1 distal).
struct CrownShape {
    int kind;
    float h, t;  // height and labio-lingual thickness at the neck, mm

    // Mesiodistal half-width factor: widest a third of the way up, narrowing to the neck.
    float width(float s) const {
        const float bulge = std::sin(kPi * std::min(1.0f, s * 1.6f));
        switch (kind) {
            case kIncisor:
                return 0.97f + 0.06f * bulge - 0.28f * s * s;
            case kCanine:
                return 0.89f + 0.14f * bulge - 0.28f * s * s;
            default:
                return 0.92f + 0.08f * bulge - 0.2f * s * s;
        }
    }
    // Labio-lingual thickness: an incisor is a blade about a millimetre thick at its edge that
    // thickens towards the cingulum; a canine a thick cusp; the back teeth an occlusal table.
    float thickness(float s) const {
        switch (kind) {
            case kIncisor:
                return 1.1f + (t - 1.1f) * std::pow(s, 1.3f);
            case kCanine:
                return t * (0.3f + 0.7f * std::sqrt(std::min(1.0f, s * 1.4f)));
            case kPremolar:
                return t * (0.78f + 0.22f * std::sqrt(std::min(1.0f, s * 2.0f)));
            default:
                return t * (0.85f + 0.15f * std::sqrt(std::min(1.0f, s * 2.0f)));
        }
    }
    // The labial face bows out a little over the middle of the crown.
    float labial(float s) const {
        const float b = kind == kIncisor ? 0.5f : kind == kCanine ? 0.8f : 0.6f;
        return b * std::sin(kPi * s);
    }
    // The lingual side is narrower than the labial one (an incisor's section is a rounded
    // triangle, its cingulum the apex), so that teeth set along a curved arch do not overlap
    // behind; at the cutting edge both sides are one line.
    float lingual_taper(float s) const {
        const float most = kind == kIncisor ? 0.45f : kind == kCanine ? 0.4f : 0.2f;
        return most * std::min(1.0f, s * 3.0f);
    }
    // How far the edge at xn stands above the lowest point of the edge (mm): an incisor's
    // edge is flat with rounded corners (the distal one more), a canine's a pointed cusp, a
    // premolar's one buccal cusp, a molar's two.
    float edge_lift(float xn) const {
        const auto corner = [&](float mesial, float distal, float from) {
            const float a = std::clamp((std::abs(xn) - from) / (1 - from), 0.0f, 1.0f);
            return (xn < 0 ? mesial : distal) * a * a;
        };
        switch (kind) {
            case kIncisor:
                return h > 9.8f ? corner(0.5f, 0.9f, 0.55f) : corner(0.7f, 1.5f, 0.45f);
            case kCanine: {
                const float tip = -0.1f;  // the mesial cusp ridge is the shorter one
                const float d = xn < tip ? (tip - xn) / (1 + tip) : (xn - tip) / (1 - tip);
                return (xn < tip ? 2.0f : 2.6f) * std::pow(d, 1.3f);
            }
            case kPremolar:
                return 1.4f * std::pow(std::abs(xn), 1.6f) + corner(0.4f, 0.4f, 0.7f);
            default:
                return 0.6f * (0.5f + 0.5f * std::cos(2 * kPi * xn)) + corner(0.8f, 0.8f, 0.7f);
        }
    }
    // Depth of the occlusal fossa between the back teeth's cusps.
    float fossa() const { return kind == kPremolar ? 1.6f : kind == kMolar ? 1.8f : 0.0f; }
};

// A crown lofted from sections: each a superellipse across (x) and through (z) the tooth,
// narrower lingually; the rings' heights follow the edge's outline, so an incisor's edge is
// flat and a canine's pointed; a small chamfer rounds the edge; a cap closes the neck.
TeethRow lofted_tooth(float w, float h, float t, int kind, int detail) {
    const CrownShape shape{kind, h, t};
    TeethRow row;
    const int around = 8 * detail + 16;
    const int rings = 4 * detail + 6;
    const float exponent = kind == kMolar ? 3.2f : kind == kIncisor ? 3.0f : 2.6f;
    const auto section_point = [&](float s, float a, float inset) {
        const float c = std::cos(a), sn = std::sin(a);
        const float xn = std::copysign(std::pow(std::abs(c), 2 / exponent), c);
        const float zn = std::copysign(std::pow(std::abs(sn), 2 / exponent), sn);  // +1 labial
        const float th = shape.thickness(s) * inset;
        const float front = shape.labial(s) - 0.5f * (1 - inset) * shape.thickness(s);
        const float taper = 1 - shape.lingual_taper(s) * 0.5f * (1 - zn);
        const float x = 0.5f * w * shape.width(s) * inset * xn * taper;
        const float z = front - th * 0.5f * (1 - zn);
        // From the edge's outline at s = 0 to a level neck at s = 1 (rising all the way up).
        const float lift = shape.edge_lift(xn);
        return glm::vec3(x, lift + s * (h - lift), z);
    };
    // Ring 0 is the chamfer at the edge, 0.3 mm up and inset; then rings up to the neck,
    // closer together near the edge, where the crown turns most.
    const float chamfer = std::min(0.3f, 0.04f * h);
    for (int j = 0; j < rings; ++j) {
        const float u = static_cast<float>(j) / (rings - 1);
        const float s = j == 0 ? 0.0f : chamfer / h + (1 - chamfer / h) * std::pow(u, 1.4f);
        for (int k = 0; k < around; ++k) {
            const float a = 2 * kPi * k / around;
            row.positions.push_back(section_point(s, a, j == 0 ? 0.8f : 1.0f));
        }
    }
    const auto ring = [&](int j, int k) {
        return static_cast<std::uint32_t>(j * around + (k % around));
    };
    for (int j = 0; j + 1 < rings; ++j)
        for (int k = 0; k < around; ++k)
            add_quad(row, ring(j, k), ring(j + 1, k), ring(j + 1, k + 1), ring(j, k + 1));
    // The edge: a flat strip for an incisor, a dished table (the fossa) for the back teeth.
    const auto edge = static_cast<std::uint32_t>(row.positions.size());
    row.positions.emplace_back(0.0f, shape.edge_lift(0) + shape.fossa(),
                               shape.labial(0) - 0.5f * shape.thickness(0));
    const auto neck = static_cast<std::uint32_t>(row.positions.size());
    row.positions.emplace_back(0.0f, h, shape.labial(1) - 0.5f * shape.thickness(1));
    for (int k = 0; k < around; ++k) {
        row.triangles.emplace_back(edge, ring(0, k), ring(0, k + 1));
        row.triangles.emplace_back(neck, ring(rings - 1, k + 1), ring(rings - 1, k));
    }
    return row;
}

void append(TeethRow& into, const TeethRow& piece) {
    const auto base = static_cast<std::uint32_t>(into.positions.size());
    into.tooth_first_vertex.push_back(base);
    into.positions.insert(into.positions.end(), piece.positions.begin(), piece.positions.end());
    for (const auto& t : piece.triangles) into.triangles.push_back(t + glm::uvec3(base));
}

// Reflects every vertex by `reflect` (a diagonal of +-1) about `origin` and, since a
// reflection turns the surface inside out, reverses each triangle's winding.
TeethRow reflected(const TeethRow& row, const glm::vec3& reflect, const glm::vec3& origin) {
    TeethRow r = row;
    for (auto& p : r.positions) p = origin + (p - origin) * reflect;
    for (auto& t : r.triangles) std::swap(t.y, t.z);
    return r;
}

// The labial line of the upper arch at the cutting edge, z = z0 - depth f(x / half_width),
// sampled by arc length from the midline. f(u) = (u^2 + u^6) / 2: a parabola through the
// incisors (a curve of about 19 mm radius for a 54 x 38 mm arch) that bends back into nearly
// straight rows of back teeth, so that the arch is about 35 mm wide at the canines, as a real
// one is (a plain parabola through the second molars is a V: the canines 26 mm apart).
struct Arch {
    glm::vec3 front;
    float half_width, depth;
    float squareness;  // TeethParams::arch_squareness
    float f(float u) const { return (1 - squareness) * u * u + squareness * std::pow(u, 6.0f); }
    float df(float u) const {
        return 2 * (1 - squareness) * u + 6 * squareness * std::pow(u, 5.0f);
    }
    glm::vec3 point(float x) const { return front + glm::vec3(x, 0, -depth * f(x / half_width)); }
    glm::vec3 tangent(float x) const {
        return glm::normalize(glm::vec3(1, 0, -depth * df(x / half_width) / half_width));
    }
    // x at arc length s from the midline (bisection; the arc length grows with x).
    float x_at_length(float s) const {
        float lo = 0, hi = half_width * 2;
        for (int it = 0; it < 60; ++it) {
            const float mid = 0.5f * (lo + hi);
            (length_to(mid) < s ? lo : hi) = mid;
        }
        return 0.5f * (lo + hi);
    }
    float length_to(float x) const {
        constexpr int kSteps = 256;
        float total = 0;
        glm::vec3 prev = point(0);
        for (int i = 1; i <= kSteps; ++i) {
            const glm::vec3 p = point(x * i / kSteps);
            total += glm::length(p - prev);
            prev = p;
        }
        return total;
    }
};

// Half a row (the face's left, +x) along `arch`, the upper way up: edges at the arch's
// height, crowns rising towards the roots. Teeth are spread to put the second molars' centres
// on the arch's end, each a hair narrower than its place, so neighbours touch without meeting.
TeethRow half_row(const std::array<ToothSize, 8>& sizes, const Arch& arch, float mm, int detail) {
    float to_second_molar = 0;
    for (int i = 0; i < 6; ++i) to_second_molar += sizes[i].width * mm;
    to_second_molar += sizes[6].width * mm / 2;
    const float spread = arch.length_to(arch.half_width) / to_second_molar;
    TeethRow half;
    float along = 0;
    for (const auto& size : sizes) {
        const float place = size.width * mm * spread;
        // The front teeth touch at their contact areas (a slot of dark between every pair read as
        // spaced pegs); the back teeth, which turn less along the arch, keep a hair apart.
        const float w = (size.kind <= kCanine ? 0.993f : 0.985f) * place;
        const float h = size.height * mm, t = size.thickness * mm;
        const float x = arch.x_at_length(along + place / 2);
        along += place;
        // The tooth's frame: x along the arch (away from the midline), y towards the root
        // (up for the upper row), z labial; the crown leans back towards its root.
        const glm::vec3 across = arch.tangent(x);
        const glm::vec3 labial = glm::normalize(glm::cross(across, glm::vec3(0, 1, 0)));
        const float lean = std::tan(size.tilt * kPi / 180);
        const glm::vec3 base = arch.point(x) + glm::vec3(0, size.level * mm, 0);
        TeethRow tooth = build_tooth(w, h, t, size.kind, detail);
        for (auto& p : tooth.positions)
            p = base + across * p.x + glm::vec3(0, p.y, 0) + labial * (p.z - lean * p.y);
        append(half, tooth);
    }
    return half;
}

// The gum of one row (the upper way up): a band swept along the whole arch over the teeth's
// necks. Its margin hugs each crown 15% of the way down from the neck and dips between teeth
// (the papillae fill the gaps the narrowing necks leave); it rises 3 mm above the necks, on
// both sides of the row, and is closed at the back ends.
TeethRow gum_band(const std::array<ToothSize, 8>& sizes, const Arch& arch, float mm) {
    float to_second_molar = 0;
    for (int i = 0; i < 6; ++i) to_second_molar += sizes[i].width * mm;
    to_second_molar += sizes[6].width * mm / 2;
    const float spread = arch.length_to(arch.half_width) / to_second_molar;
    constexpr int kPerTooth = 8, kSection = 8;
    std::vector<std::array<glm::vec3, kSection>> left;  // stations from the midline out
    float start = 0;
    for (const auto& size : sizes) {
        const float place = size.width * mm * spread;
        const CrownShape shape{size.kind, size.height * mm, size.thickness * mm};
        const float h = shape.h, level = size.level * mm;
        const float lean = std::tan(size.tilt * kPi / 180);
        for (int k = 0; k < kPerTooth; ++k) {
            if (k == 0 && start > 0) continue;  // the previous tooth's last station
            const float f = static_cast<float>(k) / kPerTooth;
            const float x = arch.x_at_length(start + f * place);
            const glm::vec3 across = arch.tangent(x);
            const glm::vec3 labial = glm::normalize(glm::cross(across, glm::vec3(0, 1, 0)));
            const glm::vec3 base = arch.point(x) + glm::vec3(0, level, 0);
            const float papilla = std::pow(std::abs(2 * f - 1), 2.0f);
            const float low = size.kind <= kCanine ? 0.55f : 0.7f;
            const float margin = h * (0.85f + (low - 0.85f) * papilla);
            const auto faces = [&](float y) {  // the crown's labial and lingual faces at y
                const float sf = std::min(1.0f, y / h);
                const float front = shape.labial(sf) - lean * y;
                return glm::vec2(front, front - shape.thickness(sf));
            };
            const glm::vec2 m = faces(margin), n = faces(h);
            const float top = h + 3 * mm;
            const std::array<glm::vec2, kSection> section{
                {{m.x + 0.25f * mm, margin},
                 {m.x + 0.9f * mm, margin + 1.5f * mm},
                 {n.x + 1.2f * mm - lean * 1.5f * mm, top - 1.5f * mm},
                 {0.5f * (n.x + n.y) - lean * 3 * mm, top},
                 {n.y - 1.2f * mm - lean * 1.5f * mm, top - 1.5f * mm},
                 {m.y - 0.9f * mm, margin + 1.5f * mm},
                 {m.y - 0.25f * mm, margin},
                 {0.5f * (m.x + m.y), margin - 0.6f * mm}}};
            std::array<glm::vec3, kSection> ring;
            for (int j = 0; j < kSection; ++j)
                ring[j] = base + glm::vec3(0, section[j].y, 0) + labial * section[j].x;
            left.push_back(ring);
        }
        start += place;
    }
    // The right half mirrors the left about the midline (x = the incisor point's x).
    std::vector<std::array<glm::vec3, kSection>> stations;
    for (std::size_t i = left.size(); i-- > 1;) {
        auto ring = left[i];
        for (auto& p : ring) p.x = 2 * arch.front.x - p.x;
        stations.push_back(ring);
    }
    stations.insert(stations.end(), left.begin(), left.end());
    TeethRow band;
    for (const auto& ring : stations)
        band.positions.insert(band.positions.end(), ring.begin(), ring.end());
    const auto at = [&](std::size_t i, int j) {
        return static_cast<std::uint32_t>(i * kSection + static_cast<std::size_t>(j % kSection));
    };
    for (std::size_t i = 0; i + 1 < stations.size(); ++i)
        for (int j = 0; j < kSection; ++j)
            add_quad(band, at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j));
    for (std::size_t end : {std::size_t{0}, stations.size() - 1}) {
        glm::vec3 c(0.0f);
        for (const auto& p : stations[end]) c += p / static_cast<float>(kSection);
        const auto centre = static_cast<std::uint32_t>(band.positions.size());
        band.positions.push_back(c);
        for (int j = 0; j < kSection; ++j) {
            if (end == 0)
                band.triangles.emplace_back(centre, at(end, j + 1), at(end, j));
            else
                band.triangles.emplace_back(centre, at(end, j), at(end, j + 1));
        }
    }
    // Outward facing whichever way the sections turned.
    double volume = 0;
    for (const auto& t : band.triangles)
        volume +=
            glm::dot(glm::dvec3(band.positions[t.x]),
                     glm::cross(glm::dvec3(band.positions[t.y]), glm::dvec3(band.positions[t.z])));
    if (volume < 0)
        for (auto& t : band.triangles) std::swap(t.y, t.z);
    return band;
}

}  // namespace

TeethRow build_tooth(float width, float height, float thickness, int kind, int detail) {
    if (detail < 0) throw std::invalid_argument("teeth detail must be >= 0");
    if (detail == 0) return prism_tooth(width, height, thickness);
    return lofted_tooth(width, height, thickness, kind, detail);
}

TeethMeshes build_teeth(const TeethParams& params) {
    const float mm = params.units_per_mm;
    const Arch arch{params.incisor_point, params.arch_width / 2, params.arch_depth,
                    params.arch_squareness};
    const glm::vec3 origin = params.incisor_point;
    // The left half (+x) is modelled; its mirror image is the right half.
    TeethMeshes teeth;
    const auto add_row = [&](TeethRow& row, const TeethRow& half) {
        const TeethRow mirror = reflected(half, glm::vec3(-1, 1, 1), origin);
        for (const TeethRow* piece : {&half, &mirror}) {
            for (std::size_t i = 0; i < piece->tooth_first_vertex.size(); ++i) {
                const std::uint32_t first = piece->tooth_first_vertex[i];
                const std::uint32_t end = i + 1 < piece->tooth_first_vertex.size()
                                              ? piece->tooth_first_vertex[i + 1]
                                              : static_cast<std::uint32_t>(piece->positions.size());
                TeethRow one;
                one.positions.assign(piece->positions.begin() + first,
                                     piece->positions.begin() + end);
                for (const auto& t : piece->triangles)
                    if (t.x >= first && t.x < end) one.triangles.push_back(t - glm::uvec3(first));
                append(row, one);
            }
        }
    };
    add_row(teeth.upper, half_row(kUpperHalf, arch, mm, params.detail));

    // Half of the lower row: lower teeth set along the upper arch, reflected about the
    // occlusal plane, scaled down about the incisor point and moved back (thesis 4.5).
    TeethRow lower_half =
        reflected(half_row(kLowerHalf, arch, mm, params.detail), glm::vec3(1, -1, 1), origin);
    for (auto& p : lower_half.positions)
        p = origin + (p - origin) * params.lower_scale + params.lower_offset;
    add_row(teeth.lower, lower_half);

    teeth.upper_gum = gum_band(kUpperHalf, arch, mm);
    teeth.lower_gum = reflected(gum_band(kLowerHalf, arch, mm), glm::vec3(1, -1, 1), origin);
    for (auto& p : teeth.lower_gum.positions)
        p = origin + (p - origin) * params.lower_scale + params.lower_offset;
    return teeth;
}

}  // namespace yuz
