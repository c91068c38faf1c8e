#include "face/hair.h"

#include <glm/geometric.hpp>

namespace yuz {

TriangleFrame triangle_frame(const glm::vec3& v0, const glm::vec3& v1, const glm::vec3& v2) {
    TriangleFrame f;
    const glm::vec3 e1 = v1 - v0;
    const glm::vec3 c = glm::cross(e1, v2 - v0);
    const float le = glm::length(e1), lc = glm::length(c);
    f.t = le > 0 ? e1 / le : glm::vec3(1, 0, 0);
    f.n = lc > 0 ? c / lc : glm::vec3(0, 0, 1);
    f.b = glm::cross(f.n, f.t);
    return f;
}

PosedCurves pose_hair(const HairBinding& hair, const std::vector<glm::vec3>& skin,
                      const std::vector<glm::uvec3>& triangles) {
    PosedCurves out;
    out.part = hair.part;
    out.material = hair.material;
    out.points_per_strand = hair.points_per_strand;
    out.points.reserve(hair.local.size());
    for (std::size_t s = 0; s < hair.triangle.size(); ++s) {
        const glm::uvec3& tri = triangles[hair.triangle[s]];
        const glm::vec3 &v0 = skin[tri.x], &v1 = skin[tri.y], &v2 = skin[tri.z];
        const glm::vec3& b = hair.barycentric[s];
        const glm::vec3 root = b.x * v0 + b.y * v1 + b.z * v2;
        const TriangleFrame f = triangle_frame(v0, v1, v2);
        for (std::uint32_t k = 0; k < hair.points_per_strand; ++k) {
            const glm::vec4& l = hair.local[s * hair.points_per_strand + k];
            out.points.emplace_back(root + l.x * f.t + l.y * f.b + l.z * f.n, l.w);
        }
    }
    return out;
}

}  // namespace yuz
