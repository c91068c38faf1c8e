#include "face/groom.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "core/hash.h"

namespace yuz {

float GroomRandom::uniform() {
    state_ += 0x9e3779b97f4a7c15ull;
    return static_cast<float>(mix64(state_) >> 40) * 0x1.0p-24f;
}

HairBinding new_binding(const Head& head, std::string part, const std::string& material,
                        std::uint32_t points_per_strand) {
    const auto index = head.material_index(material);
    if (!index) throw std::logic_error("hair material `" + material + "` not loaded");
    HairBinding hair;
    hair.part = std::move(part);
    hair.material = *index;
    hair.points_per_strand = points_per_strand;
    return hair;
}

void bind_strand(HairBinding& hair, const SkinMesh& skin, std::uint32_t triangle,
                 const glm::vec3& barycentric, const std::vector<glm::vec3>& points,
                 const std::vector<float>& radii) {
    const glm::uvec3& tri = skin.triangles[triangle];
    const glm::vec3 &v0 = skin.positions[tri.x], &v1 = skin.positions[tri.y],
                    &v2 = skin.positions[tri.z];
    const glm::vec3 root = barycentric.x * v0 + barycentric.y * v1 + barycentric.z * v2;
    const TriangleFrame f = triangle_frame(v0, v1, v2);
    hair.triangle.push_back(triangle);
    hair.barycentric.push_back(barycentric);
    for (std::size_t k = 0; k < points.size(); ++k) {
        const glm::vec3 d = points[k] - root;
        hair.local.emplace_back(glm::dot(d, f.t), glm::dot(d, f.b), glm::dot(d, f.n), radii[k]);
    }
}

void AreaSampler::add(const SkinMesh& skin, std::uint32_t triangle) {
    const glm::uvec3& t = skin.triangles[triangle];
    const glm::vec3 &a = skin.positions[t.x], &b = skin.positions[t.y], &c = skin.positions[t.z];
    const float area = 0.5f * glm::length(glm::cross(b - a, c - a));
    triangles_.push_back(triangle);
    cumulative_.push_back((cumulative_.empty() ? 0.0f : cumulative_.back()) + area);
}

SkinPoint AreaSampler::sample(const SkinMesh& skin, const std::vector<glm::vec3>& normals,
                              GroomRandom& random) const {
    const float pick = random.uniform() * cumulative_.back();
    const std::size_t k = std::min<std::size_t>(
        std::upper_bound(cumulative_.begin(), cumulative_.end(), pick) - cumulative_.begin(),
        triangles_.size() - 1);
    SkinPoint p;
    p.triangle = triangles_[k];
    // Uniform in the triangle (the square-root warp of two uniform numbers).
    const float r1 = std::sqrt(random.uniform()), r2 = random.uniform();
    p.barycentric = {1 - r1, r1 * (1 - r2), r1 * r2};
    const glm::uvec3& t = skin.triangles[p.triangle];
    const glm::vec3& w = p.barycentric;
    p.position = w.x * skin.positions[t.x] + w.y * skin.positions[t.y] + w.z * skin.positions[t.z];
    p.normal = glm::normalize(w.x * normals[t.x] + w.y * normals[t.y] + w.z * normals[t.z]);
    return p;
}

void bind_lying_strand(HairBinding& hair, const SkinMesh& skin, const SkinPoint& root,
                       const glm::vec3& along, float length, float lift, float fall, float radius,
                       float taper, int points) {
    std::vector<glm::vec3> p;
    std::vector<float> r;
    for (int k = 0; k < points; ++k) {
        const float u = static_cast<float>(k) / static_cast<float>(points - 1);
        const float h = length * lift * (u - fall * u * u);
        p.push_back(root.position + length * u * along + h * root.normal);
        r.push_back(radius * (1.0f - taper * u));
    }
    bind_strand(hair, skin, root.triangle, root.barycentric, p, r);
}

std::vector<HairBinding> grow_hair(const Head& head) {
    std::vector<HairBinding> hair;
    if (head.groom.eyebrows) hair.push_back(grow_eyebrows(head, *head.groom.eyebrows));
    if (head.groom.eyelashes) hair.push_back(grow_eyelashes(head, *head.groom.eyelashes));
    if (head.groom.scalp) hair.push_back(grow_scalp(head, *head.groom.scalp));
    return hair;
}

}  // namespace yuz
