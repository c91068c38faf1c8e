#pragma once
// Perlin's gradient noise in 3D with its analytic gradient (quintic fade, Perlin 2002; the
// derivative as Quilez writes it), so a bump needs one evaluation instead of the six of
// central differences. About -1..1, smooth, zero at every lattice point; the gradients come
// from an integer hash of the lattice point, so the field is the same on every machine and
// thread.

#include <cmath>
#include <cstdint>

#include <glm/vec3.hpp>

namespace yuz::render {

namespace detail {

// One of Perlin's twelve cube-edge directions, picked by a hash of the lattice point.
inline glm::vec3 lattice_gradient(int x, int y, int z) {
    static constexpr float k[12][3] = {{1, 1, 0}, {-1, 1, 0}, {1, -1, 0}, {-1, -1, 0},
                                       {1, 0, 1}, {-1, 0, 1}, {1, 0, -1}, {-1, 0, -1},
                                       {0, 1, 1}, {0, -1, 1}, {0, 1, -1}, {0, -1, -1}};
    // A cheap integer hash (the lattice needs spread, not cryptographic strength).
    std::uint32_t h = static_cast<std::uint32_t>(x) * 73856093u ^
                      static_cast<std::uint32_t>(y) * 19349663u ^
                      static_cast<std::uint32_t>(z) * 83492791u;
    h = (h ^ (h >> 16)) * 0x45d9f3bu;
    h = (h ^ (h >> 16)) * 0x45d9f3bu;
    h ^= h >> 16;
    const float* g = k[h % 12];
    return {g[0], g[1], g[2]};
}

}  // namespace detail

// The noise at p; its gradient in *gradient.
inline float gradient_noise(const glm::vec3& p, glm::vec3* gradient) {
    const glm::vec3 cell(std::floor(p.x), std::floor(p.y), std::floor(p.z));
    const int ix = static_cast<int>(cell.x), iy = static_cast<int>(cell.y),
              iz = static_cast<int>(cell.z);
    const glm::vec3 f = p - cell;
    const glm::vec3 u = f * f * f * (f * (f * 6.0f - 15.0f) + 10.0f);
    const glm::vec3 du = 30.0f * f * f * (f * (f - 2.0f) + 1.0f);

    using detail::lattice_gradient;
    const glm::vec3 ga = lattice_gradient(ix, iy, iz), gb = lattice_gradient(ix + 1, iy, iz),
                    gc = lattice_gradient(ix, iy + 1, iz),
                    gd = lattice_gradient(ix + 1, iy + 1, iz),
                    ge = lattice_gradient(ix, iy, iz + 1),
                    gf = lattice_gradient(ix + 1, iy, iz + 1),
                    gg = lattice_gradient(ix, iy + 1, iz + 1),
                    gh = lattice_gradient(ix + 1, iy + 1, iz + 1);
    auto dot = [](const glm::vec3& a, const glm::vec3& b) {
        return a.x * b.x + a.y * b.y + a.z * b.z;
    };
    const float va = dot(ga, f), vb = dot(gb, f - glm::vec3(1, 0, 0)),
                vc = dot(gc, f - glm::vec3(0, 1, 0)), vd = dot(gd, f - glm::vec3(1, 1, 0)),
                ve = dot(ge, f - glm::vec3(0, 0, 1)), vf = dot(gf, f - glm::vec3(1, 0, 1)),
                vg = dot(gg, f - glm::vec3(0, 1, 1)), vh = dot(gh, f - glm::vec3(1, 1, 1));

    const float k1 = vb - va, k2 = vc - va, k3 = ve - va;
    const float k4 = va - vb - vc + vd, k5 = va - vc - ve + vg, k6 = va - vb - ve + vf;
    const float k7 = -va + vb + vc - vd + ve - vf - vg + vh;
    const float value = va + u.x * k1 + u.y * k2 + u.z * k3 + u.x * u.y * k4 + u.y * u.z * k5 +
                        u.z * u.x * k6 + u.x * u.y * u.z * k7;
    if (gradient) {
        *gradient = ga + u.x * (gb - ga) + u.y * (gc - ga) + u.z * (ge - ga) +
                    u.x * u.y * (ga - gb - gc + gd) + u.y * u.z * (ga - gc - ge + gg) +
                    u.z * u.x * (ga - gb - ge + gf) +
                    u.x * u.y * u.z * (-ga + gb + gc - gd + ge - gf - gg + gh) +
                    du * glm::vec3(k1 + u.y * k4 + u.z * k6 + u.y * u.z * k7,
                                   k2 + u.z * k5 + u.x * k4 + u.z * u.x * k7,
                                   k3 + u.x * k6 + u.y * k5 + u.x * u.y * k7);
    }
    return value;
}

}  // namespace yuz::render
