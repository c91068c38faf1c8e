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
    static constexpr Knot knots[] = {{0, 0},     {30, -5},    {48, -16},  {60, -36},
                                     {68, -62},  {76, -72},   {84, -52},  {98, -50},
                                     {115, -80}, {140, -112}, {180, -128}};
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
    const auto material = head.material_index(groom.material);
    if (!region || !material) throw std::logic_error("grow_scalp: materials not loaded");
    HairBinding hair;
    hair.part = "scalp_hair";
    hair.material = *material;
    hair.points_per_strand = kPoints;
    if (head.eyes.empty()) return hair;
    const float mm = head.units_per_mm;
    // Heights from the eyes' level; azimuth about the vertical line through the eyes' midpoint
    // pushed back to the middle of the cranium.
    glm::vec3 eyes(0.0f);
    for (const Eye& e : head.eyes) eyes += e.center;
    eyes /= static_cast<float>(head.eyes.size());
    const glm::vec3 axis(0.0f, eyes.y, eyes.z - 75.0f * mm);
    const glm::vec3 crown = axis + glm::vec3(0.0f, 105.0f * mm, -25.0f * mm);

    std::vector<std::uint32_t> triangles;
    std::vector<float> cumulative;
    for (std::size_t t = 0; t < skin.triangles.size(); ++t) {
        if (skin.triangle_material[t] != *region) continue;
        const glm::uvec3& tri = skin.triangles[t];
        const glm::vec3 &a = skin.positions[tri.x], &b = skin.positions[tri.y],
                        &c = skin.positions[tri.z];
        const glm::vec3 m = (a + b + c) / 3.0f - axis;
        const float azimuth = std::atan2(m.x, m.z) * 180 / kPi;
        if (m.y < hairline(azimuth, groom.front_height, mm)) continue;
        const float area = 0.5f * glm::length(glm::cross(b - a, c - a));
        triangles.push_back(static_cast<std::uint32_t>(t));
        cumulative.push_back((cumulative.empty() ? 0.0f : cumulative.back()) + area);
    }
    if (triangles.empty()) return hair;
    const std::vector<glm::vec3> normals = smooth_normals(skin.positions, skin.triangles);
    GroomRandom random(groom.seed);
    for (int i = 0; i < groom.count; ++i) {
        const float pick = random.uniform() * cumulative.back();
        const std::size_t k = std::min<std::size_t>(
            std::upper_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin(),
            triangles.size() - 1);
        const std::uint32_t t = triangles[k];
        const float r1 = std::sqrt(random.uniform()), r2 = random.uniform();
        const glm::vec3 bary(1 - r1, r1 * (1 - r2), r1 * r2);
        const glm::uvec3& tri = skin.triangles[t];
        const glm::vec3 root = bary.x * skin.positions[tri.x] + bary.y * skin.positions[tri.y] +
                               bary.z * skin.positions[tri.z];
        const glm::vec3 n = glm::normalize(bary.x * normals[tri.x] + bary.y * normals[tri.y] +
                                           bary.z * normals[tri.z]);
        // Combed away from the crown and a little down, with some scatter.
        glm::vec3 flow = root - crown;
        flow = glm::normalize(flow) + glm::vec3(random.between(-0.3f, 0.3f),
                                                random.between(-0.5f, 0.1f),
                                                random.between(-0.3f, 0.3f));
        flow -= glm::dot(flow, n) * n;
        if (glm::length(flow) < 1e-4f) continue;
        flow = glm::normalize(flow);
        const float length = groom.length * random.between(0.7f, 1.2f);
        const float lift = random.between(0.3f, 0.55f);
        std::vector<glm::vec3> points;
        std::vector<float> radii;
        for (int p = 0; p < kPoints; ++p) {
            const float u = static_cast<float>(p) / (kPoints - 1);
            const float h = length * (lift * u - 0.75f * lift * u * u);
            points.push_back(root + length * u * flow + h * n);
            radii.push_back(groom.radius * (1.0f - 0.6f * u));
        }
        bind_strand(hair, skin, t, bary, points, radii);
    }
    return hair;
}

}  // namespace yuz
