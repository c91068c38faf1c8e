#include "face/groom.h"

#include <glm/geometric.hpp>

#include "core/hash.h"

namespace yuz {

float GroomRandom::uniform() {
    state_ += 0x9e3779b97f4a7c15ull;
    return static_cast<float>(mix64(state_) >> 40) * 0x1.0p-24f;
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

std::vector<HairBinding> grow_hair(const Head& head) {
    std::vector<HairBinding> hair;
    if (head.groom.eyebrows) hair.push_back(grow_eyebrows(head, *head.groom.eyebrows));
    if (head.groom.eyelashes) hair.push_back(grow_eyelashes(head, *head.groom.eyelashes));
    if (head.groom.scalp) hair.push_back(grow_scalp(head, *head.groom.scalp));
    return hair;
}

}  // namespace yuz
