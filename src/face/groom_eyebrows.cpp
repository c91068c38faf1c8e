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
    AreaSampler roots;
    float inner = INFINITY, outer = 0;  // |x| of its nasal and temporal ends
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
    if (!region) throw std::logic_error("grow_eyebrows: region not loaded");
    HairBinding hair = new_binding(head, "eyebrows", groom.material, kPoints);

    Brow brows[2];  // the face's left (+x), right
    for (std::size_t t = 0; t < skin.triangles.size(); ++t) {
        if (skin.triangle_material[t] != *region) continue;
        const glm::uvec3& tri = skin.triangles[t];
        const float x = skin.positions[tri.x].x + skin.positions[tri.y].x + skin.positions[tri.z].x;
        Brow& brow = brows[x >= 0 ? 0 : 1];
        brow.roots.add(skin, static_cast<std::uint32_t>(t));
        for (int k = 0; k < 3; ++k) {
            const float ax = std::abs(skin.positions[tri[k]].x);
            brow.inner = std::min(brow.inner, ax);
            brow.outer = std::max(brow.outer, ax);
        }
    }
    const std::vector<glm::vec3> normals = smooth_normals(skin.positions, skin.triangles);

    for (int side = 0; side < 2; ++side) {
        const Brow& brow = brows[side];
        if (brow.roots.empty()) continue;
        const float sx = side == 0 ? 1.0f : -1.0f;
        GroomRandom random(groom.seed * 2 + static_cast<std::uint64_t>(side));
        for (int i = 0; i < groom.count / 2; ++i) {
            const SkinPoint root = brow.roots.sample(skin, normals, random);
            const float s = std::clamp(
                (std::abs(root.position.x) - brow.inner) / std::max(brow.outer - brow.inner, 1e-6f),
                0.0f, 1.0f);
            const float angle = (grain_degrees(s) + random.between(-12.0f, 12.0f)) * kPi / 180;
            glm::vec3 along(sx * std::sin(angle), std::cos(angle), 0.0f);
            along = glm::normalize(along - glm::dot(along, root.normal) * root.normal);
            const float length = groom.length *
                                 (0.65f + 0.35f * std::sin(kPi * std::min(1.0f, 0.2f + s))) *
                                 random.between(0.8f, 1.15f);
            // Leaves the skin at about 15-22 degrees and bends back toward it.
            const float lift = random.between(0.25f, 0.4f);
            bind_lying_strand(hair, skin, root, along, length, lift, 0.8f, groom.radius, 0.65f,
                              kPoints);
        }
    }
    return hair;
}

}  // namespace yuz
