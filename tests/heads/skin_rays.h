#pragma once
// Rays against a posed skin: counting crossings along an axis (inside/outside by parity) with
// a 2D grid of triangles, and the nearest hit along any ray near a point.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include <glm/vec3.hpp>

#include "heads/head_files.h"

namespace yuz::test {

// Where the line through `from` along `axis` (0 x, 1 y, 2 z) meets triangle abc, as its
// coordinate along that axis, if the line passes inside the triangle seen along the axis;
// `with_edges` counts a line through an edge as inside. A triangle seen edge-on is missed.
std::optional<double> axis_line_hit(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                                    const glm::dvec3& from, int axis, bool with_edges);

class AxisRays {
  public:
    // Rays run along +axis (sign > 0) or -axis from the query point.
    AxisRays(const std::vector<glm::dvec3>& positions,
             const std::vector<std::array<std::uint32_t, 3>>& triangles, int axis, int sign);
    int crossings(const glm::dvec3& from) const;

  private:
    const std::vector<glm::dvec3>& p_;
    const std::vector<std::array<std::uint32_t, 3>>& t_;
    int axis_, sign_, u_, v_;
    std::unordered_map<long long, std::vector<std::uint32_t>> cells_;
};

// Distance along the unit ray to the nearest triangle among `triangles`, if any; `leaving`
// (if given) tells whether the ray meets that triangle from behind, i.e. leaves an outward
// oriented surface there.
std::optional<double> nearest_hit(const std::vector<glm::dvec3>& positions,
                                  const std::vector<std::array<std::uint32_t, 3>>& triangles,
                                  const glm::dvec3& origin, const glm::dvec3& dir,
                                  bool* leaving = nullptr);

// The triangles with a vertex for which `keep(position)` holds: the few a test's rays aim at.
template <typename Keep>
std::vector<std::size_t> triangles_near(const std::vector<glm::dvec3>& positions,
                                        const std::vector<std::array<std::uint32_t, 3>>& triangles,
                                        Keep keep) {
    std::vector<std::size_t> out;
    for (std::size_t k = 0; k < triangles.size(); ++k) {
        bool near = false;
        for (auto v : triangles[k]) near = near || keep(positions[v]);
        if (near) out.push_back(k);
    }
    return out;
}

// The nearest of the triangles at `candidates` (indices into `triangles`) along the unit ray:
// a search over the few triangles near where the ray is aimed, not the whole skin.
struct TriangleHit {
    double t;
    std::size_t triangle;
};
std::optional<TriangleHit> nearest_hit_among(
    const std::vector<glm::dvec3>& positions,
    const std::vector<std::array<std::uint32_t, 3>>& triangles,
    const std::vector<std::size_t>& candidates, const glm::dvec3& origin, const glm::dvec3& dir);

// How far forward (z) the skin is at (x, y), seen along a ray from straight in front, among
// `candidates`; where no skin is there, a test failure and 0.
double front_z_among(const std::vector<glm::dvec3>& positions,
                     const std::vector<std::array<std::uint32_t, 3>>& triangles,
                     const std::vector<std::size_t>& candidates, double x, double y);

// The default head's skin, read once, and the triangles of the part of the face a test's rays
// from straight in front aim at (those with a vertex for which `keep` holds).
struct SkinFront {
    ObjSkin skin;
    std::vector<std::size_t> near;
    template <typename Keep>
    explicit SkinFront(Keep keep) : skin(read_obj_skin(default_head_dir() / "skin.obj")) {
        near = triangles_near(skin.positions, skin.triangles, keep);
    }
    // What a ray from z = 200 straight back meets first at (x, y), if anything near.
    std::optional<TriangleHit> hit(double x, double y) const;
    // front_z_among those triangles.
    double front_z(double x, double y) const;
};

}  // namespace yuz::test
