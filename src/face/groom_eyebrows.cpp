// Eyebrows: strands scattered over the brow region by area, each laid along the brow's grain:
// the hairs of the inner end stand up, those of the body run out toward the temple rising a
// little, those of the tail run out and down (the usual pattern of a brow), leaving the skin
// at a shallow angle and bending back toward it.

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "face/groom.h"
#include "face/mesh_normals.h"

namespace yuz {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr int kPoints = 4;

struct Brow {
    std::vector<std::uint32_t> triangles;
    std::vector<float> cumulative_area;
    float inner = 0, outer = 0;  // |x| of its nasal and temporal ends
};

float smoothstep(float a, float b, float x) {
    const float t = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
    return t * t * (3 - 2 * t);
}

// The grain of the brow at `s` (0 at the inner end, 1 at the tail), as an angle from straight
// up toward the temple.
float grain_degrees(float s) {
    return 15.0f + 60.0f * smoothstep(0.0f, 0.4f, s) + 30.0f * smoothstep(0.55f, 1.0f, s);
}

}  // namespace

HairBinding grow_eyebrows(const Head& head, const EyebrowGroom& groom) {
    const SkinMesh& skin = head.skin;
    const auto region = head.material_index(groom.region);
    const auto material = head.material_index(groom.material);
    if (!region || !material) throw std::logic_error("grow_eyebrows: materials not loaded");
    HairBinding hair;
    hair.part = "eyebrows";
    hair.material = *material;
    hair.points_per_strand = kPoints;

    Brow brows[2];  // the face's left (+x), right
    for (std::size_t t = 0; t < skin.triangles.size(); ++t) {
        if (skin.triangle_material[t] != *region) continue;
        const glm::uvec3& tri = skin.triangles[t];
        const glm::vec3 &a = skin.positions[tri.x], &b = skin.positions[tri.y],
                        &c = skin.positions[tri.z];
        Brow& brow = brows[(a.x + b.x + c.x) >= 0 ? 0 : 1];
        const float area = 0.5f * glm::length(glm::cross(b - a, c - a));
        brow.triangles.push_back(static_cast<std::uint32_t>(t));
        brow.cumulative_area.push_back(
            (brow.cumulative_area.empty() ? 0.0f : brow.cumulative_area.back()) + area);
    }
    for (Brow& brow : brows) {
        brow.inner = INFINITY;
        brow.outer = 0;
        for (std::uint32_t t : brow.triangles) {
            for (int k = 0; k < 3; ++k) {
                const float x = std::abs(skin.positions[skin.triangles[t][k]].x);
                brow.inner = std::min(brow.inner, x);
                brow.outer = std::max(brow.outer, x);
            }
        }
    }
    const std::vector<glm::vec3> normals = smooth_normals(skin.positions, skin.triangles);

    for (int side = 0; side < 2; ++side) {
        const Brow& brow = brows[side];
        if (brow.triangles.empty()) continue;
        const float sx = side == 0 ? 1.0f : -1.0f;
        GroomRandom random(groom.seed * 2 + static_cast<std::uint64_t>(side));
        const int count = groom.count / 2;
        for (int i = 0; i < count; ++i) {
            // A triangle by area, a point uniformly in it.
            const float pick = random.uniform() * brow.cumulative_area.back();
            const auto at =
                std::upper_bound(brow.cumulative_area.begin(), brow.cumulative_area.end(), pick);
            const std::size_t k =
                std::min<std::size_t>(at - brow.cumulative_area.begin(), brow.triangles.size() - 1);
            const std::uint32_t t = brow.triangles[k];
            const float r1 = std::sqrt(random.uniform()), r2 = random.uniform();
            const glm::vec3 bary(1 - r1, r1 * (1 - r2), r1 * r2);
            const glm::uvec3& tri = skin.triangles[t];
            const glm::vec3 root = bary.x * skin.positions[tri.x] + bary.y * skin.positions[tri.y] +
                                   bary.z * skin.positions[tri.z];
            const glm::vec3 n = glm::normalize(bary.x * normals[tri.x] + bary.y * normals[tri.y] +
                                               bary.z * normals[tri.z]);

            const float s = std::clamp(
                (std::abs(root.x) - brow.inner) / std::max(brow.outer - brow.inner, 1e-6f), 0.0f,
                1.0f);
            const float angle = (grain_degrees(s) + random.between(-12.0f, 12.0f)) * kPi / 180;
            glm::vec3 along(sx * std::sin(angle), std::cos(angle), 0.0f);
            along = along - glm::dot(along, n) * n;
            along = glm::normalize(along);
            const float length = groom.length *
                                 (0.65f + 0.35f * std::sin(kPi * std::min(1.0f, 0.2f + s))) *
                                 random.between(0.8f, 1.15f);
            const float lift = random.between(0.25f, 0.4f);  // leaves the skin at ~15-22 degrees
            std::vector<glm::vec3> points;
            std::vector<float> radii;
            for (int p = 0; p < kPoints; ++p) {
                const float u = static_cast<float>(p) / (kPoints - 1);
                // Rises, then bends back toward the skin: height lift*u - 0.8*lift*u^2.
                const float h = length * (lift * u - 0.8f * lift * u * u);
                points.push_back(root + length * u * along + h * n);
                radii.push_back(groom.radius * (1.0f - 0.65f * u));
            }
            bind_strand(hair, skin, t, bary, points, radii);
        }
    }
    return hair;
}

}  // namespace yuz
