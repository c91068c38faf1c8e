#pragma once
// Small smooth functions the head's shape is written with: blends, bumps and a monotone curve
// through measured points (so a profile never overshoots between its landmarks).

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/monotone_cubic.h"

namespace yuz::headgen {

using glm::dvec3;

inline double clamp01(double t) {
    return std::clamp(t, 0.0, 1.0);
}
inline double smoothstep(double a, double b, double x) {
    const double t = clamp01((x - a) / (b - a));
    return t * t * (3.0 - 2.0 * t);
}
// Ken Perlin's quintic step: flat in slope and curvature at both ends, so where a blend
// begins or ends draws no crease in the skin's shading.
inline double smootherstep(double a, double b, double x) {
    const double t = clamp01((x - a) / (b - a));
    return t * t * t * (t * (6 * t - 15) + 10);
}
inline double lerp(double a, double b, double t) {
    return a + (b - a) * t;
}

// Polynomial smooth minimum: joins two solids with a fillet of about k millimetres.
inline double smin(double a, double b, double k) {
    const double h = std::max(k - std::abs(a - b), 0.0) / k;
    return std::min(a, b) - h * h * k * 0.25;
}
inline double smax(double a, double b, double k) {
    return -smin(-a, -b, k);
}

// Gaussian bump of height 1 at the origin.
inline double bump2(double dx, double dy, double sx, double sy) {
    return std::exp(-0.5 * ((dx * dx) / (sx * sx) + (dy * dy) / (sy * sy)));
}

// Approximate signed distance to an axis-aligned ellipsoid (negative inside).
inline double ellipsoid(const dvec3& p, const dvec3& c, const dvec3& r) {
    const dvec3 q = (p - c) / r;
    const double k0 = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
    const dvec3 q2 = q / r;
    const double k1 = std::sqrt(q2.x * q2.x + q2.y * q2.y + q2.z * q2.z);
    if (k1 < 1e-12) return -std::min({r.x, r.y, r.z});
    return k0 * (k0 - 1.0) / k1;
}

// The profiles' curves through measured points (core/monotone_cubic.h).
using Curve = MonotoneCubic;

}  // namespace yuz::headgen
