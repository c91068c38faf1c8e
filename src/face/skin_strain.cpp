#include "face/skin_strain.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat2x2.hpp>
#include <glm/vec2.hpp>

namespace yuz {

std::vector<glm::mat3> compression_tensors(const std::vector<glm::vec3>& rest,
                                           const std::vector<glm::vec3>& posed,
                                           const std::vector<glm::uvec3>& triangles) {
    std::vector<glm::mat3> tensors(rest.size(), glm::mat3(0.0f));
    std::vector<float> area(rest.size(), 0.0f);
    for (const glm::uvec3& t : triangles) {
        // The triangle's rest edges in an orthonormal frame (u, v) of its rest plane.
        const glm::vec3 e1 = rest[t.y] - rest[t.x], e2 = rest[t.z] - rest[t.x];
        const glm::vec3 n = glm::cross(e1, e2);
        const float twice_area = glm::length(n), l1 = glm::length(e1);
        if (!(twice_area > 1e-12f) || !(l1 > 0)) continue;
        // Every triangle counts toward the average, squeezed or not; most of the head (the
        // scalp, the neck, whatever no active muscle reaches) has not moved at all.
        for (std::uint32_t k : {t.x, t.y, t.z}) area[k] += 0.5f * twice_area;
        if (posed[t.x] == rest[t.x] && posed[t.y] == rest[t.y] && posed[t.z] == rest[t.z])
            continue;
        const glm::vec3 u = e1 / l1, v = glm::cross(n / twice_area, u);
        // Edge matrix A (columns: the rest edges in (u, v)); the posed edges f = F A, so the
        // deformation gradient is F = [f1 f2] A^-1 and its Cauchy-Green tensor C = F^T F.
        const glm::mat2 a(l1, 0.0f, glm::dot(e2, u), glm::dot(e2, v));
        const glm::vec3 f1 = posed[t.y] - posed[t.x], f2 = posed[t.z] - posed[t.x];
        const glm::mat2 a_inv = glm::inverse(a);
        // F's columns: the posed images of the rest frame's u and v.
        const glm::vec3 fu = a_inv[0][0] * f1 + a_inv[0][1] * f2;
        const glm::vec3 fv = a_inv[1][0] * f1 + a_inv[1][1] * f2;
        const float cuu = glm::dot(fu, fu), cuv = glm::dot(fu, fv), cvv = glm::dot(fv, fv);
        // The smaller eigenvalue of C (the squared shortest stretch) and its eigenvector.
        const float mean = 0.5f * (cuu + cvv);
        const float radius = std::sqrt(0.25f * (cuu - cvv) * (cuu - cvv) + cuv * cuv);
        const float stretch = std::sqrt(std::max(mean - radius, 0.0f));
        const float c = 1.0f - stretch;
        if (!(c > 0)) continue;
        glm::vec2 dir = std::abs(cuv) > 1e-12f ? glm::vec2(cuv, mean - radius - cuu)
                                                : (cuu <= cvv ? glm::vec2(1, 0) : glm::vec2(0, 1));
        dir = glm::normalize(dir);
        const glm::vec3 d = dir.x * u + dir.y * v;
        const glm::mat3 tensor = (0.5f * twice_area * c) * glm::outerProduct(d, d);
        for (std::uint32_t k : {t.x, t.y, t.z}) tensors[k] += tensor;
    }
    for (std::size_t k = 0; k < tensors.size(); ++k)
        if (area[k] > 0) tensors[k] /= area[k];
    return tensors;
}

}  // namespace yuz
