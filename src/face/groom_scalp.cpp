// Scalp hair, cut short: strands scattered by area over the skin above a hairline and combed
// away from the crown (forward over the top, down the sides and the back), each rising off
// the scalp a little and lying back onto it. The hairline is a height for every direction
// round the head: high at the forehead, receding at the temples, down the sideburns, over
// the ears and low at the nape.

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

// The hairline's height (head units above the eyes' centre, in millimetres scaled by
// `mm`) at azimuth `degrees` from straight ahead, either side.
float hairline(float degrees, float front, float mm) {
    struct Knot {
        float degrees, height;
    };
    // Relative to the front hairline's height at 0 degrees.
    // Over the ears it arches 8 mm higher than the ear's top, as a short cut is trimmed round
    // them (lower, the strands combed down lay over the helix).
    static constexpr Knot knots[] = {{0, 0},     {30, -5},    {48, -16},  {60, -36},
                                     {68, -62},  {76, -72},   {84, -46},  {98, -44},
                                     {115, -70}, {140, -112}, {180, -128}};
    const float a = std::clamp(std::abs(degrees), 0.0f, 180.0f);
    for (std::size_t i = 1; i < std::size(knots); ++i) {
        if (a <= knots[i].degrees) {
            const float t = (a - knots[i - 1].degrees) / (knots[i].degrees - knots[i - 1].degrees);
            return front + mm * (knots[i - 1].height + t * (knots[i].height - knots[i - 1].height));
        }
    }
    return front + mm * knots[std::size(knots) - 1].height;
}

}  // namespace

HairBinding grow_scalp(const Head& head, const ScalpGroom& groom) {
    const SkinMesh& skin = head.skin;
    const auto region = head.material_index(groom.region);
    if (!region) throw std::logic_error("grow_scalp: region not loaded");
    HairBinding hair = new_binding(head, "scalp_hair", groom.material, kPoints);
    if (head.eyes.empty()) return hair;
    const float mm = head.units_per_mm;
    // Heights from the eyes' level; azimuth about the vertical line through the eyes' midpoint
    // pushed back to the middle of the cranium.
    glm::vec3 eyes(0.0f);
    for (const Eye& e : head.eyes) eyes += e.center;
    eyes /= static_cast<float>(head.eyes.size());
    const glm::vec3 axis(0.0f, eyes.y, eyes.z - 75.0f * mm);
    const glm::vec3 crown = axis + glm::vec3(0.0f, 105.0f * mm, -25.0f * mm);

    AreaSampler roots;
    for (std::size_t t = 0; t < skin.triangles.size(); ++t) {
        if (skin.triangle_material[t] != *region) continue;
        const glm::uvec3& tri = skin.triangles[t];
        const glm::vec3 m =
            (skin.positions[tri.x] + skin.positions[tri.y] + skin.positions[tri.z]) / 3.0f - axis;
        const float azimuth = std::atan2(m.x, m.z) * 180 / kPi;
        if (m.y >= hairline(azimuth, groom.front_height, mm))
            roots.add(skin, static_cast<std::uint32_t>(t));
    }
    if (roots.empty()) return hair;
    const std::vector<glm::vec3> normals = smooth_normals(skin.positions, skin.triangles);
    GroomRandom random(groom.seed);
    for (int i = 0; i < groom.count; ++i) {
        const SkinPoint root = roots.sample(skin, normals, random);
        // Combed away from the crown and a little down, with some scatter.
        glm::vec3 flow = glm::normalize(root.position - crown) +
                         glm::vec3(random.between(-0.3f, 0.3f), random.between(-0.5f, 0.1f),
                                   random.between(-0.3f, 0.3f));
        flow -= glm::dot(flow, root.normal) * root.normal;
        if (glm::length(flow) < 1e-4f) continue;
        const float length = groom.length * random.between(0.7f, 1.2f);
        const float lift = random.between(0.3f, 0.55f);
        bind_lying_strand(hair, skin, root, glm::normalize(flow), length, lift, 0.75f, groom.radius,
                          0.6f, kPoints);
    }
    return hair;
}

}  // namespace yuz
