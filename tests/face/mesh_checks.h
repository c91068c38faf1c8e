#pragma once
// Checks shared by the mesh tests: closed and consistently wound, and enclosed volume.

#include <map>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace yuz::test {

// Every directed edge appears once and its reverse once: a closed, consistently wound surface.
inline bool closed_and_consistent(const std::vector<glm::uvec3>& triangles) {
    std::map<std::pair<unsigned, unsigned>, int> directed;
    for (const auto& t : triangles)
        for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
    for (const auto& [edge, count] : directed) {
        if (count != 1) return false;
        auto reverse = directed.find({edge.second, edge.first});
        if (reverse == directed.end() || reverse->second != 1) return false;
    }
    return true;
}

// Signed volume: positive when the triangles are counter-clockwise seen from outside.
inline double signed_volume(const std::vector<glm::vec3>& p, const std::vector<glm::uvec3>& t) {
    double v = 0;
    for (const auto& tri : t)
        v += glm::dot(glm::dvec3(p[tri.x]), glm::cross(glm::dvec3(p[tri.y]), glm::dvec3(p[tri.z])));
    return v / 6;
}

}  // namespace yuz::test
