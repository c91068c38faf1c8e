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
};

// From the midline out: central and lateral incisor, canine, two premolars, three molars.
constexpr std::array<ToothSize, 8> kUpperHalf{{{8.5f, 10.5f, 7.0f, kIncisor},
                                               {6.5f, 9.0f, 6.0f, kIncisor},
                                               {7.5f, 10.0f, 8.0f, kCanine},
                                               {7.0f, 8.5f, 9.0f, kPremolar},
                                               {6.5f, 8.0f, 9.0f, kPremolar},
                                               {10.0f, 7.5f, 11.0f, kMolar},
                                               {9.0f, 7.0f, 10.5f, kMolar},
                                               {8.5f, 6.5f, 10.0f, kMolar}}};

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

// Crown profile: half-width and half-thickness factors at height fraction s (0 edge, 1 neck).
glm::vec2 crown_profile(int kind, float s) {
    switch (kind) {
        case kIncisor:  // flat blade: thin at the edge, widest a third of the way up
            return {0.92f + 0.08f * std::sin(kPi * std::min(1.0f, s * 1.5f)) - 0.25f * s * s,
                    0.35f + 0.65f * std::sqrt(std::min(1.0f, s * 1.6f))};
        case kCanine:  // pointed cusp
            return {0.45f + 0.55f * std::sqrt(std::min(1.0f, s * 2.5f)) - 0.25f * s * s,
                    0.55f + 0.45f * std::sqrt(std::min(1.0f, s * 2.0f))};
        case kPremolar:
            return {0.85f + 0.15f * std::sqrt(std::min(1.0f, s * 2.0f)) - 0.2f * s * s,
                    0.8f + 0.2f * std::sqrt(std::min(1.0f, s * 2.0f))};
        default:  // molar: boxy
            return {0.9f + 0.1f * std::sqrt(std::min(1.0f, s * 2.0f)) - 0.15f * s * s,
                    0.9f + 0.1f * std::sqrt(std::min(1.0f, s * 2.0f))};
    }
}

// A rounded crown: superelliptic sections lofted along the height, a dome at the cutting edge
// and a cap at the neck (hidden in the gum).
TeethRow lofted_tooth(float w, float h, float t, int kind, int detail) {
    TeethRow row;
    const int around = 8 * detail + 8;
    const int rings = 3 * detail + 4;
    const float exponent = kind == kIncisor ? 2.2f : 3.0f;  // squarer sections for molars
    const float dome = 0.18f;  // share of the height rounded over at the edge
    for (int j = 0; j < rings; ++j) {
        // Rings bunch towards the edge, where the crown curves most.
        const float u = static_cast<float>(j + 1) / rings;
        const float s = u * u;
        const glm::vec2 f = crown_profile(kind, s);
        const float round = s < dome ? std::sqrt(1.0f - (1 - s / dome) * (1 - s / dome)) : 1.0f;
        const float half_w = 0.5f * w * f.x * round;
        const float half_t = 0.5f * t * f.y * round;
        for (int k = 0; k < around; ++k) {
            const float a = 2 * kPi * k / around;
            const float c = std::cos(a), sn = std::sin(a);
            const float x = half_w * std::copysign(std::pow(std::abs(c), 2 / exponent), c);
            const float z = half_t * std::copysign(std::pow(std::abs(sn), 2 / exponent), sn);
            row.positions.emplace_back(x, s * h, z - t / 2);
        }
    }
    const auto ring = [&](int j, int k) {
        return static_cast<std::uint32_t>(j * around + (k % around));
    };
    for (int j = 0; j + 1 < rings; ++j)
        for (int k = 0; k < around; ++k)
            add_quad(row, ring(j, k), ring(j + 1, k), ring(j + 1, k + 1), ring(j, k + 1));
    const auto edge = static_cast<std::uint32_t>(row.positions.size());
    row.positions.emplace_back(0.0f, 0.0f, -t / 2);
    const auto neck = static_cast<std::uint32_t>(row.positions.size());
    row.positions.emplace_back(0.0f, h, -t / 2);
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

// The labial line of the upper arch at the cutting edge: z = z0 - depth (x / half_width)^2,
// sampled by arc length from the midline.
struct Arch {
    glm::vec3 front;
    float half_width, depth;
    glm::vec3 point(float x) const {
        return front + glm::vec3(x, 0, -depth * (x / half_width) * (x / half_width));
    }
    glm::vec3 tangent(float x) const {
        return glm::normalize(glm::vec3(1, 0, -2 * depth * x / (half_width * half_width)));
    }
    // x at arc length s from the midline (bisection; the arc length grows with x).
    float x_at_length(float s) const {
        float lo = 0, hi = half_width * 4;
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

}  // namespace

TeethRow build_tooth(float width, float height, float thickness, int kind, int detail) {
    if (detail < 0) throw std::invalid_argument("teeth detail must be >= 0");
    if (detail == 0) return prism_tooth(width, height, thickness);
    return lofted_tooth(width, height, thickness, kind, detail);
}

TeethMeshes build_teeth(const TeethParams& params) {
    const float mm = params.units_per_mm;
    const Arch arch{params.incisor_point, params.arch_width / 2, params.arch_depth};

    // Spread the teeth along the arch so that the second molars' centres fall on its end.
    float to_second_molar = 0;
    for (int i = 0; i < 6; ++i) to_second_molar += kUpperHalf[i].width * mm;
    to_second_molar += kUpperHalf[6].width * mm / 2;
    const float spread = arch.length_to(arch.half_width) / to_second_molar;

    TeethRow upper_half;
    float along = 0;
    for (const auto& size : kUpperHalf) {
        const float w = size.width * mm * spread;
        const float h = size.height * mm, t = size.thickness * mm;
        const float x = arch.x_at_length(along + w / 2);
        along += w;
        // The tooth's frame: x along the arch (away from the midline), y towards the root
        // (up for the upper row), z labial.
        const glm::vec3 across = arch.tangent(x);
        const glm::vec3 labial = glm::normalize(glm::cross(across, glm::vec3(0, 1, 0)));
        TeethRow tooth = build_tooth(w, h, t, size.kind, params.detail);
        for (auto& p : tooth.positions)
            p = arch.point(x) + across * p.x + glm::vec3(0, p.y, 0) + labial * p.z;
        append(upper_half, tooth);
    }
    // The left half (+x) is modelled; its mirror image is the right half.
    const glm::vec3 origin = params.incisor_point;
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
    add_row(teeth.upper, upper_half);

    // Half of the lower row: the upper half reflected about the occlusal plane, scaled down
    // about the incisor point and moved back.
    TeethRow lower_half = reflected(upper_half, glm::vec3(1, -1, 1), origin);
    for (auto& p : lower_half.positions)
        p = origin + (p - origin) * params.lower_scale + params.lower_offset;
    add_row(teeth.lower, lower_half);
    return teeth;
}

}  // namespace yuz
