#include "face/mesh_normals.h"

#include <glm/geometric.hpp>

namespace yuz {

std::vector<glm::vec3> smooth_normals(const std::vector<glm::vec3>& positions,
                                      const std::vector<glm::uvec3>& triangles) {
    std::vector<glm::vec3> normals(positions.size(), glm::vec3(0.0f));
    for (const auto& t : triangles) {
        const glm::vec3 n =
            glm::cross(positions[t.y] - positions[t.x], positions[t.z] - positions[t.x]);
        normals[t.x] += n;
        normals[t.y] += n;
        normals[t.z] += n;
    }
    for (auto& n : normals) {
        const float len = glm::length(n);
        n = len > 0 ? n / len : glm::vec3(0, 0, 1);
    }
    return normals;
}

}  // namespace yuz
